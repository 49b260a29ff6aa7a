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

#include "common/rollout/evaluation.h"
#include "common/sim/types.h"

namespace mact::actor {

struct PolicyEvaluation {
  std::string policy;
  common::EvaluationResult result;
  double wall_seconds = 0.0;
  /// The file a learned policy was loaded from and the SHA-256 of its bytes
  /// (64 hex digits, as `sha256sum` prints it); both empty for a controller
  /// built without a file (apf, orca, go_to_goal).
  std::string policy_file;
  std::string policy_sha256;
};

/// Every policy on one scenario, all on the same seed list.
struct ScenarioEvaluation {
  std::string scenario;
  int num_agents = 0;
  std::vector<PolicyEvaluation> policies;
};

/// Indices of the episodes that every result solved (success). All results
/// must hold the same seeds in the same order (checked). Empty input: none.
std::vector<std::size_t> common_solved_episodes(std::span<const common::EvaluationResult* const> results);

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
  /// Share of agent-steps whose action the safety filter changed (0: off).
  double filtered_rate = 0.0;
  /// Episodes of this scenario that every compared policy solved; the four
  /// fields below are means over them (NaN when there is none).
  int common_episodes = 0;
  double extra_distance = 0.0;     ///< metres, per agent
  double extra_steps = 0.0;        ///< steps, per agent
  double path_length = 0.0;        ///< metres, per agent
  double last_arrival_time = 0.0;  ///< seconds until the last agent arrived
  double wall_seconds = 0.0;       ///< time the evaluation took
  /// What produced the row: PolicyEvaluation::policy_file and policy_sha256.
  std::string policy_file;
  std::string policy_sha256;
};

/// One row per (scenario, policy), scenarios in input order.
std::vector<ReportRow> build_report(std::span<const ScenarioEvaluation> evaluations);

/// A fixed-width table for the terminal, with the common-episode note and a
/// line per policy file (its path and SHA-256).
std::string format_table(std::span<const ReportRow> rows);
/// Markdown table with the common-episode note; its last column names the
/// policy file and the first 12 hex digits of its SHA-256.
std::string format_markdown(std::span<const ReportRow> rows);
/// CSV; the last two columns are policy_file and policy_sha256 (quoted when
/// the path holds a comma or a quote).
std::string format_csv(std::span<const ReportRow> rows);
std::string format_json(std::span<const ReportRow> rows);
/// Per-episode CSV of every (scenario, policy, seed).
std::string format_episodes_csv(std::span<const ScenarioEvaluation> evaluations);

/// Table 1 groups the rows of one method's training seeds: a policy named
/// "<method>_s<seed>" (deploy/table1.sh names them so) belongs to <method>;
/// any other name is a method of its own ("mact_s2" -> "mact", "apf" -> "apf").
std::string method_of(const std::string& policy);

/// One quantity over a method's training seeds.
struct SeedSpread {
  double mean = 0.0;
  double min = 0.0;
  double max = 0.0;
};

/// A row of Table 1: one method on one scenario, over its seeds' ReportRows.
struct MethodRow {
  std::string scenario;
  std::string method;
  int num_agents = 0;
  int seeds = 0;  ///< ReportRows grouped (training seeds)
  SeedSpread success_rate;
  SeedSpread danger_rate;
  SeedSpread danger_rate_agents;
  SeedSpread danger_rate_obstacles;
  SeedSpread collisions;
  SeedSpread not_arrived;
  SeedSpread near_misses;
  /// The scenario's common solved episodes; extra_distance and extra_steps
  /// are over them and mean nothing when it is 0.
  int common_episodes = 0;
  SeedSpread extra_distance;  ///< metres, per agent
  SeedSpread extra_steps;     ///< per agent
  /// The grouped rows' policy names and their files' SHA-256 (empty without a file).
  std::vector<std::string> policies;
  std::vector<std::string> policy_sha256;
};

/// Groups `rows` by (scenario, method_of(policy)), in the order each group
/// first appears; every group's rows must share their scenario's agent count.
std::vector<MethodRow> build_method_table(std::span<const ReportRow> rows);

/// Table 1 in Markdown: a header line, the separator, then one line per row:
/// success, danger-state rate, collisions and extra distance as the mean over
/// seeds with "(min..max)" after it when there are several seeds; danger with
/// agents / obstacles, not arrived (near misses) and extra steps as means;
/// "n/a" for time and distance without a common solved episode; the last
/// column lists each seed's policy with the first 12 hex digits of its file's
/// SHA-256 ("-" for controllers without a file).
std::string format_method_markdown(std::span<const MethodRow> rows);

/// Trajectory CSV: header `step,x0,y0,x1,y1,...`, one row per step.
std::string format_trajectory_csv(const common::Trajectory& trajectory);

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

/// The grid of a trajectory figure: panels fill rows of at most
/// kTrajectoryMaxColumns, left to right, then top to bottom.
inline constexpr int kTrajectoryMaxColumns = 4;
inline constexpr int kTrajectoryPanelWidth = 420;   ///< pixels
inline constexpr int kTrajectoryPanelHeight = 460;  ///< pixels

struct TrajectoryLayout {
  int columns = 0;  ///< min(panels, kTrajectoryMaxColumns)
  int rows = 0;     ///< ceil(panels / columns)
  int width = 0;    ///< pixels: columns * kTrajectoryPanelWidth
  int height = 0;   ///< pixels: rows * kTrajectoryPanelHeight
};

/// The grid for `panels` panels; `panels` must be positive.
TrajectoryLayout trajectory_layout(std::size_t panels);

/// A gnuplot script (pngcairo) drawing the arena, obstacles as circles, starts,
/// goals and each agent's path, one panel per policy titled with its name, in
/// the grid of trajectory_layout() under the figure's title.
std::string format_gnuplot_script(const TrajectoryPlot& plot);

/// Writes `text` to `path`; throws ConfigError naming the path on failure.
void write_text_file(const std::string& path, const std::string& text);

}  // namespace mact::actor
