#include "common/baselines/apf.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "common/baselines/drive.h"
#include "common/baselines/observation_policy.h"
#include "common/util/config_error.h"
#include "common/util/rng.h"
#include "tests/common/baselines/run_episode.h"

namespace mact::common {
namespace {

std::vector<float> observation_for(const ObservationSpec& spec, const AgentKinematics& self, Vec2 goal,
                                   const std::vector<NeighbourState>& agents,
                                   const std::vector<Obstacle>& obstacles) {
  ObservationInput input;
  input.self = self;
  input.goal = goal;
  input.agents = agents;
  input.obstacles = obstacles;
  std::vector<float> obs(static_cast<std::size_t>(spec.dim()));
  build_observation(spec, input, obs.data());
  return obs;
}

TEST(DriveTest, MapsDesiredVelocityToWheels) {
  const DriveConfig drive;
  // Straight ahead at v_max: both wheels full.
  auto w = velocity_to_wheels({0.14, 0.0}, {}, 0.14, 0.052, drive);
  EXPECT_FLOAT_EQ(w[0], 1.0F);
  EXPECT_FLOAT_EQ(w[1], 1.0F);
  // Behind: turn in place (no reverse), to the left for a target on the left.
  w = velocity_to_wheels({-0.1, 0.01}, {}, 0.14, 0.052, drive);
  EXPECT_FLOAT_EQ(w[0], -w[1]);
  EXPECT_GT(w[1], 0.0F);
  // 30 degrees left at half speed: forward = projection, omega = gain * error.
  const double e = 0.5235987755982988;
  w = velocity_to_wheels({0.07 * std::cos(e), 0.07 * std::sin(e)}, {}, 0.14, 0.052, drive);
  const double omega = 4.0 * e;
  const double v = std::min(0.07 * std::cos(e), 0.14 - omega * 0.026);
  EXPECT_NEAR(w[0], (v - omega * 0.026) / 0.14, 1e-6);
  EXPECT_NEAR(w[1], (v + omega * 0.026) / 0.14, 1e-6);
  // Zero desired speed: turn towards the fallback only.
  w = velocity_to_wheels({}, {0.0, -1.0}, 0.14, 0.052, drive);
  EXPECT_FLOAT_EQ(w[0], -w[1]);
  EXPECT_GT(w[0], 0.0F);
}

TEST(ApfTest, ForcesPointToTheGoalAndAwayFromObstacles) {
  ScenarioConfig scenario;
  const ObservationSpec spec = make_observation_spec(scenario);
  const ApfConfig config;
  AgentKinematics self;  // origin, facing +x
  // Goal only: unit attraction along the goal direction.
  auto obs = observation_for(spec, self, {0.0, 0.8}, {}, {});
  Vec2 f = apf_force(ObservationView(spec, obs.data()), scenario, config);
  EXPECT_NEAR(f.x, 0.0, 1e-6);
  EXPECT_NEAR(f.y, 1.0, 1e-6);
  // Near the goal the attraction shrinks linearly to min_approach.
  obs = observation_for(spec, self, {0.04, 0.0}, {}, {});
  f = apf_force(ObservationView(spec, obs.data()), scenario, config);
  EXPECT_NEAR(f.x, 0.5, 1e-6);
  // A cylinder 0.19 m ahead (clearance 0.04 < 0.08 influence): pushed back and
  // sideways; with the goal straight ahead the vortex goes right (-y).
  obs = observation_for(spec, self, {1.0, 0.0}, {}, {{0.19, 0.0, 0.1}});
  f = apf_force(ObservationView(spec, obs.data()), scenario, config);
  const double q = 0.04 / 0.08;
  const double magnitude = config.obstacle_gain * (1.0 / q - 1.0) / (q * q);
  EXPECT_NEAR(f.x, 1.0 - magnitude, 1e-5);
  EXPECT_NEAR(f.y, -config.tangential_ratio * magnitude, 1e-5);
  // Beyond the influence distance nothing changes.
  obs = observation_for(spec, self, {1.0, 0.0}, {}, {{0.25, 0.0, 0.1}});
  f = apf_force(ObservationView(spec, obs.data()), scenario, config);
  EXPECT_NEAR(f.x, 1.0, 1e-6);
  EXPECT_NEAR(f.y, 0.0, 1e-6);
}

TEST(ApfTest, ConfigValidationNamesTheField) {
  ApfConfig config;
  config.min_approach = 0.0;
  try {
    config.validate();
    FAIL() << "no throw";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("apf.min_approach"), std::string::npos) << e.what();
  }
  config = ApfConfig{};
  config.drive.heading_gain = -1.0;
  EXPECT_THROW(ApfPolicy(ScenarioConfig{}, config), ConfigError);
}

TEST(ApfTest, SingleAgentReachesItsGoal) {
  ScenarioConfig config;
  config.agents.num_agents = 1;
  config.arena.obstacles.clear();
  ApfPolicy apf(config);
  GoToGoalPolicy go_to_goal_policy(config);
  for (std::uint64_t seed : {1ULL, 2ULL, 3ULL}) {
    for (Policy* policy : {static_cast<Policy*>(&apf), static_cast<Policy*>(&go_to_goal_policy)}) {
      const auto outcome = testing::run_episode(config, *policy, seed);
      EXPECT_TRUE(outcome.metrics.success) << policy->name() << " seed " << seed;
      EXPECT_EQ(outcome.metrics.collisions, 0) << policy->name() << " seed " << seed;
      EXPECT_LT(outcome.metrics.steps, 500) << policy->name() << " seed " << seed;
    }
  }
}

// The default 5-agent scenario on the fixed seeds derive_seed(7, 0..4), as
// measured at commit 0b000e4: every episode solved in 489-562 steps,
// danger-state rate 0 and no collision; closest approaches 0.131 m between
// agents (danger below 0.08 m) and 0.179 m to a cylinder centre (below 0.15 m).
TEST(ApfTest, DefaultFiveAgentScenarioReport) {
  ScenarioConfig config;
  config.agents.num_agents = 5;
  ApfPolicy policy(config);
  for (std::uint64_t e = 0; e < 5; ++e) {
    SCOPED_TRACE("seed derive_seed(7, " + std::to_string(e) + ")");
    const auto outcome = testing::run_episode(config, policy, derive_seed(7, e));
    EXPECT_TRUE(outcome.metrics.success);
    EXPECT_LT(outcome.metrics.steps, 650);
    EXPECT_EQ(outcome.metrics.danger_rate, 0.0);
    EXPECT_EQ(outcome.metrics.collisions, 0);
    EXPECT_GT(outcome.min_agent_distance, config.danger.agent_distance + 0.04);
    EXPECT_GT(outcome.min_obstacle_distance, config.danger.obstacle_distance + 0.02);
  }
}

}  // namespace
}  // namespace mact::common
