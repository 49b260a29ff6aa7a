#include "gateway/gateway_core.h"

#include <cmath>
#include <fstream>
#include <memory>

#include <gtest/gtest.h>

#include "common/sim/observation.h"
#include "common/util/config_error.h"
#include "tests/common/process/process_test_util.h"

namespace mact::gateway {
namespace {

/// Drives both wheels at `action` and records what it was asked.
class ConstantPolicy final : public common::Policy {
 public:
  ConstantPolicy(float action, std::uint64_t hash, int* calls = nullptr, long* rows = nullptr)
      : action_(action), hash_(hash), calls_(calls), rows_(rows) {}
  std::string name() const override { return "constant"; }
  std::uint64_t obs_spec_hash() const override { return hash_; }
  void act(const common::RowMatrix& obs, common::RowMatrix& actions) override {
    if (calls_) ++*calls_;
    if (rows_) *rows_ = static_cast<long>(obs.rows());
    actions.setConstant(obs.rows(), 2, action_);
  }

 private:
  float action_;
  std::uint64_t hash_;
  int* calls_;
  long* rows_;
};

GatewayConfig three_robots() {
  GatewayConfig c;
  c.scenario.agents.num_agents = 3;
  c.robots = {{0, "epuck_0", {0.8, 0.0}, ""}, {1, "epuck_1", {-0.8, 0.0}, ""}, {2, "epuck_2", {0.0, 0.8}, ""}};
  c.policy.spec = "go_to_goal";
  c.validate();
  return c;
}

// Poses every 10 ms for `seconds` from `t0`: robot i at (x_i + v t, y_i), heading +x.
void feed(GatewayCore& core, double t0, double seconds, double v, double received_offset = 0.0) {
  const double ys[3] = {0.0, 0.3, -0.3};
  for (double t = t0; t < t0 + seconds; t += 0.01) {
    for (int i = 0; i < 3; ++i) core.on_pose(i, t, -0.5 + v * t, ys[i], 0.0, t + received_offset);
  }
}

TEST(GatewayCoreTest, NoPolicyMeansEveryRobotStopped) {
  GatewayCore core(three_robots());
  feed(core, 0.0, 0.2, 0.0);
  for (const RobotCommand& c : core.step(0.2)) {
    EXPECT_EQ(c.speeds, common::WheelSpeeds{});
    EXPECT_EQ(c.reasons, kStopNoPolicy);
  }
}

TEST(GatewayCoreTest, PolicyActionBecomesWheelSpeedsThroughTheSharedMapping) {
  GatewayConfig config = three_robots();
  config.safety.max_wheel_acceleration = 1000.0;  // no ramp in this test
  GatewayCore core(config);
  int calls = 0;
  long rows = 0;
  std::string why;
  ASSERT_TRUE(core.set_policy(std::make_unique<ConstantPolicy>(0.5f, 0, &calls, &rows), 7, why)) << why;
  feed(core, 0.0, 0.2, 0.0);
  const std::vector<RobotCommand>& commands = core.step(0.2);
  ASSERT_EQ(commands.size(), 3u);
  EXPECT_EQ(calls, 1) << "one batched policy call per step";
  EXPECT_EQ(rows, 3);
  for (const RobotCommand& c : commands) {
    EXPECT_EQ(c.reasons, kStopNone);
    EXPECT_DOUBLE_EQ(c.speeds.left, 0.5 * 0.14);  // action 0.5 x v_max
    EXPECT_DOUBLE_EQ(c.speeds.right, 0.5 * 0.14);
    EXPECT_EQ(c.policy_version, 7u);
    EXPECT_EQ(c.step, 1u);
  }
  EXPECT_EQ(commands[1].robot_id, 1u);
}

TEST(GatewayCoreTest, ObservationIsTheSimulatorsBuilderOnTheEstimatedStates) {
  GatewayConfig config = three_robots();
  GatewayCore core(config);
  // A policy that checks the observation it gets against build_observation.
  class Check final : public common::Policy {
   public:
    explicit Check(const common::ObservationSpec& spec) : spec_(spec) {}
    std::string name() const override { return "check"; }
    std::uint64_t obs_spec_hash() const override { return spec_.hash(); }
    void act(const common::RowMatrix& obs, common::RowMatrix& actions) override {
      last = obs;
      actions.setZero(obs.rows(), 2);
    }
    common::RowMatrix last;

   private:
    common::ObservationSpec spec_;
  };
  auto check = std::make_unique<Check>(core.obs_spec());
  Check* seen = check.get();
  std::string why;
  ASSERT_TRUE(core.set_policy(std::move(check), 1, why)) << why;
  feed(core, 0.0, 0.3, 0.1);
  core.step(0.3);
  ASSERT_EQ(seen->last.rows(), 3);
  // Robot 0's own features: goal (0.8, 0) seen from about (-0.5 + 0.029, 0) heading +x.
  const auto k0 = core.kinematics(0);
  ASSERT_TRUE(k0);
  EXPECT_NEAR(k0->v, 0.1, 0.01) << "the estimator's forward speed goes into the observation";
  std::vector<common::NeighbourState> all;
  for (int i = 0; i < 3; ++i) all.push_back({*core.kinematics(i), false});
  common::ObservationInput input;
  input.self = *k0;
  input.goal = {0.8, 0.0};
  input.agents = all;
  input.self_index = 0;
  input.obstacles = config.scenario.arena.obstacles;
  input.arena_half_size = config.scenario.arena.half_size;
  std::vector<float> expected(static_cast<std::size_t>(core.obs_spec().dim()));
  common::build_observation(core.obs_spec(), input, expected.data());
  for (int j = 0; j < core.obs_spec().dim(); ++j) {
    EXPECT_FLOAT_EQ(seen->last(0, j), expected[static_cast<std::size_t>(j)]) << "feature " << j;
  }
}

TEST(GatewayCoreTest, StaleRobotStopsOthersGoOn) {
  GatewayConfig config = three_robots();
  config.safety.max_wheel_acceleration = 1000.0;
  GatewayCore core(config);
  std::string why;
  ASSERT_TRUE(core.set_policy(std::make_unique<ConstantPolicy>(1.0f, 0), 1, why));
  feed(core, 0.0, 0.2, 0.0);
  // Robot 2's poses stop at 0.2 s, the others go on.
  for (double t = 0.2; t < 0.5; t += 0.01) {
    core.on_pose(0, t, -0.5, 0.0, 0.0, t);
    core.on_pose(1, t, -0.5, 0.3, 0.0, t);
  }
  const std::vector<RobotCommand>& at_03 = core.step(0.2 + 0.14);
  EXPECT_EQ(at_03[2].reasons, kStopNone) << "0.14 s old: still fresh";
  const std::vector<RobotCommand>& at_036 = core.step(0.2 + 0.16);
  EXPECT_EQ(at_036[2].reasons, kStopStalePose);
  EXPECT_EQ(at_036[2].speeds, common::WheelSpeeds{});
  EXPECT_EQ(at_036[0].reasons, kStopNone);
  EXPECT_DOUBLE_EQ(at_036[0].speeds.left, 0.14);
}

// With the lab scenario's safety_filter on, the policy's action goes through
// the simulator's filter before the safety layer: robot 0 faces a cylinder
// 4 mm beyond its danger distance + margin and may close half of that in one
// control period; robots 1 and 2 have nothing ahead and drive at the policy's
// speed. Off, robot 0 drives at it at full speed.
TEST(GatewayCoreTest, SafetyFilterLimitsTheRobotThatWouldEnterDanger) {
  GatewayConfig config = three_robots();
  config.safety.max_wheel_acceleration = 1000.0;
  const double d_min = config.scenario.danger.obstacle_danger_distance(0.10) + config.scenario.safety_filter.margin;
  config.scenario.arena.obstacles = {{-0.5 + d_min + 0.004, 0.0, 0.10}};
  for (const bool enabled : {false, true}) {
    config.scenario.safety_filter.enabled = enabled;
    GatewayCore core(config);
    std::string why;
    ASSERT_TRUE(core.set_policy(std::make_unique<ConstantPolicy>(1.0f, 0), 1, why)) << why;
    feed(core, 0.0, 0.2, 0.0);
    const std::vector<RobotCommand>& commands = core.step(0.2);
    const double expected = enabled ? config.scenario.safety_filter.gain * 0.004 / config.period() : 0.14;
    EXPECT_NEAR(commands[0].speeds.left, expected, 1e-6) << "filter " << enabled;
    EXPECT_NEAR(commands[0].speeds.right, expected, 1e-6) << "filter " << enabled;
    EXPECT_EQ(commands[0].reasons, kStopNone);
    EXPECT_DOUBLE_EQ(commands[1].speeds.left, 0.14);
    EXPECT_DOUBLE_EQ(commands[2].speeds.right, 0.14);
    EXPECT_EQ(core.counters().actions_filtered, enabled ? 1u : 0u);
  }
}

TEST(GatewayCoreTest, EStopStopsAllUntilEverySourceReleases) {
  GatewayConfig config = three_robots();
  GatewayCore core(config);
  std::string why;
  ASSERT_TRUE(core.set_policy(std::make_unique<ConstantPolicy>(1.0f, 0), 1, why));
  feed(core, 0.0, 0.1, 0.0);
  core.on_estop("alice", true);
  core.on_estop("bob", true);
  for (const RobotCommand& c : core.step(0.1)) EXPECT_EQ(c.reasons & kStopEStop, kStopEStop);
  core.on_estop("alice", false);
  for (const RobotCommand& c : core.step(0.11)) {
    EXPECT_EQ(c.reasons & kStopEStop, kStopEStop) << "bob's stop holds";
    EXPECT_EQ(c.speeds, common::WheelSpeeds{});
  }
  core.on_estop("bob", false);
  for (const RobotCommand& c : core.step(0.12)) EXPECT_EQ(c.reasons, kStopNone);
}

TEST(GatewayCoreTest, MismatchedPolicyIsRefusedAndTheRunningOneStays) {
  GatewayCore core(three_robots());
  std::string why;
  ASSERT_TRUE(core.set_policy(std::make_unique<ConstantPolicy>(0.5f, core.obs_spec().hash()), 3, why));
  EXPECT_FALSE(core.set_policy(std::make_unique<ConstantPolicy>(-1.0f, core.obs_spec().hash() + 1), 4, why));
  EXPECT_NE(why.find("observation-spec hash"), std::string::npos) << why;
  EXPECT_EQ(core.policy_version(), 3u);
  EXPECT_EQ(core.counters().policies_refused, 1u);
  feed(core, 0.0, 0.1, 0.0);
  for (const RobotCommand& c : core.step(0.1)) {
    EXPECT_EQ(c.policy_version, 3u);
    EXPECT_GT(c.speeds.left, 0.0) << "still the running policy's forward command";
  }
}

TEST(GatewayCoreTest, HotSwapChangesTheVersionBetweenConsecutiveSteps) {
  GatewayCore core(three_robots());
  std::string why;
  ASSERT_TRUE(core.set_policy(std::make_unique<ConstantPolicy>(0.5f, 0), 1, why));
  feed(core, 0.0, 0.1, 0.0);
  const std::uint64_t first = core.step(0.1)[0].step;
  ASSERT_TRUE(core.set_policy(std::make_unique<ConstantPolicy>(0.2f, 0), 2, why));
  const std::vector<RobotCommand>& after = core.step(0.12);
  EXPECT_EQ(after[0].step, first + 1);
  EXPECT_EQ(after[0].policy_version, 2u);
}

TEST(GatewayCoreTest, ArrivedRobotStopsAndStaysStopped) {
  GatewayConfig config = three_robots();
  config.robots[0].goal = {-0.49, 0.0};  // 1 cm from robot 0
  GatewayCore core(config);
  std::string why;
  ASSERT_TRUE(core.set_policy(std::make_unique<ConstantPolicy>(1.0f, 0), 1, why));
  feed(core, 0.0, 0.1, 0.0);
  EXPECT_EQ(core.step(0.1)[0].reasons, kStopArrived);
  for (double t = 0.1; t < 0.2; t += 0.01) core.on_pose(0, t, -0.3, 0.0, 0.0, t);  // pushed away
  EXPECT_EQ(core.step(0.2)[0].reasons, kStopArrived) << "latched";
}

TEST(GatewayCoreTest, StopAllZeroesEveryRobot) {
  GatewayCore core(three_robots());
  std::string why;
  ASSERT_TRUE(core.set_policy(std::make_unique<ConstantPolicy>(1.0f, 0), 1, why));
  feed(core, 0.0, 0.1, 0.0);
  core.step(0.1);
  for (const RobotCommand& c : core.stop_all()) {
    EXPECT_EQ(c.speeds, common::WheelSpeeds{});
    EXPECT_EQ(c.reasons, kStopShutdown);
  }
}

TEST(GatewayCoreTest, LabStepsHoldTheRowsThePolicySawAndWhatWasSent) {
  GatewayConfig config = three_robots();
  config.safety.max_wheel_acceleration = 1000.0;
  GatewayCore core(config);
  // Copies the observation batch it gets.
  class Copy final : public common::Policy {
   public:
    std::string name() const override { return "copy"; }
    std::uint64_t obs_spec_hash() const override { return 0; }
    void act(const common::RowMatrix& obs, common::RowMatrix& actions) override {
      last = obs;
      actions.setConstant(obs.rows(), 2, 0.5f);
    }
    common::RowMatrix last;
  };
  auto copy = std::make_unique<Copy>();
  Copy* seen = copy.get();
  std::string why;
  ASSERT_TRUE(core.set_policy(std::move(copy), 9, why)) << why;
  std::vector<LabRobotStep> steps;
  core.lab_steps(steps);
  ASSERT_EQ(steps.size(), 3u);
  for (const LabRobotStep& s : steps) {
    EXPECT_TRUE(s.obs.empty()) << "no step yet";
    EXPECT_FALSE(s.has_position);
  }
  feed(core, 0.0, 0.2, 0.0);
  for (double t = 0.2; t < 0.4; t += 0.01) {  // robot 2's poses stop at 0.2 s
    core.on_pose(0, t, -0.5, 0.0, 0.0, t);
    core.on_pose(1, t, -0.5, 0.3, 0.0, t);
  }
  core.step(0.4);
  core.lab_steps(steps);
  ASSERT_EQ(seen->last.rows(), 2) << "robots 0 and 1 acted";
  const int dim = core.obs_spec().dim();
  for (int i = 0; i < 2; ++i) {
    const LabRobotStep& s = steps[static_cast<std::size_t>(i)];
    ASSERT_EQ(static_cast<int>(s.obs.size()), dim);
    for (int j = 0; j < dim; ++j) EXPECT_EQ(s.obs[static_cast<std::size_t>(j)], seen->last(i, j)) << i << " " << j;
    EXPECT_EQ(s.reasons, kStopNone);
    EXPECT_DOUBLE_EQ(s.speeds.left, 0.5 * 0.14);
    EXPECT_EQ(s.policy_version, 9u);
    EXPECT_TRUE(s.has_position);
  }
  EXPECT_NEAR(steps[1].position.y, 0.3, 1e-9);
  EXPECT_EQ(steps[1].goal.x, config.robots[1].goal.x);
  EXPECT_EQ(steps[1].goal.y, config.robots[1].goal.y);
  const LabRobotStep& stale = steps[2];
  EXPECT_TRUE(stale.obs.empty()) << "no observation for a stale robot";
  EXPECT_EQ(stale.reasons, kStopStalePose);
  ASSERT_TRUE(stale.has_position) << "where it was last seen";
  EXPECT_NEAR(stale.position.y, -0.3, 1e-9);
  EXPECT_EQ(stale.speeds, common::WheelSpeeds{});
  core.stop_all();
  core.lab_steps(steps);
  for (const LabRobotStep& s : steps) {
    EXPECT_TRUE(s.obs.empty());
    EXPECT_EQ(s.reasons, kStopShutdown);
  }
}

// Loads a gateway YAML written into a fresh folder; "" or the ConfigError's message.
std::string load_error(const std::string& text, GatewayConfig* out = nullptr) {
  const process::testing::ScratchDir dir("mact_gateway_core_test");
  const std::string path = dir.file("gateway.yaml");
  std::ofstream(path) << text;
  try {
    const GatewayConfig config = load_gateway_config(path);
    if (out) *out = config;
  } catch (const common::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(GatewayCoreTest, TransitionsSectionIsReadStrictly) {
  const GatewayConfig shipped = load_gateway_config("deploy/configs/gateway.yaml");
  EXPECT_FALSE(shipped.transitions.publish) << "off unless asked for";
  EXPECT_EQ(shipped.transitions.actor_id, 1000u);
  EXPECT_EQ(shipped.transitions.chunk_length, 50);
  const std::string base = "robots: [{id: 0, goal: [0.5, 0.0]}]\npolicy: {spec: go_to_goal}\n";
  GatewayConfig c;
  ASSERT_EQ(load_error(base + "transitions: {publish: true, actor_id: 4242, chunk_length: 20}\n", &c), "");
  EXPECT_TRUE(c.transitions.publish);
  EXPECT_EQ(c.transitions.actor_id, 4242u);
  EXPECT_EQ(c.transitions.chunk_length, 20);
  std::string e = load_error(base + "transitions: {publish: true, actorid: 3}\n");
  EXPECT_NE(e.find("actorid"), std::string::npos) << e;
  e = load_error(base + "transitions: {actor_id: 0}\n");
  EXPECT_NE(e.find("transitions.actor_id"), std::string::npos) << e;
  e = load_error(base + "transitions: {actor_id: -1}\n");
  EXPECT_NE(e.find("transitions.actor_id"), std::string::npos) << e;
  e = load_error(base + "transitions: {chunk_length: 0}\n");
  EXPECT_NE(e.find("transitions.chunk_length"), std::string::npos) << e;
}

TEST(GatewayCoreTest, MocapFrameTransformIsApplied) {
  GatewayConfig config = three_robots();
  config.mocap.frame.scale = 0.001;  // millimetres
  config.mocap.frame.offset_x = 0.1;
  GatewayCore core(config);
  core.on_pose(0, 0.0, -500.0, 200.0, 0.0, 0.0);
  const auto k = core.kinematics(0);
  ASSERT_TRUE(k);
  EXPECT_NEAR(k->x, -0.4, 1e-12);
  EXPECT_NEAR(k->y, 0.2, 1e-12);
}

}  // namespace
}  // namespace mact::gateway
