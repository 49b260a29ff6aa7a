#include "common/sim/reward.h"

#include <algorithm>
#include <cmath>

namespace mact::common {

double compute_reward(const RewardConfig& reward, double arrival_radius, const RewardInput& step) {
  double r = reward.w_goal * (step.previous_goal_distance - step.goal_distance);
  if (step.goal_distance < arrival_radius) r += reward.r_arrival;
  r += reward.c_collision * step.collisions;
  r += reward.c_proximity * step.proximity;
  if (step.terminal_arrival) r += reward.terminal_arrival_bonus;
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
  return count_collisions_by_kind(config, config.arena.obstacles, agent_positions, self_index);
}

CollisionCounts count_collisions_by_kind(const ScenarioConfig& config,
                                         std::span<const Obstacle> obstacles,
                                         std::span<const Vec2> agent_positions, int self_index) {
  const Vec2 position = agent_positions[static_cast<std::size_t>(self_index)];
  const int num_agents = static_cast<int>(agent_positions.size());
  const double margin = config.reward.proximity_margin;
  CollisionCounts collisions;
  // One pass per kind: a centre at squared distance d2 is in danger below
  // `danger` and adds to the proximity load inside danger + band_margin
  // (the band's width for this kind; 0 = no load).
  auto visit = [&](double dx, double dy, double danger, double band_margin, int& count) {
    const double d2 = dx * dx + dy * dy;
    if (d2 < danger * danger) ++count;
    const double band = danger + band_margin;
    if (band_margin > 0.0 && d2 < band * band) {
      collisions.proximity += std::clamp((band - std::hypot(dx, dy)) / band_margin, 0.0, 1.0);
    }
  };
  for (int j = 0; j < num_agents; ++j) {
    if (j == self_index) continue;
    visit(agent_positions[static_cast<std::size_t>(j)].x - position.x,
          agent_positions[static_cast<std::size_t>(j)].y - position.y, config.danger.agent_distance,
          margin, collisions.agents);
  }
  const double obstacle_margin = config.reward.proximity_obstacles ? margin : 0.0;
  for (const Obstacle& o : obstacles) {
    visit(o.x - position.x, o.y - position.y, config.danger.obstacle_danger_distance(o.radius), obstacle_margin,
          collisions.obstacles);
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
  return count_collisions_by_kind(config, agent_positions, self_index).proximity;
}

}  // namespace mact::common
