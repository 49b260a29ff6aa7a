#pragma once
/// Eq. 5 of the paper as a pure function of one agent's step.

#include <cstdint>
#include <span>

#include "common/sim/scenario_config.h"
#include "common/sim/types.h"

namespace mact::common {

/// What one agent's step looks like to the reward.
struct RewardInput {
  /// Distance to the goal before the step, metres.
  double previous_goal_distance = 0.0;
  /// Distance to the goal after the step, metres.
  double goal_distance = 0.0;
  /// Collisions after the step: each other agent within danger.agent_distance,
  /// each obstacle within its danger.obstacle_danger_distance(radius), each wall touched counts 1.
  int collisions = 0;
  /// proximity_load() after the step (0 unless reward.c_proximity is set).
  double proximity = 0.0;
  /// The step is an arrival that ends the agent's episode as terminal (stop
  /// mode with episode.arrival_terminal): reward.terminal_arrival_bonus is paid.
  bool terminal_arrival = false;
};

/// r = w_goal*(d_{t-1} - d_t) + (d_t < arrival_radius ? r_arrival : 0) + c_collision*collisions
///     + c_proximity*proximity + (terminal_arrival ? terminal_arrival_bonus : 0)
/// (the last two terms are not in the paper; 0 by default).
/// The arrival term is paid on every step that ends inside the radius; in stop
/// mode an agent has no step after its arrival step, so it is paid once.
double compute_reward(const RewardConfig& reward, double arrival_radius, const RewardInput& step);

/// Collisions of one agent by what it is in danger with.
struct CollisionCounts {
  int agents = 0;     ///< other agents within danger.agent_distance
  int obstacles = 0;  ///< cylinders within danger.obstacle_danger_distance(their radius)
  int walls = 0;      ///< walls touched
  /// proximity_load() of the same positions (computed in the same pass over
  /// neighbours and cylinders); 0 when reward.proximity_margin is 0.
  double proximity = 0.0;
  int total() const { return agents + obstacles + walls; }
};

/// Bits of a danger-kind mask (StepResult::danger_kinds): 0 = no danger.
enum DangerKind : std::uint8_t { kDangerAgent = 1, kDangerObstacle = 2, kDangerWall = 4 };

/// The mask of the kinds with a non-zero count.
std::uint8_t danger_kinds(const CollisionCounts& counts);

/// Collisions of agent `self_index` among `agent_positions` (centres, metres),
/// by kind; total() is RewardInput::collisions.
CollisionCounts count_collisions_by_kind(const ScenarioConfig& config,
                                         std::span<const Vec2> agent_positions, int self_index);
/// The same with the episode's cylinders `obstacles` in place of
/// config.arena.obstacles (a random arena's draw; Arena::obstacles()).
CollisionCounts count_collisions_by_kind(const ScenarioConfig& config,
                                         std::span<const Obstacle> obstacles,
                                         std::span<const Vec2> agent_positions, int self_index);

/// The shaping load of RewardConfig::c_proximity for agent `self_index`: the
/// sum over other agents and obstacles (agents only when
/// reward.proximity_obstacles is false) of clamp((danger distance + margin - d)
/// / margin, 0, 1), d the centre distance; 0 when proximity_margin is 0.
/// count_collisions_by_kind(...).proximity.
double proximity_load(const ScenarioConfig& config, std::span<const Vec2> agent_positions,
                      int self_index);

/// count_collisions_by_kind(...).total().
int count_collisions(const ScenarioConfig& config, std::span<const Vec2> agent_positions,
                     int self_index);

}  // namespace mact::common
