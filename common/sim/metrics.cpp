#include "common/sim/metrics.h"

#include <cmath>
#include <limits>

#include "common/check.h"
#include "common/sim/reward.h"

namespace mact::common {

void EpisodeRecorder::begin(std::span<const Vec2> starts, std::span<const Vec2> goals,
                            double v_max, double dt) {
  MACT_CHECK(starts.size() == goals.size()) << starts.size() << " starts, " << goals.size()
                                            << " goals";
  MACT_CHECK(v_max > 0.0 && dt > 0.0) << "v_max = " << v_max << ", dt = " << dt;
  v_max_ = v_max;
  dt_ = dt;
  steps_ = 0;
  const std::size_t n = starts.size();
  goals_.assign(goals.begin(), goals.end());
  agents_.assign(n, AgentMetrics{});
  state_.assign(n, AgentState{});
  for (std::size_t i = 0; i < n; ++i) {
    agents_[i].straight_distance = std::hypot(goals[i].x - starts[i].x, goals[i].y - starts[i].y);
    state_[i].last_position = starts[i];
    state_[i].final_position = starts[i];
  }
}

void EpisodeRecorder::record_step(std::span<const Vec2> positions,
                                  std::span<const std::uint8_t> acted,
                                  std::span<const std::uint8_t> danger,
                                  std::span<const std::uint8_t> arrived,
                                  std::span<const float> rewards) {
  const std::size_t n = agents_.size();
  MACT_CHECK(positions.size() == n && acted.size() == n && danger.size() == n &&
             arrived.size() == n && rewards.size() == n)
      << "record_step: every span needs " << n << " entries";
  ++steps_;
  for (std::size_t i = 0; i < n; ++i) {
    AgentMetrics& m = agents_[i];
    AgentState& s = state_[i];
    if (acted[i]) m.episode_return += rewards[i];
    s.final_position = positions[i];
    if (m.arrived) continue;  // Path, danger and collisions count up to the first arrival.
    m.path_length +=
        std::hypot(positions[i].x - s.last_position.x, positions[i].y - s.last_position.y);
    s.last_position = positions[i];
    ++m.steps_before_arrival;
    const bool in_danger = danger[i] != 0;
    if (in_danger) ++m.danger_steps;
    if (danger[i] & kDangerAgent) ++m.danger_steps_agents;
    if (danger[i] & kDangerObstacle) ++m.danger_steps_obstacles;
    if (danger[i] & kDangerWall) ++m.danger_steps_walls;
    if (in_danger && !s.was_in_danger) ++m.collisions;
    s.was_in_danger = in_danger;
    if (arrived[i]) {
      m.arrived = true;
      m.steps_to_arrival = steps_;
    }
  }
}

EpisodeMetrics EpisodeRecorder::metrics() const {
  EpisodeMetrics e;
  e.steps = steps_;
  e.agents = agents_;
  long long danger_steps = 0;
  long long danger_agents = 0;
  long long danger_obstacles = 0;
  long long danger_walls = 0;
  long long steps_before_arrival = 0;
  double sum_path = 0.0;
  double sum_extra_distance = 0.0;
  double sum_extra_steps = 0.0;
  double sum_return = 0.0;
  int last_arrival = 0;
  for (std::size_t i = 0; i < e.agents.size(); ++i) {
    AgentMetrics& m = e.agents[i];
    const Vec2 end = state_[i].final_position;
    m.final_goal_distance = std::hypot(goals_[i].x - end.x, goals_[i].y - end.y);
    m.extra_distance = m.path_length - m.straight_distance;
    if (m.arrived) {
      const int min_steps = static_cast<int>(std::ceil(m.straight_distance / (v_max_ * dt_)));
      m.extra_steps = m.steps_to_arrival - min_steps;
      ++e.num_arrived;
      sum_path += m.path_length;
      sum_extra_distance += m.extra_distance;
      sum_extra_steps += m.extra_steps;
      last_arrival = std::max(last_arrival, m.steps_to_arrival);
    }
    danger_steps += m.danger_steps;
    danger_agents += m.danger_steps_agents;
    danger_obstacles += m.danger_steps_obstacles;
    danger_walls += m.danger_steps_walls;
    steps_before_arrival += m.steps_before_arrival;
    e.collisions += m.collisions;
    sum_return += m.episode_return;
  }
  const int n = static_cast<int>(e.agents.size());
  e.success = n > 0 && e.num_arrived == n;
  e.last_arrival_time = e.success ? last_arrival * dt_ : -1.0;
  auto rate = [&](long long steps) {
    return steps_before_arrival > 0
               ? static_cast<double>(steps) / static_cast<double>(steps_before_arrival)
               : 0.0;
  };
  e.danger_rate = rate(danger_steps);
  e.danger_rate_agents = rate(danger_agents);
  e.danger_rate_obstacles = rate(danger_obstacles);
  e.danger_rate_walls = rate(danger_walls);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  e.mean_path_length = e.num_arrived > 0 ? sum_path / e.num_arrived : nan;
  e.mean_extra_distance = e.num_arrived > 0 ? sum_extra_distance / e.num_arrived : nan;
  e.mean_extra_steps = e.num_arrived > 0 ? sum_extra_steps / e.num_arrived : nan;
  e.mean_return = n > 0 ? sum_return / n : 0.0;
  return e;
}

}  // namespace mact::common
