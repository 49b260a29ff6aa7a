// mact_lab_emulator as a real process over real DDS (the default profile:
// shared memory and 127.0.0.1; ctest runs this binary in a private network
// namespace, tests/common/dds/run_isolated.sh) and real TCP on 127.0.0.1.
// Each test has a DDS domain of its own (70-74), bounds every wait, and its
// ChildProcess objects stop every process it started (by PID, SIGKILL at the
// latest), also when an assertion fails.
//
// This binary is also the E-puck2 client that one test kills with SIGKILL:
//   lab_emulator_process_test --epuck-client PORT LEFT_STEPS RIGHT_STEPS
// connects, sends one actuator packet and sleeps (at most 60 s).
#include <gtest/gtest.h>

#include <signal.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <memory>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "common/dds/endpoint.h"
#include "common/dds/participant.h"
#include "common/dds/profiles.h"
#include "common/dds/topics.h"
#include "common/process/child_process.h"
#include "common/sim/wheels.h"
#include "gateway/epuck_protocol.h"
#include "idl/mocapPubSubTypes.h"
#include "idl/ros2_geometry_msgsPubSubTypes.h"
#include "idl/wheel_cmdPubSubTypes.h"
#include "tests/common/process/process_test_util.h"
#include "tests/gateway/emulator/tcp_client.h"

namespace mact::gateway {
namespace {

using process::ChildProcess;
using process::ProcessSpec;
using process::testing::read_file;
using process::testing::ScratchDir;
using process::testing::wait_until;
using std::chrono::milliseconds;
using std::chrono::seconds;
namespace dds = common::dds;

const std::string kEmulator = MACT_LAB_EMULATOR;

// This test binary (started again as --epuck-client).
std::string self_path() { return std::filesystem::read_symlink("/proc/self/exe").string(); }

std::int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

double speed(int steps) { return steps_to_speed(steps, EpuckConfig{}); }

/// One metrics_out row, by column name.
using Row = std::map<std::string, std::string>;

/// The rows of a metrics CSV by robot id (empty if the file is not there or
/// not complete: it is replaced atomically, so a read sees a whole file).
std::map<int, Row> read_metrics(const std::string& path) {
  std::istringstream text(read_file(path));
  std::string line;
  std::vector<std::string> header;
  std::map<int, Row> rows;
  auto split = [](const std::string& s) {
    std::vector<std::string> fields;
    std::stringstream in(s);
    for (std::string f; std::getline(in, f, ',');) fields.push_back(f);
    return fields;
  };
  if (!std::getline(text, line)) return rows;
  header = split(line);
  while (std::getline(text, line)) {
    const std::vector<std::string> fields = split(line);
    if (fields.size() != header.size()) return {};
    Row row;
    for (std::size_t k = 0; k < fields.size(); ++k) row[header[k]] = fields[k];
    rows[std::stoi(row["id"])] = row;
  }
  return rows;
}

double number(const Row& row, const std::string& column) { return std::stod(row.at(column)); }

class LabEmulatorProcessTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { dds::load_profiles(dds::default_profiles_path()); }

  std::string robots_path() const { return dir_.file("robots.yaml"); }
  std::string metrics_path() const { return dir_.file("metrics.csv"); }
  std::string log() const { return read_file(dir_.file("emulator.log")); }

  /// Starts the emulator with 3 robots on `domain` (TCP on free ports) and
  /// waits for its robots file, which it writes once DDS and TCP are up.
  ChildProcess& start_emulator(std::uint32_t domain, const std::vector<std::string>& extra = {}) {
    ProcessSpec spec;
    spec.name = "emulator";
    spec.argv = {kEmulator, "-c", "deploy/configs/lab_emulator.yaml", "--robots", "3", "--domain",
                 std::to_string(domain), "--tcp-base-port", "0", "--robots-out", robots_path(), "--metrics-out",
                 metrics_path()};
    spec.argv.insert(spec.argv.end(), extra.begin(), extra.end());
    spec.log_path = dir_.file("emulator.log");
    emulator_ = std::make_unique<ChildProcess>(ChildProcess::start(spec));
    const bool up = wait_until([&] { return !read_file(robots_path()).empty() || !emulator_->running(); }, seconds(30));
    EXPECT_TRUE(up && emulator_->running()) << "no robots file; log:\n" << log();
    return *emulator_;
  }

  /// Robot `id`'s TCP port from the robots file.
  int tcp_port(int id) const {
    const YAML::Node robots = YAML::LoadFile(robots_path())["robots"];
    const std::string tcp = robots[static_cast<std::size_t>(id)]["tcp"].as<std::string>();
    EXPECT_EQ(tcp.rfind("127.0.0.1:", 0), 0u) << tcp;
    return std::stoi(tcp.substr(tcp.find(':') + 1));
  }

