// The safety filter (common/sim/safety_filter.h): the bound on each step's
// closing distance, exact numbers; and in the arena, robots that drive straight
// at their goals through one another never enter a danger state with it on.
#include "common/sim/safety_filter.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "common/sim/arena.h"
#include "common/sim/go_to_goal.h"
#include "common/sim/wheels.h"
#include "common/util/config_error.h"

namespace mact::common {
namespace {

ScenarioConfig filter_config() {
  ScenarioConfig c;
  c.safety_filter.enabled = true;
  c.safety_filter.margin = 0.005;
  c.safety_filter.gain = 0.5;
  return c;
}

// Forward speed (m/s) of an action.
double forward_speed(const ScenarioConfig& c, const float* action) {
  return wheels_to_twist(action_to_wheel_speeds(action, c.agents.v_max), c.agents.axle_length).v;
}
double yaw_rate(const ScenarioConfig& c, const float* action) {
  return wheels_to_twist(action_to_wheel_speeds(action, c.agents.v_max), c.agents.axle_length).omega;
}

TEST(SafetyFilterTest, StraightAtACylinderClosesAtMostGainTimesTheGap) {
  const ScenarioConfig c = filter_config();
  const Obstacle cylinder{0.0, 0.0, 0.10};
  const double d_min = c.danger.obstacle_danger_distance(0.10) + c.safety_filter.margin;  // 0.155
  const double d = 0.165;  // 1 cm beyond d_min: a full step (4.5 mm) would close 4.5 mm, half the gap is 5 mm
  const std::vector<SafetyRobot> robots = {{-d, 0.0, 0.0, true}};
  const std::vector<Obstacle> obstacles = {cylinder};
  std::array<float, 2> action = {1.0F, 1.0F};
  EXPECT_EQ(filter_actions(c, {robots, obstacles, 1.0, c.episode.dt}, action.data()), 0);  // 4.48 mm < 5 mm: allowed
  EXPECT_FLOAT_EQ(action[0], 1.0F);

  const double closer = d_min + 0.004;  // half the gap: 2 mm per step
  const std::vector<SafetyRobot> near = {{-closer, 0.0, 0.0, true}};
  action = {1.0F, 1.0F};
  EXPECT_EQ(filter_actions(c, {near, obstacles, 1.0, c.episode.dt}, action.data()), 1);
  EXPECT_NEAR(forward_speed(c, action.data()) * c.episode.dt, 0.5 * 0.004, 1e-7);
  EXPECT_NEAR(yaw_rate(c, action.data()), 0.0, 1e-9);
}

TEST(SafetyFilterTest, AwayAndSidewaysAreNotLimitedInsideStopsApproachButKeepsTheTurn) {
  const ScenarioConfig c = filter_config();
  const std::vector<Obstacle> obstacles = {{0.0, 0.0, 0.10}};
  // Inside the danger distance, facing away: full speed is allowed.
  std::vector<SafetyRobot> robots = {{-0.14, 0.0, std::numbers::pi, true}};
  std::array<float, 2> action = {1.0F, 1.0F};
  EXPECT_EQ(filter_actions(c, {robots, obstacles, 1.0, c.episode.dt}, action.data()), 0);
  // Sideways (heading +y, the cylinder along +x): the closing rate is 0.
  robots = {{-0.16, 0.0, std::numbers::pi / 2, true}};
  EXPECT_EQ(filter_actions(c, {robots, obstacles, 1.0, c.episode.dt}, action.data()), 0);
  // Inside, facing it, turning left while driving: v -> 0, the yaw rate kept.
  robots = {{-0.14, 0.0, 0.0, true}};
  action = {0.2F, 1.0F};
  const double omega = yaw_rate(c, action.data());
  EXPECT_EQ(filter_actions(c, {robots, obstacles, 1.0, c.episode.dt}, action.data()), 1);
  EXPECT_NEAR(forward_speed(c, action.data()), 0.0, 1e-7);
  EXPECT_NEAR(yaw_rate(c, action.data()), omega, 1e-6);
  EXPECT_NEAR(action[0], -0.4F, 1e-6);
  EXPECT_NEAR(action[1], 0.4F, 1e-6);
  // Reversing into it from the other side is limited too.
  robots = {{-0.14, 0.0, std::numbers::pi, true}};
  action = {-1.0F, -1.0F};
  EXPECT_EQ(filter_actions(c, {robots, obstacles, 1.0, c.episode.dt}, action.data()), 1);
  EXPECT_NEAR(forward_speed(c, action.data()), 0.0, 1e-7);
}

TEST(SafetyFilterTest, TwoMovingRobotsEachTakeHalfTheGapAStaticOneLeavesAllOfIt) {
  const ScenarioConfig c = filter_config();
  const double gap = 0.004;  // beyond agent_distance + margin = 0.085
  const double d = c.danger.agent_distance + c.safety_filter.margin + gap;
  std::vector<SafetyRobot> robots = {{-d / 2, 0.0, 0.0, true}, {d / 2, 0.0, std::numbers::pi, true}};
  std::array<float, 4> actions = {1.0F, 1.0F, 1.0F, 1.0F};
  EXPECT_EQ(filter_actions(c, {robots, {}, 1.0, c.episode.dt}, actions.data()), 2);
  EXPECT_NEAR(forward_speed(c, actions.data()) * c.episode.dt, 0.25 * gap, 1e-7);
  EXPECT_NEAR(forward_speed(c, actions.data() + 2) * c.episode.dt, 0.25 * gap, 1e-7);
  // The second robot does not move (arrived in stop mode): the first takes the whole share,
  // and the static robot's action is left alone.
  robots[1].moving = false;
  actions = {1.0F, 1.0F, 0.3F, -0.3F};
  EXPECT_EQ(filter_actions(c, {robots, {}, 1.0, c.episode.dt}, actions.data()), 1);
  EXPECT_NEAR(forward_speed(c, actions.data()) * c.episode.dt, 0.5 * gap, 1e-7);
  EXPECT_FLOAT_EQ(actions[2], 0.3F);
  EXPECT_FLOAT_EQ(actions[3], -0.3F);
}

TEST(SafetyFilterTest, WallsBoundTheRobotToo) {
  const ScenarioConfig c = filter_config();
  const double wall_min = c.agents.radius + c.danger.wall_contact_margin + c.safety_filter.margin;
  const std::vector<SafetyRobot> robots = {{1.0 - wall_min - 0.002, 0.0, 0.0, true}};
  std::array<float, 2> action = {1.0F, 1.0F};
  EXPECT_EQ(filter_actions(c, {robots, {}, 1.0, c.episode.dt}, action.data()), 1);
  EXPECT_NEAR(forward_speed(c, action.data()) * c.episode.dt, 0.5 * 0.002, 1e-7);
}

// The default 10-agent circle crossing driven by the go-to-goal controller,
// which ignores everything in its way: robots meet in the centre. Without the
// filter they spend steps in danger; with it none, and the report counts the
// changed actions.
TEST(SafetyFilterTest, GoToGoalThroughTheCentreNeverEntersDangerWithTheFilter) {
  ScenarioConfig c;
  c.agents.num_agents = 10;
  c.episode.max_steps = 600;
  c.starts.jitter = false;
  const auto run = [](const ScenarioConfig& config) {
    Arena arena(config);
    arena.reset(7);
    std::vector<float> actions(static_cast<std::size_t>(2 * arena.num_agents()), 0.0F);
    while (!arena.done()) {
      for (int i = 0; i < arena.num_agents(); ++i) {
        const auto a = go_to_goal(arena.agent_kinematics(i), arena.goal(i));
        actions[static_cast<std::size_t>(2 * i)] = a[0];
        actions[static_cast<std::size_t>(2 * i + 1)] = a[1];
      }
      arena.step(actions.data());
    }
    return arena.metrics();
  };
  const EpisodeMetrics off = run(c);
  c.safety_filter.enabled = true;
  const EpisodeMetrics on = run(c);
  EXPECT_GT(off.danger_rate, 0.01);
  EXPECT_EQ(off.filtered_steps, 0);
  EXPECT_EQ(on.danger_rate, 0.0);
  EXPECT_EQ(on.collisions, 0);
  EXPECT_GT(on.filtered_steps, 0);
}

TEST(SafetyFilterTest, ConfigIsReadAndChecked) {
  YAML::Node node = YAML::Load("safety_filter: {enabled: true, margin: 0.01, gain: 0.25}");
  const ScenarioConfig c = scenario_config_from_yaml(node, "t.yaml");
  EXPECT_TRUE(c.safety_filter.enabled);
  EXPECT_DOUBLE_EQ(c.safety_filter.margin, 0.01);
  EXPECT_DOUBLE_EQ(c.safety_filter.gain, 0.25);
  EXPECT_THROW(scenario_config_from_yaml(YAML::Load("safety_filter: {gain: 0}"), "t.yaml"), ConfigError);
  EXPECT_THROW(scenario_config_from_yaml(YAML::Load("safety_filter: {gain: 1.5}"), "t.yaml"), ConfigError);
  EXPECT_THROW(scenario_config_from_yaml(YAML::Load("safety_filter: {margin: -0.1}"), "t.yaml"), ConfigError);
  EXPECT_THROW(scenario_config_from_yaml(YAML::Load("safety_filter: {enable: true}"), "t.yaml"), ConfigError);
}

}  // namespace
}  // namespace mact::common
