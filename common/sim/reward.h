#pragma once
/// Eq. 5 of the paper as a pure function of one agent's step.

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
  /// each obstacle within danger.obstacle_distance, each wall touched counts 1.
  int collisions = 0;
};

/// r = w_goal*(d_{t-1} - d_t) + (d_t < arrival_radius ? r_arrival : 0) + c_collision*collisions.
/// The arrival term is paid on every step that ends inside the radius; in stop
/// mode an agent has no step after its arrival step, so it is paid once.
double compute_reward(const RewardConfig& reward, double arrival_radius, const RewardInput& step);

/// Number of collisions of agent `self_index` among `agent_positions` (centres,
/// metres), as defined for RewardInput::collisions.
int count_collisions(const ScenarioConfig& config, std::span<const Vec2> agent_positions,
                     int self_index);

}  // namespace mact::common
