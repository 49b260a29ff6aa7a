#include "common/sim/reward.h"

#include <algorithm>
#include <cmath>

namespace mact::common {

double compute_reward(const RewardConfig& reward, double arrival_radius, const RewardInput& step) {
  double r = reward.w_goal * (step.previous_goal_distance - step.goal_distance);
  if (step.goal_distance < arrival_radius) r += reward.r_arrival;
  r += reward.c_collision * step.collisions;
  r += reward.c_proximity * step.proximity;
  return r;
}

std::uint8_t danger_kinds(const CollisionCounts& counts) {
  std::uint8_t mask = 0;
  if (counts.agents > 0) mask |= kDangerAgent;
  if (counts.obstacles > 0) mask |= kDangerObstacle;
  if (counts.walls > 0) mask |= kDangerWall;
  return mask;
}

int count_collisions(const ScenarioConfig& config, std::span<const Vec2> agent_positions,
                     int self_index) {
  return count_collisions_by_kind(config, agent_positions, self_index).total();
}

CollisionCounts count_collisions_by_kind(const ScenarioConfig& config,
                                         std::span<const Vec2> agent_positions, int self_index) {
  const Vec2 position = agent_positions[static_cast<std::size_t>(self_index)];
  const int num_agents = static_cast<int>(agent_positions.size());
  CollisionCounts collisions;
  const double agent_d2 = config.danger.agent_distance * config.danger.agent_distance;
  for (int j = 0; j < num_agents; ++j) {
    if (j == self_index) continue;
    const double dx = agent_positions[static_cast<std::size_t>(j)].x - position.x;
    const double dy = agent_positions[static_cast<std::size_t>(j)].y - position.y;
    if (dx * dx + dy * dy < agent_d2) ++collisions.agents;
  }
  const double obstacle_d2 = config.danger.obstacle_distance * config.danger.obstacle_distance;
  for (const Obstacle& o : config.arena.obstacles) {
    const double dx = o.x - position.x;
    const double dy = o.y - position.y;
    if (dx * dx + dy * dy < obstacle_d2) ++collisions.obstacles;
  }
  const double touch = config.agents.radius + config.danger.wall_contact_margin;
  const double h = config.arena.half_size;
  if (h - position.x <= touch) ++collisions.walls;
  if (h + position.x <= touch) ++collisions.walls;
  if (h - position.y <= touch) ++collisions.walls;
  if (h + position.y <= touch) ++collisions.walls;
  return collisions;
}

double proximity_load(const ScenarioConfig& config, std::span<const Vec2> agent_positions,
                      int self_index) {
  const double margin = config.reward.proximity_margin;
  if (margin <= 0.0) return 0.0;
  const Vec2 position = agent_positions[static_cast<std::size_t>(self_index)];
  auto band = [margin](double dx, double dy, double danger) {
    const double d = std::hypot(dx, dy);
    return std::clamp((danger + margin - d) / margin, 0.0, 1.0);
  };
  double load = 0.0;
  for (std::size_t j = 0; j < agent_positions.size(); ++j) {
    if (static_cast<int>(j) == self_index) continue;
    load += band(agent_positions[j].x - position.x, agent_positions[j].y - position.y,
                 config.danger.agent_distance);
  }
  for (const Obstacle& o : config.arena.obstacles) {
    load += band(o.x - position.x, o.y - position.y, config.danger.obstacle_distance);
  }
  return load;
}

}  // namespace mact::common
