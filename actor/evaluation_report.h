#pragma once
/// Tables of the evaluation protocol: per (scenario, policy) success rate,
/// danger-state rate and collisions over all episodes, and time and distance
/// ONLY over the episodes that every compared policy solved on that scenario
/// (as the gym-collision-avoidance benchmark does). Writers for the screen,
/// CSV, JSON and Markdown, and for trajectory plots (CSV + a gnuplot script).

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "actor/evaluation.h"
#include "common/sim/types.h"

namespace mact::actor {

struct PolicyEvaluation {
  std::string policy;
  EvaluationResult result;
  double wall_seconds = 0.0;
};

/// Every policy on one scenario, all on the same seed list.
struct ScenarioEvaluation {
  std::string scenario;
  int num_agents = 0;
  std::vector<PolicyEvaluation> policies;
};

/// Indices of the episodes that every result solved (success). All results
/// must hold the same seeds in the same order (checked). Empty input: none.
std::vector<std::size_t> common_solved_episodes(std::span<const EvaluationResult* const> results);

struct ReportRow {
  std::string scenario;
  std::string policy;
  int num_agents = 0;
  int episodes = 0;
  /// Over all episodes.
  double success_rate = 0.0;
  double danger_rate = 0.0;
  /// danger_rate by what the agents were in danger with (a step can count in several).
  double danger_rate_agents = 0.0;
  double danger_rate_obstacles = 0.0;
  double danger_rate_walls = 0.0;
  double collisions = 0.0;  ///< entries into a danger state per episode
  /// Agents per episode that did not arrive; of them, ended within
  /// kNearMissDistance of the goal.
  double not_arrived = 0.0;
  double near_misses = 0.0;
  /// Episodes of this scenario that every compared policy solved; the four
  /// fields below are means over them (NaN when there is none).
  int common_episodes = 0;
  double extra_distance = 0.0;     ///< metres, per agent
  double extra_steps = 0.0;        ///< steps, per agent
  double path_length = 0.0;        ///< metres, per agent
  double last_arrival_time = 0.0;  ///< seconds until the last agent arrived
  double wall_seconds = 0.0;       ///< time the evaluation took
};

/// One row per (scenario, policy), scenarios in input order.
std::vector<ReportRow> build_report(std::span<const ScenarioEvaluation> evaluations);

/// A fixed-width table for the terminal, with the common-episode note.
std::string format_table(std::span<const ReportRow> rows);
/// Markdown table with the common-episode note.
std::string format_markdown(std::span<const ReportRow> rows);
std::string format_csv(std::span<const ReportRow> rows);
std::string format_json(std::span<const ReportRow> rows);
/// Per-episode CSV of every (scenario, policy, seed).
std::string format_episodes_csv(std::span<const ScenarioEvaluation> evaluations);

/// Trajectory CSV: header `step,x0,y0,x1,y1,...`, one row per step.
std::string format_trajectory_csv(const Trajectory& trajectory);

/// What a trajectory figure shows: one panel per policy.
struct TrajectoryPlot {
  std::string title;
  std::string png_path;
  std::vector<std::string> policy_names;
  std::vector<std::string> csv_paths;  ///< one per policy (format_trajectory_csv)
  int num_agents = 0;
  std::vector<common::Vec2> starts;
  std::vector<common::Vec2> goals;
  std::vector<common::Obstacle> obstacles;
  double half_size = 1.0;  ///< metres
};

/// A gnuplot script (pngcairo) drawing the arena, obstacles as circles, starts,
/// goals and each agent's path, one panel per policy.
std::string format_gnuplot_script(const TrajectoryPlot& plot);

/// Writes `text` to `path`; throws ConfigError naming the path on failure.
void write_text_file(const std::string& path, const std::string& text);

}  // namespace mact::actor