  /// Waits (bounded) until the metrics file satisfies `done`; the last rows read.
  std::map<int, Row> wait_for_metrics(const std::function<bool(const std::map<int, Row>&)>& done,
                                      milliseconds bound) {
    std::map<int, Row> rows;
    const bool ok = wait_until([&] {
      rows = read_metrics(metrics_path());
      return rows.size() == 3 && done(rows);
    }, bound);
    EXPECT_TRUE(ok) << "metrics never matched; last:\n" << read_file(metrics_path()) << "log:\n" << log();
    return rows;
  }

  ScratchDir dir_{"mact_lab_emulator_test"};
  std::unique_ptr<ChildProcess> emulator_;  // destroyed (stopped) before dir_
};

// (1) mact/mocap carries every robot's pose at about mocap_rate; a hidden
// robot's poses stop at their time while the others go on.
TEST_F(LabEmulatorProcessTest, MocapPosesOfEveryRobotAtAboutTheMocapRate) {
  constexpr std::uint32_t kDomain = 70;
  dds::Participant participant(kDomain);
  dds::Reader<mact::msg::MocapPosePubSubType> reader(participant, dds::topic_name(dds::kMocapTopic),
                                                      dds::kMocapQos.reader);
  start_emulator(kDomain, {"--hide", "2@1.5"});
  ASSERT_TRUE(reader.wait_for_writers(1, seconds(20))) << log();
  std::map<std::uint32_t, std::vector<std::int64_t>> stamps;
  std::map<std::uint32_t, int> invalid;
  mact::msg::MocapPose pose;
  const std::int64_t t0 = now_ns();
  // Read for 4 s of poses (by count: 3 robots x 120 Hz x 4 s, less drops and the hidden robot).
  // The reader keeps the newest pose per body: take each one as it arrives.
  const auto deadline = std::chrono::steady_clock::now() + seconds(60);
  while ((stamps[0].size() < 480 || stamps[1].size() < 480) && std::chrono::steady_clock::now() < deadline) {
    if (!reader.wait_for_data(milliseconds(100))) continue;
    while (reader.take(pose)) {
      stamps[pose.id()].push_back(pose.stamp_ns());
      if (!pose.valid() || !std::isfinite(pose.x()) || std::abs(pose.x()) > 1.0 || std::abs(pose.y()) > 1.0) {
        ++invalid[pose.id()];
      }
    }
  }
  std::set<std::uint32_t> ids;
  for (const auto& [id, s] : stamps) ids.insert(id);
  EXPECT_EQ(ids, (std::set<std::uint32_t>{0, 1, 2})) << "ids other than 0..2, or a robot missing";
  for (std::uint32_t id : {0u, 1u}) {
    const std::vector<std::int64_t>& s = stamps[id];
    ASSERT_GE(s.size(), 480u) << "robot " << id << log();
    // The rate from the emulator's own capture stamps: 120 Hz less the 1% drops;
    // a sample the reader missed (keep-last 1) only lowers it. Generous bounds.
    const double span = static_cast<double>(s.back() - s.front()) * 1e-9;
    const double rate = static_cast<double>(s.size() - 1) / span;
    EXPECT_GT(rate, 60.0) << "robot " << id;
    EXPECT_LT(rate, 130.0) << "robot " << id;
    EXPECT_EQ(invalid[id], 0);
    EXPECT_GT(s.front(), t0 - 60'000'000'000LL);  // system clock, ns since the epoch
    for (std::size_t k = 1; k < s.size(); ++k) ASSERT_GT(s[k], s[k - 1]) << "robot " << id;
  }
  // Robot 2: seen at first, nothing captured after 1.5 s from the start.
  ASSERT_FALSE(stamps[2].empty());
  const std::int64_t hidden_span = stamps[2].back() - stamps[2].front();
  EXPECT_LT(hidden_span, 1'600'000'000LL);
  EXPECT_GT(stamps[0].back() - stamps[2].back(), 1'000'000'000LL) << "robot 0 went on after robot 2 was hidden";
  EXPECT_GE(stamps[2].size(), 10u);
}

// (2) A forward packet on robot 1's TCP port: its wheels are steps_to_speed,
// it moves, and the others stay where they are.
TEST_F(LabEmulatorProcessTest, TcpForwardPacketMovesTheRobotAtStepsToSpeed) {
  start_emulator(71);
  const std::map<int, Row> start = wait_for_metrics([](const auto&) { return true; }, seconds(20));
  ASSERT_EQ(start.size(), 3u);
  testing::TcpClient client(tcp_port(1));
  EpuckCommand forward;
  forward.left_steps = 600;
  forward.right_steps = 600;
  ASSERT_TRUE(client.send(encode(forward)));
  const std::map<int, Row> moving = wait_for_metrics([&](const std::map<int, Row>& rows) {
    const Row& r = rows.at(1);
    return std::hypot(number(r, "x") - number(start.at(1), "x"), number(r, "y") - number(start.at(1), "y")) > 0.02;
  }, seconds(30));
  ASSERT_EQ(moving.size(), 3u);
  const Row& r = moving.at(1);
  EXPECT_NEAR(number(r, "left"), speed(600), 1e-6);
  EXPECT_NEAR(number(r, "right"), speed(600), 1e-6);
  EXPECT_EQ(r.at("commands"), "1");
  EXPECT_EQ(r.at("connected"), "1");
  for (int other : {0, 2}) {
    EXPECT_EQ(moving.at(other).at("x"), start.at(other).at("x"));
    EXPECT_EQ(moving.at(other).at("y"), start.at(other).at("y"));
    EXPECT_EQ(moving.at(other).at("commands"), "0");
  }
}

// (3) The ROS 2 pose of epuck_0, as vrpn_mocap publishes it; then the DDS
// command inputs (ROS 2 cmd_vel and mact/wheel_cmd).
TEST_F(LabEmulatorProcessTest, Ros2PoseStampedOnTheVrpnMocapTopicAndDdsCommands) {
  constexpr std::uint32_t kDomain = 72;
  dds::Participant participant(kDomain);
  namespace ros = geometry_msgs::msg::dds_;
  dds::Reader<ros::PoseStamped_PubSubType> reader(participant, "rt/vrpn_mocap/epuck_0/pose", dds::kMocapQos.reader);
  start_emulator(kDomain, {"--mocap-output", "both"});
  ASSERT_TRUE(reader.wait_for_writers(1, seconds(20))) << log();
  const YAML::Node robot0 = YAML::LoadFile(robots_path())["robots"][0];
  const double start_x = robot0["start"][0].as<double>();
  const double start_y = robot0["start"][1].as<double>();
  ros::PoseStamped_ pose;
  int received = 0;
  std::int64_t first_stamp = 0, last_stamp = 0;
  wait_until([&] {
    while (reader.take(pose)) {
      ++received;
      const std::int64_t stamp = static_cast<std::int64_t>(pose.header().stamp().sec()) * 1'000'000'000LL +
                                 pose.header().stamp().nanosec();
      if (received == 1) first_stamp = stamp;
      EXPECT_GT(stamp, last_stamp);
      last_stamp = stamp;
      EXPECT_EQ(pose.header().frame_id(), "world");
      EXPECT_LT(pose.header().stamp().nanosec(), 1'000'000'000u);
      EXPECT_NEAR(pose.pose().position().x(), start_x, 0.01);  // robot 0 is not commanded: noise only
      EXPECT_NEAR(pose.pose().position().y(), start_y, 0.01);
      EXPECT_EQ(pose.pose().position().z(), 0.0);
      const auto& q = pose.pose().orientation();
      EXPECT_EQ(q.x(), 0.0);
      EXPECT_EQ(q.y(), 0.0);
      EXPECT_NEAR(q.z() * q.z() + q.w() * q.w(), 1.0, 1e-9);
      // Robot 0 faces -x (yaw pi): |z| ~ 1, w ~ 0 (yaw noise 0.01 rad).
      EXPECT_NEAR(std::abs(q.z()), 1.0, 1e-3);
      EXPECT_LT(std::abs(q.w()), 0.05);
    }
    return received >= 120;
  }, seconds(60));
  EXPECT_GE(received, 120) << log();
  EXPECT_GT(last_stamp, first_stamp);
  EXPECT_LT(std::abs(first_stamp - now_ns()), 60'000'000'000LL);

  // Commands over DDS: ROS 2 cmd_vel for epuck_1, mact/wheel_cmd for robot 2
  // (resent until the metrics show them: the cmd_vel reader is best effort).
  dds::Writer<ros::Twist_PubSubType> cmd_vel(participant, "rt/epuck_1/cmd_vel", dds::kWheelCmdQos.writer);
  dds::Writer<mact::msg::WheelCmdPubSubType> wheel_cmd(participant, dds::topic_name(dds::kWheelCmdTopic),
                                                        dds::kWheelCmdQos.writer);
  ASSERT_TRUE(cmd_vel.wait_for_readers(1, seconds(20)));
  ASSERT_TRUE(wheel_cmd.wait_for_readers(1, seconds(20)));
  ros::Twist_ twist;
  twist.linear().x(0.05);
  twist.angular().z(0.5);
  mact::msg::WheelCmd wheels;
  wheels.robot_id(2);
  wheels.left(0.03F);
  wheels.right(0.04F);
  const common::WheelSpeeds expected = common::twist_to_wheels({0.05, 0.5}, 0.052);
  const std::map<int, Row> rows = wait_for_metrics([&](const std::map<int, Row>& r) {
    cmd_vel.write(twist);
    wheel_cmd.write(wheels);
    return r.at(1).at("commands") != "0" && r.at(2).at("commands") != "0";
  }, seconds(30));
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_NEAR(number(rows.at(1), "left"), expected.left, 1e-6);
  EXPECT_NEAR(number(rows.at(1), "right"), expected.right, 1e-6);
  EXPECT_NEAR(number(rows.at(2), "left"), 0.03, 1e-6);
  EXPECT_NEAR(number(rows.at(2), "right"), 0.04, 1e-6);
  EXPECT_EQ(rows.at(0).at("commands"), "0");
}

// (4) SIGTERM: exit code 0, the final metrics file and the summary line.
TEST_F(LabEmulatorProcessTest, SigtermExitsCleanlyWithTheFinalMetrics) {
  ChildProcess& emulator = start_emulator(73);
  wait_for_metrics([](const auto&) { return true; }, seconds(20));
  ASSERT_TRUE(emulator.signal(SIGTERM));
  const std::optional<int> status = emulator.wait_for_exit(seconds(20));
  ASSERT_TRUE(status) << "still running 20 s after SIGTERM; log:\n" << log();
  EXPECT_TRUE(process::exited_cleanly(*status)) << process::describe_status(*status) << "\n" << log();
  const std::map<int, Row> rows = read_metrics(metrics_path());
  EXPECT_EQ(rows.size(), 3u) << read_file(metrics_path());
  for (const auto& [id, row] : rows) {
    EXPECT_EQ(row.at("arrived"), "0");
    EXPECT_GT(number(row, "steps_before_arrival"), 0.0);
  }
  EXPECT_NE(log().find("lab emulator: stopped: 0 of 3 robots arrived (NOT all arrived), danger-state rate"),
            std::string::npos) << log();
  EXPECT_FALSE(std::filesystem::exists(metrics_path() + ".tmp"));
}

// (5) The client process is killed (SIGKILL: the kernel closes its socket):
// like a real E-puck2 without a watchdog, the robot keeps its last speed.
TEST_F(LabEmulatorProcessTest, KilledClientLeavesTheRobotAtItsLastSpeed) {
  start_emulator(74);
  ProcessSpec spec;
  spec.name = "client";
  spec.argv = {self_path(), "--epuck-client", std::to_string(tcp_port(0)), "400", "450"};
  spec.log_path = dir_.file("client.log");
  ChildProcess client = ChildProcess::start(spec);
  const std::map<int, Row> driving =
      wait_for_metrics([](const std::map<int, Row>& rows) { return rows.at(0).at("connected") == "1" &&
                                                                   rows.at(0).at("commands") == "1"; },
                       seconds(30));
  ASSERT_EQ(driving.size(), 3u);
  ASSERT_TRUE(client.signal(SIGKILL));
  ASSERT_TRUE(client.wait_for_exit(seconds(10)));
  const std::map<int, Row> gone =
      wait_for_metrics([](const std::map<int, Row>& rows) { return rows.at(0).at("connected") == "0"; }, seconds(30));
  ASSERT_EQ(gone.size(), 3u);
  EXPECT_NEAR(number(gone.at(0), "left"), speed(400), 1e-6);
  EXPECT_NEAR(number(gone.at(0), "right"), speed(450), 1e-6);
  // And it drives on: the position keeps changing after the client is gone.
  const std::map<int, Row> later = wait_for_metrics([&](const std::map<int, Row>& rows) {
    return std::hypot(number(rows.at(0), "x") - number(gone.at(0), "x"),
                      number(rows.at(0), "y") - number(gone.at(0), "y")) > 0.02;
  }, seconds(30));
  ASSERT_EQ(later.size(), 3u);
  EXPECT_NEAR(number(later.at(0), "left"), speed(400), 1e-6);
  EXPECT_EQ(later.at(0).at("connected"), "0");
  EXPECT_NE(log().find("robot 0 TCP client gone"), std::string::npos) << log();
}

// Client mode: connect, send one packet, wait to be killed (60 s at most).
int epuck_client(int port, int left, int right) {
  testing::TcpClient client(port);
  EpuckCommand command;
  command.left_steps = static_cast<std::int16_t>(left);
  command.right_steps = static_cast<std::int16_t>(right);
  if (!client.send(encode(command))) return 1;
  std::this_thread::sleep_for(seconds(60));
  return 0;
}

}  // namespace
}  // namespace mact::gateway

int main(int argc, char** argv) {
  if (argc == 5 && std::string(argv[1]) == "--epuck-client") {
    return mact::gateway::epuck_client(std::atoi(argv[2]), std::atoi(argv[3]), std::atoi(argv[4]));
  }
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
