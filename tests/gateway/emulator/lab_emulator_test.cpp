// LabCore (the emulator without DDS and without the clock) and its config:
// TCP command handling over real loopback sockets, DDS-side commands, the
// free-running robots, the metrics and the robots file.
#include "gateway/emulator/lab_emulator.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <thread>
#include <vector>

#include "common/util/config_error.h"
#include "tests/gateway/emulator/tcp_client.h"

namespace mact::gateway {
namespace {

using testing::TcpClient;

LabEmulatorConfig three_robots() {
  LabEmulatorConfig config;
  config.robots = 3;
  config.tcp_base_port = 0;
  return config;
}

// An arena without cylinders, for robots driven straight across it.
LabEmulatorConfig open_arena(int robots) {
  LabEmulatorConfig config = three_robots();
  config.robots = robots;
  config.scenario.arena.obstacles.clear();
  return config;
}

std::vector<std::uint8_t> packets(const std::vector<std::pair<int, int>>& steps) {
  std::vector<std::uint8_t> bytes;
  for (const auto& [left, right] : steps) {
    EpuckCommand c;
    c.left_steps = static_cast<std::int16_t>(left);
    c.right_steps = static_cast<std::int16_t>(right);
    const EpuckPacket p = encode(c);
    bytes.insert(bytes.end(), p.begin(), p.end());
  }
  return bytes;
}

double speed(int steps) { return steps_to_speed(steps, EpuckConfig{}); }

// Steps the core until `done` holds (at most 5000 physics steps, about 21 s
// simulated; loopback delivery takes microseconds, so this bound is a guard).
bool step_until(LabCore& core, const std::function<bool()>& done) {
  for (int k = 0; k < 5000; ++k) {
    core.step(0);
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  return false;
}

std::string error_of(const LabEmulatorConfig& config) {
  try {
    config.validate();
  } catch (const common::ConfigError& e) {
    return e.what();
  }
  return "";
}

std::string error_of_yaml(const std::string& text) {
  try {
    lab_emulator_config_from_yaml(YAML::Load(text), "lab.yaml").validate();
  } catch (const common::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(LabEmulatorConfigTest, ShippedFileHasTheDocumentedDefaults) {
  const LabEmulatorConfig file = load_lab_emulator_config("deploy/configs/lab_emulator.yaml");
  file.validate();
  const LabEmulatorConfig defaults;
  EXPECT_EQ(file.num_robots(), 10);
  EXPECT_EQ(file.robots, defaults.robots);
  EXPECT_EQ(file.seed, defaults.seed);
  EXPECT_EQ(file.start_jitter, false);
  EXPECT_EQ(file.physics_rate, 240.0);
  EXPECT_EQ(file.mocap.rate, 120.0);
  EXPECT_EQ(file.mocap.noise, 0.001);
  EXPECT_EQ(file.mocap.yaw_noise, 0.01);
  EXPECT_EQ(file.mocap.latency, 0.01);
  EXPECT_EQ(file.mocap.drop, 0.01);
  EXPECT_EQ(file.mocap_output, MocapOutput::kMact);
  EXPECT_EQ(file.ros2_prefix, "vrpn_mocap");
  EXPECT_EQ(file.body_prefix, "epuck_");
  EXPECT_EQ(file.frame_id, "world");
  EXPECT_EQ(file.cmd_vel_prefix, "");
  EXPECT_EQ(file.tcp_base_port, 41000);
  EXPECT_FALSE(file.stop_on_link_loss);
  EXPECT_TRUE(file.hide.empty());
  EXPECT_EQ(file.topic_prefix, "mact/");
  EXPECT_EQ(file.metrics_period, 0.5);
  // The struct's defaults are the file's.
  EXPECT_EQ(defaults.physics_rate, file.physics_rate);
  EXPECT_EQ(defaults.mocap.rate, file.mocap.rate);
  EXPECT_EQ(defaults.mocap.noise, file.mocap.noise);
  EXPECT_EQ(defaults.mocap.yaw_noise, file.mocap.yaw_noise);
  EXPECT_EQ(defaults.mocap.latency, file.mocap.latency);
  EXPECT_EQ(defaults.mocap.drop, file.mocap.drop);
  EXPECT_EQ(defaults.tcp_base_port, file.tcp_base_port);
  // The demo sizes.
  for (int n : {5, 8}) {
    LabEmulatorConfig c = file;
    c.robots = n;
    EXPECT_EQ(error_of(c), "") << n;
    EXPECT_EQ(c.simulation_scenario().agents.num_agents, n);
  }
}

TEST(LabEmulatorConfigTest, SimulationScenarioIsFreeRunningAtThePhysicsRate) {
  LabEmulatorConfig config = three_robots();
  config.physics_rate = 500.0;
  const common::ScenarioConfig s = config.simulation_scenario();
  EXPECT_EQ(s.agents.num_agents, 3);
  EXPECT_DOUBLE_EQ(s.episode.dt, 0.002);
  EXPECT_TRUE(s.episode.free_running);
  EXPECT_EQ(s.episode.arrival_mode, common::ArrivalMode::kContinue);
  EXPECT_FALSE(s.starts.jitter);
  config.start_jitter = true;
  EXPECT_TRUE(config.simulation_scenario().starts.jitter);
}

TEST(LabEmulatorConfigTest, UnknownKeyIsAnErrorNamingIt) {
  const std::string e = error_of_yaml("robots: 3\nnoize: 0.1\n");
  EXPECT_NE(e.find("lab.yaml: unknown key(s): noize"), std::string::npos) << e;
  const std::string hide = error_of_yaml("robots: 3\nhide: [{id: 1, after: 2, until: 3}]\n");
  EXPECT_NE(hide.find("lab.yaml.hide[0]: unknown key(s): until"), std::string::npos) << hide;
}

TEST(LabEmulatorConfigTest, InlineScenarioAndHideRules) {
  const LabEmulatorConfig c = lab_emulator_config_from_yaml(
      YAML::Load("scenario: {agents: {num_agents: 4}, arena: {obstacles: []}}\n"
                 "hide: [{id: 1, after: 2.5}, \"3@4\"]\nmocap_output: both\n"),
      "lab.yaml");
  c.validate();
  EXPECT_EQ(c.scenario_source, "lab.yaml.scenario");
  EXPECT_EQ(c.num_robots(), 4);
  EXPECT_TRUE(c.scenario.arena.obstacles.empty());
  ASSERT_EQ(c.hide.size(), 2u);
  EXPECT_EQ(c.hide[0].robot, 1);
  EXPECT_EQ(c.hide[0].after, 2.5);
  EXPECT_EQ(c.hide[1].robot, 3);
  EXPECT_EQ(c.hide[1].after, 4.0);
  EXPECT_EQ(c.mocap_output, MocapOutput::kBoth);
  const std::string scenario_error = error_of_yaml("scenario: {agents: {num_agent: 4}}\n");
  EXPECT_NE(scenario_error.find("num_agent"), std::string::npos) << scenario_error;
}

TEST(LabEmulatorConfigTest, BadValuesNameTheirField) {
  auto expect = [](const std::string& yaml, const std::string& field) {
    const std::string e = error_of_yaml(yaml);
    EXPECT_NE(e.find(field), std::string::npos) << yaml << " -> '" << e << "'";
  };
  expect("mocap_rate: 2000\n", "mocap_rate = 2000");
  expect("mocap_rate: 500\n", "mocap_rate = 500");  // above physics_rate 240
  expect("physics_rate: 5\n", "physics_rate = 5");
  expect("noise: -0.001\n", "noise = -0.001");
  expect("drop: 1.5\n", "drop = 1.5");
  expect("latency: 2\n", "latency = 2");
  expect("robots: 65\n", "robots = 65");
  expect("robots: 3\ntcp_base_port: 65534\n", "tcp_base_port = 65534");
  expect("robots: 3\nhide: [{id: 3, after: 1}]\n", "hide[0].id = 3");
  expect("robots: 3\nhide: [{id: 1, after: -1}]\n", "hide[0].after = -1");
  expect("robots: 3\nhide: [\"1@\"]\n", "hide[0] = '1@'");
  expect("mocap_output: vicon\n", "mocap_output = 'vicon'");
  expect("robots: 3\nbody_prefix: \"2bad\"\n", "body_prefix");
  expect("robots: 64\n", "num_agents = 64");  // 64 robots do not fit on the start circle
  EXPECT_EQ(error_of_yaml("robots: 3\ntcp_base_port: 65533\n"), "");
}

TEST(LabEmulatorConfigTest, HideRuleParsing) {
  const HideRule rule = parse_hide_rule("2@1.5", "--hide");
  EXPECT_EQ(rule.robot, 2);
  EXPECT_EQ(rule.after, 1.5);
  for (const std::string bad : {"x@1", "1@", "@1", "1", "1@abc", "1@2s", "1.5@2", "1@nan"}) {
    try {
      parse_hide_rule(bad, "--hide");
      ADD_FAILURE() << bad << " accepted";
    } catch (const common::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("--hide = '" + bad + "'"), std::string::npos) << e.what();
    }
  }
}

TEST(LabCoreTest, TcpPacketsSplitAtOddBoundariesGiveTheRightSpeeds) {
  LabCore core(three_robots());
  TcpClient client(core.tcp_port(1));
  const std::vector<std::uint8_t> bytes = packets({{100, 200}, {-300, 301}, {517, 250}});
  // 5-byte pieces with physics steps between them: packets complete mid-piece.
  for (std::size_t at = 0; at < bytes.size(); at += 5) {
    ASSERT_TRUE(client.send(std::span(bytes).subspan(at, std::min<std::size_t>(5, bytes.size() - at))));
    core.step(0);
  }
  ASSERT_TRUE(step_until(core, [&] { return core.status()[1].commands == 3; }));
  EXPECT_EQ(core.wheels(1).left, speed(517));
  EXPECT_EQ(core.wheels(1).right, speed(250));
  EXPECT_TRUE(core.connected(1));
  const std::vector<RobotStatus> rows = core.status();
  EXPECT_TRUE(rows[1].connected);
  EXPECT_EQ(rows[1].left, speed(517));
  for (int other : {0, 2}) {
    EXPECT_EQ(core.wheels(other).left, 0.0);
    EXPECT_EQ(rows[static_cast<std::size_t>(other)].commands, 0u);
    EXPECT_FALSE(rows[static_cast<std::size_t>(other)].connected);
  }
}

TEST(LabCoreTest, StepsBeyondTheFirmwareLimitAreClamped) {
  LabCore core(three_robots());
  TcpClient client(core.tcp_port(0));
  ASSERT_TRUE(client.send(packets({{2000, -32768}})));
  ASSERT_TRUE(step_until(core, [&] { return core.status()[0].commands == 1; }));
  EXPECT_EQ(core.wheels(0).left, speed(1100));
  EXPECT_EQ(core.wheels(0).right, -speed(1100));
  EXPECT_NEAR(speed(1100), 0.14168, 1e-5);
}

TEST(LabCoreTest, BadHeaderClosesTheClientAndKeepsTheSpeed) {
  LabCore core(three_robots());
  TcpClient client(core.tcp_port(1));
  std::vector<std::uint8_t> bytes = packets({{400, 400}, {1, 1}});
  bytes[21] = 0x7F;
  ASSERT_TRUE(client.send(bytes));
  ASSERT_TRUE(step_until(core, [&] { return core.counters().bad_headers == 1; }));
  EXPECT_FALSE(core.connected(1));
  EXPECT_TRUE(client.closed_by_peer(5000));
  EXPECT_EQ(core.status()[1].commands, 1u);
  EXPECT_EQ(core.wheels(1).left, speed(400));
  EXPECT_EQ(core.wheels(1).right, speed(400));
  EXPECT_EQ(core.counters().links_lost, 1u);
}

// A real E-puck2 has no watchdog: the robot drives on at its last speed.
TEST(LabCoreTest, LinkLossKeepsTheSpeedAndTheRobotDrivesOn) {
  LabCore core(three_robots());
  auto client = std::make_unique<TcpClient>(core.tcp_port(2));
  ASSERT_TRUE(client->send(packets({{500, 500}})));
  ASSERT_TRUE(step_until(core, [&] { return core.wheels(2).left != 0.0; }));
  client.reset();
  ASSERT_TRUE(step_until(core, [&] { return !core.connected(2); }));
  EXPECT_EQ(core.wheels(2).left, speed(500));
  EXPECT_EQ(core.wheels(2).right, speed(500));
  const common::AgentKinematics before = core.arena().agent_kinematics(2);
  for (int k = 0; k < 240; ++k) core.step(0);  // 1 s
  const common::AgentKinematics after = core.arena().agent_kinematics(2);
  EXPECT_NEAR(std::hypot(after.x - before.x, after.y - before.y), speed(500) * 1.0, 1e-3);
  EXPECT_FALSE(core.status()[2].connected);
}

TEST(LabCoreTest, WithStopOnLinkLossTheWheelsAreZeroed) {
  LabEmulatorConfig config = three_robots();
  config.stop_on_link_loss = true;
  LabCore core(config);
  auto client = std::make_unique<TcpClient>(core.tcp_port(2));
  ASSERT_TRUE(client->send(packets({{500, 500}})));
  ASSERT_TRUE(step_until(core, [&] { return core.wheels(2).left != 0.0; }));
  client.reset();
  ASSERT_TRUE(step_until(core, [&] { return !core.connected(2); }));
  EXPECT_EQ(core.wheels(2).left, 0.0);
  EXPECT_EQ(core.wheels(2).right, 0.0);
  const common::AgentKinematics before = core.arena().agent_kinematics(2);
  for (int k = 0; k < 240; ++k) core.step(0);
  EXPECT_EQ(core.arena().agent_kinematics(2).x, before.x);
  EXPECT_EQ(core.arena().agent_kinematics(2).y, before.y);
}

TEST(LabCoreTest, WheelAndTwistCommandsSetTheWheels) {
  LabCore core(three_robots());
  EXPECT_TRUE(core.command_wheels(2, 0.05, -0.05));
  EXPECT_EQ(core.wheels(2).left, 0.05);
  EXPECT_EQ(core.wheels(2).right, -0.05);
  EXPECT_TRUE(core.command_twist(0, 0.1, 1.0));
  const common::WheelSpeeds w = common::twist_to_wheels({0.1, 1.0}, 0.052);
  EXPECT_DOUBLE_EQ(core.wheels(0).left, w.left);
  EXPECT_DOUBLE_EQ(core.wheels(0).right, w.right);
  EXPECT_NEAR(core.wheels(0).left, 0.074, 1e-12);
  EXPECT_TRUE(core.command_wheels(1, 1.0, -1.0));  // clamped like the firmware
  EXPECT_EQ(core.wheels(1).left, speed(1100));
  EXPECT_EQ(core.wheels(1).right, -speed(1100));
  // The newest command wins.
  EXPECT_TRUE(core.command_wheels(2, 0.01, 0.02));
  EXPECT_EQ(core.wheels(2).left, 0.01);
  EXPECT_FALSE(core.command_wheels(3, 0.1, 0.1));
  EXPECT_FALSE(core.command_wheels(-1, 0.1, 0.1));
  EXPECT_FALSE(core.command_wheels(2, std::nan(""), 0.1));
  EXPECT_FALSE(core.command_twist(2, 0.1, INFINITY));
  EXPECT_EQ(core.wheels(2).left, 0.01);
  EXPECT_EQ(core.counters().commands_refused, 4u);
  const std::vector<RobotStatus> rows = core.status();
  EXPECT_EQ(rows[0].commands, 1u);
  EXPECT_EQ(rows[1].commands, 1u);
  EXPECT_EQ(rows[2].commands, 2u);
}

// Real robots do not stop at their goal: a robot driven straight crosses its
// goal (arrival recorded once), goes on to the far wall and stays pressed there.
TEST(LabCoreTest, RobotsDriveThroughTheirGoalsAndKeepGoing) {
  LabCore core(open_arena(3));
  ASSERT_TRUE(core.command_wheels(0, 0.14, 0.14));
  for (int k = 0; k < 15 * 240; ++k) core.step(0);  // 15 s at 0.14 m/s: 2.1 m
  const std::vector<RobotStatus> rows = core.status();
  const RobotStatus& r = rows[0];
  EXPECT_TRUE(r.arrived);
  // From x = 0.85 to within 0.03 m of x = -0.85: 1.67 m at 0.14 m/s.
  EXPECT_NEAR(r.arrival_time, 1.67 / 0.14, 0.02);
  EXPECT_EQ(r.steps_before_arrival, static_cast<int>(std::lround(r.arrival_time * 240.0)));
  EXPECT_NEAR(r.x, -1.0 + 0.04, 2e-3);  // at the wall, past the goal
  EXPECT_EQ(r.danger_steps, 0);         // the wall comes after the arrival
  EXPECT_EQ(r.left, 0.14);
  EXPECT_FALSE(core.arena().agent_arrived(1));
  EXPECT_EQ(rows[1].steps_before_arrival, 15 * 240);
  EXPECT_NEAR(core.time(), 15.0, 1e-9);
}

TEST(LabCoreTest, HeadOnRobotsCountDangerAndClearanceReachesZero) {
  LabCore core(open_arena(2));  // (0.85, 0) and (-0.85, 0), facing each other
  EXPECT_NEAR(core.status()[0].min_clearance, 1.7 - 0.08, 1e-6);
  ASSERT_TRUE(core.command_wheels(0, 0.1, 0.1));
  ASSERT_TRUE(core.command_wheels(1, 0.1, 0.1));
  for (int k = 0; k < 10 * 240; ++k) core.step(0);  // they meet after 8.1 s and push
  const std::vector<RobotStatus> rows = core.status();
  for (const RobotStatus& r : rows) {
    EXPECT_FALSE(r.arrived);
    EXPECT_NEAR(r.min_clearance, 0.0, 2e-3);
    EXPECT_GE(r.collisions, 1);
    // In danger (centres < 0.08 m apart) from first contact on: about 1.9 s of 10.
    EXPECT_NEAR(r.danger_steps, 1.9 * 240, 0.3 * 240);
    EXPECT_EQ(r.steps_before_arrival, 2400);
  }
  EXPECT_NE(core.summary().find("0 of 2 robots arrived (NOT all arrived)"), std::string::npos) << core.summary();
}

TEST(LabCoreTest, ALoneRobotWithoutCylindersHasNoClearance) {
  LabCore core(open_arena(1));
  core.step(0);
  const std::vector<RobotStatus> rows = core.status();
  EXPECT_TRUE(std::isinf(rows[0].min_clearance));
  EXPECT_NE(metrics_csv(rows).find(",inf,0,0\n"), std::string::npos) << metrics_csv(rows);
}

TEST(LabCoreTest, MocapFramesAtTheRateAfterTheLatency) {
  LabEmulatorConfig config = three_robots();
  config.mocap.drop = 0.0;
  LabCore core(config);
  std::vector<MocapFrame> frames;
  for (int k = 0; k < 240; ++k) {
    core.step(1000 + k);
    core.release_frames(frames);
  }
  // Slots 0 .. 120 of 1/120 s in 1 s (slot 0 at the first step, slot 120 at the last).
  EXPECT_EQ(core.mocap().counters().frames, 121u);
  // Released: captured at least 0.01 s before the end.
  EXPECT_EQ(frames.size() + core.mocap().queued(), 121u);
  EXPECT_EQ(core.mocap().queued(), 2u);  // captured at 1 - 1/120 s and at 1 s
  for (const MocapFrame& f : frames) {
    ASSERT_EQ(f.poses.size(), 3u);
    for (const BodyPose& p : f.poses) {
      const common::Vec2 start = core.arena().start(p.id);
      EXPECT_NEAR(p.x, start.x, 0.006);  // 6 sd of 1 mm
      EXPECT_NEAR(p.y, start.y, 0.006);
    }
  }
}

TEST(LabCoreTest, RobotsYamlHasTheGatewaysShape) {
  LabCore core(three_robots());
  const std::string text = core.robots_yaml();
  const std::string robot0 = "# written by mact_lab_emulator\nrobots:\n  - id: 0\n    body: epuck_0\n"
                             "    goal: [-0.85, 0.0]\n    start: [0.85, 0.0]\n    tcp: \"127.0.0.1:" +
                             std::to_string(core.tcp_port(0)) + "\"\n  - id: 1\n";
  EXPECT_EQ(text.substr(0, robot0.size()), robot0) << text;
  const YAML::Node root = YAML::Load(text);
  ASSERT_EQ(root["robots"].size(), 3u);
  for (int i = 0; i < 3; ++i) {
    const YAML::Node r = root["robots"][static_cast<std::size_t>(i)];
    EXPECT_EQ(r["id"].as<int>(), i);
    EXPECT_EQ(r["body"].as<std::string>(), "epuck_" + std::to_string(i));
    EXPECT_NEAR(r["goal"][0].as<double>(), core.arena().goal(i).x, 1e-6);
    EXPECT_NEAR(r["goal"][1].as<double>(), core.arena().goal(i).y, 1e-6);
    EXPECT_NEAR(r["start"][0].as<double>(), core.arena().start(i).x, 1e-6);
    EXPECT_NEAR(r["start"][1].as<double>(), core.arena().start(i).y, 1e-6);
    EXPECT_EQ(r["tcp"].as<std::string>(), "127.0.0.1:" + std::to_string(core.tcp_port(i)));
    EXPECT_EQ(r.size(), 5u);
  }
}

TEST(LabCoreTest, MetricsCsvIsWrittenAtomically) {
  LabCore core(three_robots());
  ASSERT_TRUE(core.command_wheels(1, 0.05, 0.06));
  core.step(0);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "mact_lab_emulator_test_metrics";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "metrics.csv").string();
  write_text_atomically(path, metrics_csv(core.status()));
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  std::vector<std::string> lines;
  for (std::string line; std::getline(text, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0],
            "id,x,y,yaw,left,right,arrived,arrival_time,danger_steps,steps_before_arrival,collisions,min_clearance,"
            "commands,connected");
  EXPECT_EQ(lines[2].substr(0, 2), "1,");
  EXPECT_NE(lines[2].find(",0.050000,0.060000,0,-1.0000,0,1,0,"), std::string::npos) << lines[2];
  EXPECT_EQ(lines[2].substr(lines[2].size() - 4), ",1,0");
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  std::filesystem::remove_all(dir);
  EXPECT_THROW(write_text_atomically("/nonexistent_dir_mact/metrics.csv", "x"), common::ConfigError);
}

}  // namespace
}  // namespace mact::gateway
