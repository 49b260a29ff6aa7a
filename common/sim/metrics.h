#pragma once
/// Per-episode evaluation metrics (DESIGN.md "Evaluation protocol"), computed
/// by a small recorder fed once per step. The Arena feeds one; an evaluator can
/// feed one from a recorded trajectory, so the metrics are a pure function of
/// per-step positions, danger flags, arrival flags and rewards.

#include <cstdint>
#include <span>
#include <vector>

#include "common/sim/types.h"

namespace mact::common {

struct AgentMetrics {
  /// Reached the goal within the episode (at least once, in continue mode).
  bool arrived = false;
  /// Step (1-based) of the first arrival; -1 if never arrived.
  int steps_to_arrival = -1;
  /// Distance travelled from the start to the first arrival (or to the end of
  /// the episode if never arrived), metres.
  double path_length = 0.0;
  /// |goal - start|, metres.
  double straight_distance = 0.0;
  /// path_length - straight_distance, metres.
  double extra_distance = 0.0;
  /// steps_to_arrival - ceil(straight_distance / (v_max dt)); 0 if never arrived.
  int extra_steps = 0;
  /// Steps up to and including the first arrival (all steps if never arrived).
  int steps_before_arrival = 0;
  /// Of those, steps that ended in a danger state.
  int danger_steps = 0;
  /// Of the danger steps, those in danger with another agent, an obstacle, a
  /// wall (a step can count in several).
  int danger_steps_agents = 0;
  int danger_steps_obstacles = 0;
  int danger_steps_walls = 0;
  /// Entries into a danger state (not steps in it) before arrival.
  int collisions = 0;
  /// Sum of the agent's rewards over the steps it acted in.
  double episode_return = 0.0;
  /// Distance to the goal after the last recorded step, metres (where an agent
  /// that never arrived ended: a few mm outside the radius is a parked agent).
  double final_goal_distance = 0.0;
};

struct EpisodeMetrics {
  /// Every agent arrived within the step limit.
  bool success = false;
  /// Steps the episode lasted.
  int steps = 0;
  int num_arrived = 0;
  /// Seconds until the last agent arrived (steps * dt); -1 unless success.
  double last_arrival_time = -1.0;
  /// Sum of danger steps / sum of steps before arrival, over all agents.
  double danger_rate = 0.0;
  /// The same with only the danger steps of one kind (agents, obstacles,
  /// walls); they add up to at least danger_rate.
  double danger_rate_agents = 0.0;
  double danger_rate_obstacles = 0.0;
  double danger_rate_walls = 0.0;
  /// Sum of collision entries over all agents.
  int collisions = 0;
  /// Means over ARRIVED agents (NaN if none arrived): metres, metres, steps.
  double mean_path_length = 0.0;
  double mean_extra_distance = 0.0;
  double mean_extra_steps = 0.0;
  /// Mean over all agents of the per-agent return.
  double mean_return = 0.0;
  /// Agent-steps whose action the safety filter changed (0 with it off; set
  /// by Arena::metrics(), not by the recorder).
  int filtered_steps = 0;
  std::vector<AgentMetrics> agents;
};

/// Accumulates EpisodeMetrics step by step. Allocation-free after begin().
class EpisodeRecorder {
 public:
  /// Starts an episode. `v_max` in metres per second, `dt` in seconds (for
  /// extra steps and the arrival time). Starts and goals in metres.
  void begin(std::span<const Vec2> starts, std::span<const Vec2> goals, double v_max, double dt);

  /// Records one step, with per-agent values AFTER the step:
  /// `positions` centres (metres); `acted` 1 if the agent acted in this step
  /// (stop mode: 0 after its arrival step); `danger` non-zero if in a danger
  /// state, a DangerKind mask (common/sim/reward.h; 1 = with an agent);
  /// `arrived` 1 if it has arrived at this step or before; `rewards` for this
  /// step (ignored where acted is 0).
  void record_step(std::span<const Vec2> positions, std::span<const std::uint8_t> acted,
                   std::span<const std::uint8_t> danger, std::span<const std::uint8_t> arrived,
                   std::span<const float> rewards);

  int num_agents() const { return static_cast<int>(agents_.size()); }
  int steps() const { return steps_; }

  /// The metrics of the episode so far.
  EpisodeMetrics metrics() const;

 private:
  struct AgentState {
    Vec2 last_position;   ///< up to the first arrival (path length)
    Vec2 final_position;  ///< after the last recorded step
    bool was_in_danger = false;
  };
  double v_max_ = 1.0;
  double dt_ = 1.0;
  int steps_ = 0;
  std::vector<Vec2> goals_;
  std::vector<AgentMetrics> agents_;
  std::vector<AgentState> state_;
};

}  // namespace mact::common
