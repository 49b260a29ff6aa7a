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

}  // namespace
}  // namespace mact::common
