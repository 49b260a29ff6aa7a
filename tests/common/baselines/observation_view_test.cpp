#include "common/baselines/observation_view.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/sim/observation.h"

namespace mact::common {
namespace {

// Float storage: values are recovered to float precision times their scale.
constexpr double kTolerance = 1e-6;

Vec2 rotate_into(double heading, double x, double y) {
  const double c = std::cos(heading);
  const double s = std::sin(heading);
  return {c * x + s * y, -s * x + c * y};
}

TEST(ObservationViewTest, DecodesHandBuiltStatesBackToRobotFrameQuantities) {
  ScenarioConfig scenario;
  const ObservationSpec spec = make_observation_spec(scenario);
  AgentKinematics self;
  self.x = 0.62;
  self.y = -0.31;
  self.heading = 2.3;
  self.v = 0.11;
  self.omega = -1.7;
  self.vx = 0.11 * std::cos(2.3);
  self.vy = 0.11 * std::sin(2.3);
  const Vec2 goal{-0.4, 0.5};

  std::vector<NeighbourState> agents(4);
  agents[0].kinematics = self;  // self_index 0: skipped
  agents[1].kinematics = {0.72, -0.21, 0.3, 0.05, 0.0, 0.03, -0.04};  // 0.141 m away
  agents[2].kinematics = {0.50, -0.55, -1.0, 0.0, 0.0, 0.0, 0.0};     // 0.268 m away (arrived)
  agents[2].arrived = true;
  agents[3].kinematics = {0.10, 0.30, 0.0, 0.1, 0.0, 0.1, 0.0};       // 0.80 m: out of range
  std::vector<Obstacle> obstacles = {{0.45, -0.20, 0.1}, {0.0, 0.0, 0.1}, {0.9, -0.1, 0.1}};

  ObservationInput input;
  input.self = self;
  input.goal = goal;
  input.agents = agents;
  input.self_index = 0;
  input.obstacles = obstacles;
  input.arena_half_size = 1.0;
  std::vector<float> obs(static_cast<std::size_t>(spec.dim()));
  build_observation(spec, input, obs.data());

  const ObservationView view(spec, obs.data());
  const Vec2 goal_robot = rotate_into(self.heading, goal.x - self.x, goal.y - self.y);
  EXPECT_NEAR(view.goal().x, goal_robot.x, kTolerance);
  EXPECT_NEAR(view.goal().y, goal_robot.y, kTolerance);
  EXPECT_NEAR(view.goal_distance(), std::hypot(goal.x - self.x, goal.y - self.y), kTolerance);
  EXPECT_NEAR(view.position().x, self.x, kTolerance);
  EXPECT_NEAR(view.position().y, self.y, kTolerance);
  EXPECT_NEAR(view.heading(), self.heading, kTolerance);
  EXPECT_NEAR(view.v(), self.v, kTolerance);
  EXPECT_NEAR(view.omega(), self.omega, 1e-5);

  // Neighbours nearest first: agent 1 then agent 2; agent 3 is out of range.
  ASSERT_EQ(view.max_neighbours(), 6);
  const int expected[2] = {1, 2};
  for (int k = 0; k < 2; ++k) {
    const AgentKinematics& other = agents[static_cast<std::size_t>(expected[k])].kinematics;
    ASSERT_TRUE(view.neighbour_present(k)) << k;
    const Vec2 p = rotate_into(self.heading, other.x - self.x, other.y - self.y);
    const Vec2 rv = rotate_into(self.heading, other.vx - self.vx, other.vy - self.vy);
    const Vec2 av = rotate_into(self.heading, other.vx, other.vy);
    EXPECT_NEAR(view.neighbour_position(k).x, p.x, kTolerance);
    EXPECT_NEAR(view.neighbour_position(k).y, p.y, kTolerance);
    EXPECT_NEAR(view.neighbour_relative_velocity(k).x, rv.x, kTolerance);
    EXPECT_NEAR(view.neighbour_relative_velocity(k).y, rv.y, kTolerance);
    // Own velocity is purely forward here, so the absolute one is exact too.
    EXPECT_NEAR(view.neighbour_velocity(k).x, av.x, kTolerance);
    EXPECT_NEAR(view.neighbour_velocity(k).y, av.y, kTolerance);
  }
  for (int k = 2; k < view.max_neighbours(); ++k) EXPECT_FALSE(view.neighbour_present(k)) << k;

  // Obstacles: (0.45,-0.2) at 0.20 m, (0.9,-0.1) at 0.35 m; the centre one is 0.69 m away.
  ASSERT_EQ(view.max_obstacles(), 3);
  const int expected_obstacles[2] = {0, 2};
  for (int k = 0; k < 2; ++k) {
    const Obstacle& o = obstacles[static_cast<std::size_t>(expected_obstacles[k])];
    ASSERT_TRUE(view.obstacle_present(k)) << k;
    const Vec2 p = rotate_into(self.heading, o.x - self.x, o.y - self.y);
    EXPECT_NEAR(view.obstacle_position(k).x, p.x, kTolerance);
    EXPECT_NEAR(view.obstacle_position(k).y, p.y, kTolerance);
  }
  EXPECT_FALSE(view.obstacle_present(2));

  // Walls: x=+1 at 0.38 m (in range), x=-1 at 1.62, y=+1 at 1.31 (clipped), y=-1 at 0.69.
  EXPECT_NEAR(view.wall_distance(0), 0.38, kTolerance);
  EXPECT_TRUE(view.wall_in_range(0));
  for (int k = 1; k < 4; ++k) {
    EXPECT_NEAR(view.wall_distance(k), 0.4, kTolerance) << k;
    EXPECT_FALSE(view.wall_in_range(k)) << k;
  }
  const Vec2 towards_x_wall = rotate_into(self.heading, 1.0, 0.0);
  EXPECT_NEAR(view.wall_direction(0).x, towards_x_wall.x, kTolerance);
  EXPECT_NEAR(view.wall_direction(0).y, towards_x_wall.y, kTolerance);
  const Vec2 towards_low_wall = rotate_into(self.heading, 0.0, -1.0);
  EXPECT_NEAR(view.wall_direction(3).x, towards_low_wall.x, kTolerance);
  EXPECT_NEAR(view.wall_direction(3).y, towards_low_wall.y, kTolerance);
}

TEST(ObservationViewTest, ScalesFollowTheSpec) {
  ScenarioConfig scenario;
  scenario.observation.perception_range = 0.3;
  scenario.observation.goal_scale = 2.0;
  scenario.observation.max_neighbours = 2;
  scenario.observation.max_obstacles = 1;
  const ObservationSpec spec = make_observation_spec(scenario);
  AgentKinematics self;  // at the origin facing +x
  std::vector<NeighbourState> agents(1);
  agents[0].kinematics = {0.2, 0.1, 0.0, 0.0, 0.0, -0.1, 0.05};
  ObservationInput input;
  input.self = self;
  input.goal = {1.5, -0.7};
  input.agents = agents;
  std::vector<float> obs(static_cast<std::size_t>(spec.dim()));
  build_observation(spec, input, obs.data());
  const ObservationView view(spec, obs.data());
  EXPECT_NEAR(view.goal().x, 1.5, kTolerance);
  EXPECT_NEAR(view.goal().y, -0.7, kTolerance);
  ASSERT_TRUE(view.neighbour_present(0));
  EXPECT_NEAR(view.neighbour_position(0).x, 0.2, kTolerance);
  EXPECT_NEAR(view.neighbour_position(0).y, 0.1, kTolerance);
  EXPECT_NEAR(view.neighbour_velocity(0).x, -0.1, kTolerance);
  EXPECT_NEAR(view.neighbour_velocity(0).y, 0.05, kTolerance);
  EXPECT_FALSE(view.neighbour_present(1));
  EXPECT_FALSE(view.obstacle_present(0));
}

}  // namespace
}  // namespace mact::common
