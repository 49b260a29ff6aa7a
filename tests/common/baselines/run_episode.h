#pragma once
// Test helper: runs one episode of a policy in the arena and returns its
// metrics and the smallest centre distances seen.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "common/nn/matrix.h"
#include "common/policy/policy.h"
#include "common/sim/arena.h"

namespace mact::common::testing {

struct EpisodeOutcome {
  EpisodeMetrics metrics;
  double min_agent_distance = std::numeric_limits<double>::infinity();     // metres
  double min_obstacle_distance = std::numeric_limits<double>::infinity();  // metres, to centres
  std::vector<AgentKinematics> final_states;
  std::vector<Vec2> goals;
};

inline EpisodeOutcome run_episode(const ScenarioConfig& config, Policy& policy, std::uint64_t seed) {
  ScenarioConfig evaluation = config;
  evaluation.episode.arrival_mode = ArrivalMode::kStop;
  Arena arena(evaluation);
  arena.reset(seed);
  RowMatrix obs(arena.num_agents(), arena.obs_dim());
  RowMatrix actions;
  EpisodeOutcome outcome;
  while (!arena.done()) {
    std::copy_n(arena.observations(), obs.size(), obs.data());
    policy.act(obs, actions);
    arena.step(actions.data());
    for (int i = 0; i < arena.num_agents(); ++i) {
      const AgentKinematics& a = arena.agent_kinematics(i);
      for (int j = i + 1; j < arena.num_agents(); ++j) {
        const AgentKinematics& b = arena.agent_kinematics(j);
        outcome.min_agent_distance = std::min(outcome.min_agent_distance, std::hypot(a.x - b.x, a.y - b.y));
      }
      for (const Obstacle& o : arena.obstacles()) {
        outcome.min_obstacle_distance =
            std::min(outcome.min_obstacle_distance, std::hypot(a.x - o.x, a.y - o.y));
      }
    }
  }
  outcome.metrics = arena.metrics();
  for (int i = 0; i < arena.num_agents(); ++i) {
    outcome.final_states.push_back(arena.agent_kinematics(i));
    outcome.goals.push_back(arena.goal(i));
  }
  return outcome;
}

}  // namespace mact::common::testing
