#include "common/sim/reward.h"

#include <gtest/gtest.h>

#include <vector>

namespace mact::common {
namespace {

TEST(RewardTest, ProgressOfOneCentimetreIsOne) {
  const ScenarioConfig c;
  EXPECT_NEAR(compute_reward(c.reward, c.episode.arrival_radius, {0.50, 0.49, 0}), 1.0, 1e-5);
  EXPECT_NEAR(compute_reward(c.reward, c.episode.arrival_radius, {0.49, 0.50, 0}), -1.0, 1e-5);
  EXPECT_NEAR(compute_reward(c.reward, c.episode.arrival_radius, {0.5, 0.5, 0}), 0.0, 1e-12);
}

TEST(RewardTest, EachCollisionAddsMinus035) {
  const ScenarioConfig c;
  EXPECT_NEAR(compute_reward(c.reward, c.episode.arrival_radius, {0.5, 0.5, 1}), -0.35, 1e-9);
  EXPECT_NEAR(compute_reward(c.reward, c.episode.arrival_radius, {0.5, 0.5, 2}), -0.70, 1e-9);
  EXPECT_NEAR(compute_reward(c.reward, c.episode.arrival_radius, {0.50, 0.49, 2}), 0.30, 1e-5);
}

TEST(RewardTest, ArrivalAdds005InsideTheRadiusOnly) {
  const ScenarioConfig c;
  EXPECT_NEAR(compute_reward(c.reward, 0.03, {0.035, 0.029, 0}), 0.6 + 0.05, 1e-5);
  EXPECT_NEAR(compute_reward(c.reward, 0.03, {0.035, 0.031, 0}), 0.4, 1e-5);
  EXPECT_NEAR(compute_reward(c.reward, 0.03, {0.01, 0.01, 0}), 0.05, 1e-9);
}

TEST(RewardTest, CollisionCountCoversAgentsObstaclesAndWalls) {
  ScenarioConfig c;
  c.arena.obstacles = {{0.0, 0.0, 0.1}};
  // Agent 0 at (0.14, 0): obstacle centre 0.14 < 0.15 (1), agent 1 at 0.07 (1),
  // agent 2 at 0.09 (0).
  std::vector<Vec2> p = {{0.14, 0.0}, {0.21, 0.0}, {0.14, 0.09}};
  EXPECT_EQ(count_collisions(c, p, 0), 2);
  EXPECT_EQ(count_collisions(c, p, 2), 0);  // 0.09 from agent 0, 0.1140 from agent 1, 0.166 from obstacle
  const CollisionCounts k0 = count_collisions_by_kind(c, p, 0);
  EXPECT_EQ(k0.agents, 1);
  EXPECT_EQ(k0.obstacles, 1);
  EXPECT_EQ(k0.walls, 0);
  EXPECT_EQ(danger_kinds(k0), kDangerAgent | kDangerObstacle);
  EXPECT_EQ(danger_kinds(count_collisions_by_kind(c, p, 2)), 0);
  // In a corner, touching two walls.
  std::vector<Vec2> corner = {{0.959, -0.959}};
  EXPECT_EQ(count_collisions(c, corner, 0), 2);
  EXPECT_EQ(count_collisions_by_kind(c, corner, 0).walls, 2);
  EXPECT_EQ(danger_kinds(count_collisions_by_kind(c, corner, 0)), kDangerWall);
  std::vector<Vec2> near_wall = {{0.95, 0.0}};  // 6 mm gap > 2 mm margin
  EXPECT_EQ(count_collisions(c, near_wall, 0), 0);
}

TEST(RewardTest, ObstacleDangerDistanceFollowsEachCylindersRadius) {
  ScenarioConfig c;
  // A 0.20 m cylinder at (0, 0) and a 0.05 m one at (0.6, 0): the same 0.05 m
  // of clearance beyond the cylinder's surface and the robot's (0.04 + 0.01).
  c.arena.obstacles = {{0.0, 0.0, 0.20}, {0.6, 0.0, 0.05}};
  EXPECT_DOUBLE_EQ(c.danger.obstacle_danger_distance(0.10), 0.15) << "exactly the paper's 0.15 m";
  EXPECT_NEAR(c.danger.obstacle_danger_distance(0.20), 0.25, 1e-12);
  EXPECT_NEAR(c.danger.obstacle_danger_distance(0.05), 0.10, 1e-12);
  const std::vector<Vec2> near_large = {{0.24, 0.0}};   // 0.24 < 0.25: danger (0.15 would miss it)
  const std::vector<Vec2> clear_large = {{0.26, 0.0}};
  const std::vector<Vec2> near_small = {{0.6, 0.095}};  // 0.095 < 0.10: danger
  const std::vector<Vec2> clear_small = {{0.6, 0.12}};  // 0.12 < 0.15 but clear of the small one
  EXPECT_EQ(count_collisions_by_kind(c, near_large, 0).obstacles, 1);
  EXPECT_EQ(count_collisions_by_kind(c, clear_large, 0).obstacles, 0);
  EXPECT_EQ(count_collisions_by_kind(c, near_small, 0).obstacles, 1);
  EXPECT_EQ(count_collisions_by_kind(c, clear_small, 0).obstacles, 0);
}

TEST(RewardTest, ProximityCostRampsOverTheBandOutsideTheDangerDistances) {
  ScenarioConfig c;
  c.arena.obstacles = {{0.0, 0.0, 0.1}};
  // Off by default: no load, the paper's reward.
  std::vector<Vec2> p = {{0.17, 0.0}, {0.27, 0.0}, {0.17, 0.5}};
  EXPECT_EQ(proximity_load(c, p, 0), 0.0);
  c.reward.c_proximity = -0.2;
  c.reward.proximity_margin = 0.04;
  // Agent 0: obstacle centre at 0.17, band 0.19 -> 0.15: (0.19 - 0.17) / 0.04 = 0.5;
  // agent 1 at 0.10, band 0.12 -> 0.08: (0.12 - 0.10) / 0.04 = 0.5; agent 2 at 0.5: 0.
  EXPECT_NEAR(proximity_load(c, p, 0), 1.0, 1e-12);
  // Agent 2 is far from everything.
  EXPECT_EQ(proximity_load(c, p, 2), 0.0);
  // Inside the danger distance the load saturates at 1 (the collision term takes over).
  std::vector<Vec2> touching = {{0.5, 0.5}, {0.56, 0.5}};
  EXPECT_NEAR(proximity_load(c, touching, 0), 1.0, 1e-12);
  EXPECT_NEAR(compute_reward(c.reward, 0.03, {0.5, 0.5, 1, 1.0}), -0.35 - 0.2, 1e-9);
  EXPECT_NEAR(compute_reward(c.reward, 0.03, {0.5, 0.5, 0, 0.5}), -0.1, 1e-9);
  // Agents only: the obstacle's 0.5 drops out, the neighbour's 0.5 stays, and
  // danger still counts the obstacle.
  c.reward.proximity_obstacles = false;
  EXPECT_NEAR(proximity_load(c, p, 0), 0.5, 1e-12);
  EXPECT_NEAR(proximity_load(c, p, 1), 0.5, 1e-12);
  std::vector<Vec2> at_obstacle = {{0.12, 0.0}};
  EXPECT_EQ(proximity_load(c, at_obstacle, 0), 0.0);
  EXPECT_EQ(count_collisions_by_kind(c, at_obstacle, 0).obstacles, 1);
}

}  // namespace
}  // namespace mact::common
