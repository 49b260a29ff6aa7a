#include "common/sim/scenario_config.h"

#include <gtest/gtest.h>

#include <string>

#include "common/util/config_error.h"

namespace mact::common {
namespace {

std::string error_of(const ScenarioConfig& config) {
  try {
    config.validate();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

std::string error_of_yaml(const std::string& text) {
  try {
    scenario_config_from_yaml(YAML::Load(text), "test.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ScenarioConfigTest, DefaultsAreThePaperNumbersAndValid) {
  const ScenarioConfig c;
  EXPECT_NO_THROW(c.validate());
  EXPECT_DOUBLE_EQ(c.arena.half_size, 1.0);
  ASSERT_EQ(c.arena.obstacles.size(), 5U);
  EXPECT_DOUBLE_EQ(c.arena.obstacles[0].x, 0.0);
  EXPECT_DOUBLE_EQ(c.arena.obstacles[0].radius, 0.10);
  EXPECT_DOUBLE_EQ(c.agents.radius, 0.04);
  EXPECT_DOUBLE_EQ(c.agents.v_max, 0.14);
  EXPECT_DOUBLE_EQ(c.agents.wheel_radius, 0.0205);
  EXPECT_DOUBLE_EQ(c.agents.axle_length, 0.052);
  EXPECT_DOUBLE_EQ(c.starts.circle_radius, 0.85);
  EXPECT_DOUBLE_EQ(c.episode.dt, 0.032);
  EXPECT_EQ(c.episode.max_steps, 1000);
  EXPECT_DOUBLE_EQ(c.episode.arrival_radius, 0.03);
  EXPECT_EQ(c.episode.arrival_mode, ArrivalMode::kStop);
  EXPECT_TRUE(c.episode.arrival_terminal);
  EXPECT_DOUBLE_EQ(c.observation.perception_range, 0.4);
  EXPECT_DOUBLE_EQ(c.danger.agent_distance, 0.08);
  EXPECT_DOUBLE_EQ(c.danger.obstacle_distance, 0.15);
  EXPECT_DOUBLE_EQ(c.reward.w_goal, 100.0);
  EXPECT_DOUBLE_EQ(c.reward.r_arrival, 0.05);
  EXPECT_DOUBLE_EQ(c.reward.c_collision, -0.35);
  EXPECT_NEAR(c.omega_max(), 2 * 0.14 / 0.052, 1e-12);
  EXPECT_EQ(c.min_steps_for(1.7), 380);  // 1.7 / 0.00448 = 379.46
}

TEST(ScenarioConfigTest, DeployConfigsLoad) {
  const ScenarioConfig five = load_scenario_config("deploy/configs/scenario_5.yaml");
  EXPECT_EQ(five.agents.num_agents, 5);
  const ScenarioConfig ten = load_scenario_config("deploy/configs/scenario_10.yaml");
  EXPECT_EQ(ten.agents.num_agents, 10);
  EXPECT_EQ(ten.arena.obstacles.size(), 5U);
  EXPECT_DOUBLE_EQ(ten.arena.obstacles[1].x, 0.45);
}

TEST(ScenarioConfigTest, NegativeRadiusNamesTheField) {
  ScenarioConfig c;
  c.agents.radius = -0.04;
  EXPECT_NE(error_of(c).find("agents.radius = -0.04"), std::string::npos) << error_of(c);
  ScenarioConfig o;
  o.arena.obstacles[2].radius = -0.1;
  EXPECT_NE(error_of(o).find("arena.obstacles[2].radius = -0.1"), std::string::npos)
      << error_of(o);
}

TEST(ScenarioConfigTest, UnknownKeyIsNamed) {
  const std::string e = error_of_yaml("agents:\n  num_agents: 5\n  raduis: 0.04\n");
  EXPECT_NE(e.find("raduis"), std::string::npos) << e;
  EXPECT_NE(e.find("test.yaml.agents"), std::string::npos) << e;
  const std::string top = error_of_yaml("physiks: {}\n");
  EXPECT_NE(top.find("physiks"), std::string::npos) << top;
  const std::string obstacle = error_of_yaml("arena:\n  obstacles:\n    - {x: 0, y: 0, r: 1}\n");
  EXPECT_NE(obstacle.find("arena.obstacles[0]"), std::string::npos) << obstacle;
  EXPECT_NE(obstacle.find(": r"), std::string::npos) << obstacle;
}

TEST(ScenarioConfigTest, TooManyAgentsForTheStartCircleNamesNumAgents) {
  ScenarioConfig c;
  c.agents.num_agents = 40;  // 40 starts 0.13 m apart, minus the jitter: too close
  const std::string e = error_of(c);
  EXPECT_NE(e.find("agents.num_agents = 40"), std::string::npos) << e;
  c.starts.jitter = false;  // without jitter the chord 0.133 m > 0.08 + 0.02 fits
  EXPECT_EQ(error_of(c), "");
  c.agents.num_agents = 64;
  EXPECT_NE(error_of(c).find("agents.num_agents = 64"), std::string::npos);
}

TEST(ScenarioConfigTest, ObstacleOnTheStartCircleFails) {
  ScenarioConfig c;
  c.arena.obstacles.push_back({0.0, -0.85, 0.1});
  const std::string e = error_of(c);
  EXPECT_NE(e.find("arena.obstacles[5].radius"), std::string::npos) << e;
  EXPECT_NE(e.find("start/goal circle"), std::string::npos) << e;
}

TEST(ScenarioConfigTest, OtherFieldsAreChecked) {
  ScenarioConfig c;
  c.episode.dt = 0.0;
  EXPECT_NE(error_of(c).find("episode.dt = 0"), std::string::npos);
  c = ScenarioConfig{};
  c.reward.c_collision = 0.35;
  EXPECT_NE(error_of(c).find("reward.c_collision = 0.35"), std::string::npos);
  c = ScenarioConfig{};
  c.reward.c_proximity = -0.2;  // without a band
  EXPECT_NE(error_of(c).find("reward.proximity_margin"), std::string::npos);
  c.reward.proximity_margin = 0.04;
  EXPECT_NO_THROW(c.validate());
  c.reward.c_proximity = 0.2;
  EXPECT_NE(error_of(c).find("reward.c_proximity = 0.2"), std::string::npos);
  c = ScenarioConfig{};
  c.reward.terminal_arrival_bonus = -1.0;
  EXPECT_NE(error_of(c).find("reward.terminal_arrival_bonus = -1"), std::string::npos);
  c = ScenarioConfig{};
  c.observation.max_neighbours = 33;
  EXPECT_NE(error_of(c).find("observation.max_neighbours = 33"), std::string::npos);
  c = ScenarioConfig{};
  c.starts.circle_radius = 0.95;  // + jitter + radius beyond the wall
  EXPECT_NE(error_of(c).find("starts.circle_radius = 0.95"), std::string::npos);
  c = ScenarioConfig{};
  c.agents.v_max = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(error_of(c).find("agents.v_max"), std::string::npos);
  const std::string mode = error_of_yaml("episode: {arrival_mode: park}\n");
  EXPECT_NE(mode.find("episode.arrival_mode = 'park'"), std::string::npos) << mode;
  const std::string type = error_of_yaml("agents: {num_agents: ten}\n");
  EXPECT_NE(type.find("agents.num_agents = 'ten'"), std::string::npos) << type;
}

TEST(ScenarioConfigTest, YamlOverridesDefaults) {
  const ScenarioConfig c = scenario_config_from_yaml(
      YAML::Load("agents: {num_agents: 5}\nepisode: {arrival_mode: continue, max_steps: 50}\n"
                 "arena: {obstacles: []}\n"),
      "test.yaml");
  EXPECT_EQ(c.agents.num_agents, 5);
  EXPECT_EQ(c.episode.arrival_mode, ArrivalMode::kContinue);
  EXPECT_EQ(c.episode.max_steps, 50);
  EXPECT_TRUE(c.arena.obstacles.empty());
  EXPECT_DOUBLE_EQ(c.agents.radius, 0.04);
}

}  // namespace
}  // namespace mact::common
