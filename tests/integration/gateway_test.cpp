// The gateway in closed loop with the lab emulator, as real processes over
// real DDS and loopback TCP (ctest runs this binary in a private network
// namespace, tests/common/dds/run_isolated.sh): mact_lab_emulator simulates
// E-puck2 robots and publishes noisy, late, lossy mocap poses (1 mm, 10 ms,
// 1% dropped frames: its defaults); mact_gateway drives them over their
// E-puck2 Wi-Fi ports with Table 1's 10-agent MACT policy.
//
// What robots did comes from the emulator's metrics CSV (true positions,
// the wheel speeds in force, arrivals and danger states); what the gateway
// commanded comes from mact/wheel_cmd, recorded here (every sample). Every
// test has its own domain, bounds every wait, and stops every process it
// started (ChildProcess), also when an assertion fails.
#include <gtest/gtest.h>

#include <signal.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "common/dds/endpoint.h"
#include "common/dds/messages.h"
#include "common/dds/participant.h"
#include "common/dds/profiles.h"
#include "common/dds/topics.h"
#include "common/nn/gaussian_policy.h"
#include "common/process/child_process.h"
#include "common/replay/continuous_buffer.h"
#include "common/sim/observation.h"
#include "common/sim/scenario_config.h"
#include "idl/estopPubSubTypes.h"
#include "idl/mocapPubSubTypes.h"
#include "idl/policyPubSubTypes.h"
#include "idl/transitionsPubSubTypes.h"
#include "idl/wheel_cmdPubSubTypes.h"
#include "tests/common/process/process_test_util.h"
#include "tests/integration/process_fixture.h"

namespace mact {
namespace {

using process::ChildProcess;
using process::ProcessSpec;
using process::testing::read_file;
using process::testing::ScratchDir;
using process::testing::wait_until;
using std::chrono::milliseconds;
using std::chrono::seconds;
namespace dds = common::dds;

const std::string kBin = MACT_BINARY_DIR;
const std::string kMact = "mact=docs/results/final/10_mact_s1/policy.bin";
const std::string kSacFile = "docs/results/final/10_sac_s1/policy.bin";
constexpr std::uint8_t kStale = 2;
constexpr std::uint8_t kEStop = 4;

struct RobotRow {
  int id = 0;
  double x = 0, y = 0, left = 0, right = 0;
  bool arrived = false;
  long danger_steps = 0, steps_before_arrival = 0, collisions = 0, commands = 0;
};

// The emulator's metrics CSV (header first).
std::vector<RobotRow> parse_metrics(const std::string& text) {
  std::vector<RobotRow> rows;
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  if (line.rfind("id,x,y,yaw,left,right,arrived", 0) != 0) return rows;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) f.push_back(cell);
    if (f.size() < 14) return {};
    RobotRow r;
    r.id = std::stoi(f[0]);
    r.x = std::stod(f[1]);
    r.y = std::stod(f[2]);
    r.left = std::stod(f[4]);
    r.right = std::stod(f[5]);
    r.arrived = f[6] == "1";
    r.danger_steps = std::stol(f[8]);
    r.steps_before_arrival = std::stol(f[9]);
    r.collisions = std::stol(f[10]);
    r.commands = std::stol(f[12]);
    rows.push_back(r);
  }
  return rows;
}

// Every mact/wheel_cmd sample, in arrival order, and mocap stamps per robot.
class Recorder {
 public:
  explicit Recorder(std::uint32_t domain)
      : participant_(domain),
        commands_(participant_, dds::topic_name(dds::kWheelCmdTopic), dds::kWheelCmdRecorderQos),
        mocap_(participant_, dds::topic_name(dds::kMocapTopic), dds::kMocapQos.reader) {}
  void poll() {
    mact::msg::WheelCmd c;
    while (commands_.take(c)) log_.push_back(c);
    mact::msg::MocapPose p;
    while (mocap_.take(p)) last_capture_ns_[p.id()] = p.stamp_ns();
  }
  bool poll_until(const std::function<bool()>& done, milliseconds bound) {
    return wait_until([&] {
      poll();
      return done();
    }, bound);
  }
  const std::vector<mact::msg::WheelCmd>& log() const { return log_; }
  std::vector<mact::msg::WheelCmd> of(std::uint32_t robot) const {
    std::vector<mact::msg::WheelCmd> out;
    for (const auto& c : log_) if (c.robot_id() == robot) out.push_back(c);
    return out;
  }
  std::optional<std::int64_t> last_capture_ns(std::uint32_t robot) const {
    auto it = last_capture_ns_.find(robot);
    if (it == last_capture_ns_.end()) return std::nullopt;
    return it->second;
  }
  dds::Participant& participant() { return participant_; }

 private:
  dds::Participant participant_;
  dds::Reader<mact::msg::WheelCmdPubSubType> commands_;
  dds::Reader<mact::msg::MocapPosePubSubType> mocap_;
  std::vector<mact::msg::WheelCmd> log_;
  std::map<std::uint32_t, std::int64_t> last_capture_ns_;
};

bool moving(const mact::msg::WheelCmd& c) { return c.stop_reasons() == 0 && (c.left() != 0.0f || c.right() != 0.0f); }

// Step numbers of one robot's commands are consecutive (no missed command).
::testing::AssertionResult consecutive(const std::vector<mact::msg::WheelCmd>& commands) {
  for (std::size_t k = 1; k < commands.size(); ++k) {
    if (commands[k].step() != commands[k - 1].step() + 1) {
      return ::testing::AssertionFailure() << "step " << commands[k - 1].step() << " then " << commands[k].step();
    }
  }
  return ::testing::AssertionSuccess();
}

class GatewayTest : public testing::ProcessFixture {
 protected:
  GatewayTest() : ProcessFixture("mact_gateway_test") {}

  std::string robots_file() const { return dir_.file("robots.yaml"); }
  std::string metrics_file() const { return dir_.file("metrics.csv"); }
  std::vector<RobotRow> metrics() const { return parse_metrics(read_file(metrics_file())); }


  // The emulator with `robots` robots on `domain`; waits for its robots file.
  void emulator(std::uint32_t domain, int robots, const std::vector<std::string>& extra = {}) {
    std::vector<std::string> argv = {kBin + "/gateway/emulator/mact_lab_emulator", "--robots",
                                     std::to_string(robots), "--domain", std::to_string(domain),
                                     "--tcp-base-port", "0", "--robots-out", robots_file(), "--metrics-out",
                                     metrics_file(), "--max-seconds", "120"};
    argv.insert(argv.end(), extra.begin(), extra.end());
    start("emulator", argv);
    ASSERT_TRUE(wait_until([&] { return std::filesystem::exists(robots_file()); }, seconds(20)))
        << log("emulator");
  }
  ChildProcess& gateway(std::uint32_t domain, const std::vector<std::string>& extra = {},
                        const std::string& policy = kMact) {
    std::vector<std::string> argv = {kBin + "/gateway/mact_gateway", "--robots", robots_file(), "--policy", policy,
                                     "--domain", std::to_string(domain)};
    argv.insert(argv.end(), extra.begin(), extra.end());
    return start("gateway", argv);
  }
  // Waits until every robot of the metrics file satisfies `pred`.
  bool all_robots(const std::function<bool(const RobotRow&)>& pred, milliseconds bound) {
    return wait_until([&] {
      const std::vector<RobotRow> rows = metrics();
      if (rows.empty()) return false;
      for (const RobotRow& r : rows) if (!pred(r)) return false;
      return true;
    }, bound);
  }
  std::string metrics_text() const { return read_file(metrics_file()); }

  void closed_loop(std::uint32_t domain, int robots) {
    emulator(domain, robots);
    gateway(domain);
    EXPECT_TRUE(all_robots([](const RobotRow& r) { return r.arrived; }, seconds(90)))
        << "not every robot reached its goal; metrics:\n" << metrics_text() << "\ngateway log:\n" << log("gateway");
    // The gateway stops arrived robots: every robot still at the end.
    EXPECT_TRUE(all_robots([](const RobotRow& r) { return r.left == 0.0 && r.right == 0.0; }, seconds(10)))
        << metrics_text();
    for (const RobotRow& r : metrics()) {
      EXPECT_EQ(r.danger_steps, 0) << "robot " << r.id << " was in a danger state";
      EXPECT_EQ(r.collisions, 0) << "robot " << r.id;
      EXPECT_GT(r.commands, 100) << "robot " << r.id << " was driven over its Wi-Fi port";
    }
    ASSERT_TRUE(child("gateway").signal(SIGINT));
    const auto status = child("gateway").wait_for_exit(seconds(10));
    ASSERT_TRUE(status);
    EXPECT_EQ(process::exit_code(*status), 0) << log("gateway");
    EXPECT_NE(log("gateway").find("stopped every robot"), std::string::npos) << log("gateway");
  }

};

// Must-show: closed loop with 5 and with 8 robots, mocap noise 1 mm, 10 ms
// latency, 1% dropped frames: every goal reached, no danger state.
TEST_F(GatewayTest, FiveRobotsReachEveryGoalWithoutDanger) { closed_loop(80, 5); }
TEST_F(GatewayTest, EightRobotsReachEveryGoalWithoutDanger) { closed_loop(81, 8); }

// ROS 2 as the lab's drivers speak it: poses from vrpn_mocap-style
// rt/vrpn_mocap/<body>/pose (PoseStamped), commands out as rt/<body>/cmd_vel
// (Twist) only (no Wi-Fi, no mact/wheel_cmd): the robots still get home.
TEST_F(GatewayTest, Ros2PosesInAndCmdVelOut) {
  constexpr std::uint32_t kDomain = 89;
  emulator(kDomain, 5, {"--mocap-output", "ros2"});
  const std::string config = dir_.file("gateway_ros2.yaml");
  std::ofstream(config) << "robots_file: " << robots_file() << "\n"
                        << "policy: {spec: \"" << kMact << "\"}\n"
                        << "mocap: {input: ros2, ros2_prefix: vrpn_mocap}\n"
                        << "outputs: {wheel_cmd: false, cmd_vel: true, tcp: false}\n";
  start("gateway", {kBin + "/gateway/mact_gateway", "-c", config, "--domain", std::to_string(kDomain)});
  EXPECT_TRUE(all_robots([](const RobotRow& r) { return r.arrived; }, seconds(90)))
      << metrics_text() << "\ngateway log:\n" << log("gateway");
  for (const RobotRow& r : metrics()) {
    EXPECT_EQ(r.danger_steps, 0) << "robot " << r.id;
    EXPECT_GT(r.commands, 100) << "robot " << r.id << " was driven over cmd_vel";
  }
  ASSERT_TRUE(child("gateway").signal(SIGTERM));
  ASSERT_TRUE(child("gateway").wait_for_exit(seconds(10)));
  EXPECT_TRUE(all_robots([](const RobotRow& r) { return r.left == 0.0 && r.right == 0.0; }, seconds(5)))
      << metrics_text();
}

// Issue 13: with transitions.publish the gateway feeds a learner like any
// actor. Every chunk it publishes on mact/transitions decodes and a learner's
// buffer accepts it (no drop, no gap, every chunk continuing its segment bit
// for bit), and every robot's arrival ends its episode with a terminal step.
TEST_F(GatewayTest, PublishesTheRobotsTransitionsForALearner) {
  constexpr std::uint32_t kDomain = 79;
  constexpr int kRobots = 5;
  constexpr int kChunkLength = 20;
  dds::Participant participant(kDomain);
  dds::Reader<mact::msg::TransitionBatchPubSubType> reader(participant, dds::topic_name(dds::kTransitionsTopic),
                                                           dds::kTransitionsQos.reader);
  common::ContinuousBufferConfig buffer_config;
  buffer_config.capacity = 200000;
  buffer_config.obs_dim =
      common::make_observation_spec(common::load_scenario_config("deploy/configs/scenario_10.yaml")).dim();
  buffer_config.act_dim = 2;
  common::ContinuousTransitionBuffer buffer(buffer_config);
  std::vector<common::TransitionChunk> chunks;
  int undecodable = 0, refused = 0;
  std::map<std::uint32_t, int> terminals;  // agent -> terminal steps
  mact::msg::TransitionBatch msg;
  auto poll = [&] {
    while (reader.take(msg)) {
      std::vector<common::TransitionChunk> decoded;
      const dds::BatchDecode d = dds::from_msg(msg, decoded);
      undecodable += static_cast<int>(d.bad_dims + d.bad_size);
      for (common::TransitionChunk& chunk : decoded) {
        if (buffer.add_chunk(chunk) != common::ChunkStatus::kAccepted) ++refused;
        terminals[chunk.agent_id] += chunk.terminals.back();
        chunks.push_back(std::move(chunk));
      }
    }
  };

  emulator(kDomain, kRobots);
  const std::string config = dir_.file("gateway_transitions.yaml");
  std::ofstream(config) << "robots_file: " << robots_file() << "\n"
                        << "policy: {spec: \"" << kMact << "\"}\n"
                        << "transitions: {publish: true, actor_id: 1000, chunk_length: " << kChunkLength << "}\n";
  start("gateway", {kBin + "/gateway/mact_gateway", "-c", config, "--domain", std::to_string(kDomain)});
  EXPECT_TRUE(all_robots([](const RobotRow& r) { return r.arrived; }, seconds(90)))
      << metrics_text() << "\ngateway log:\n" << log("gateway");
  EXPECT_TRUE(wait_until([&] {
    poll();
    return static_cast<int>(terminals.size()) == kRobots;
  }, seconds(10))) << terminals.size() << " robots' terminal steps seen\n" << log("gateway");
  ASSERT_TRUE(child("gateway").signal(SIGINT));
  const auto status = child("gateway").wait_for_exit(seconds(10));
  ASSERT_TRUE(status);
  EXPECT_EQ(process::exit_code(*status), 0) << log("gateway");
  poll();  // the gateway handed everything over before exiting

  ASSERT_GT(chunks.size(), 0u) << log("gateway");
  EXPECT_EQ(undecodable, 0);
  EXPECT_EQ(refused, 0);
  const common::BufferCounters& b = buffer.counters();
  EXPECT_EQ(b.dropped_total(), 0u);
  EXPECT_EQ(b.chunks_accepted, chunks.size());
  EXPECT_EQ(b.gaps, 0u) << "no chunk lost";
  EXPECT_EQ(b.continuity_breaks, 0u);
  std::map<std::uint32_t, long> steps;  // agent -> transitions
  for (const common::TransitionChunk& c : chunks) {
    EXPECT_EQ(c.actor_id, 1000u);
    EXPECT_EQ(c.policy_version, 0u) << "a pinned file";
    EXPECT_LE(c.steps(), kChunkLength);
    steps[c.agent_id] += c.steps();
  }
  for (int i = 0; i < kRobots; ++i) {
    const auto agent = static_cast<std::uint32_t>(i);
    EXPECT_EQ(terminals[agent], 1) << "robot " << i << ": its arrival is terminal, once";
    // 1.7 m at most 0.14 m/s in 32 ms steps: at least ~380 transitions.
    EXPECT_GT(steps[agent], 300) << "robot " << i;
  }
  EXPECT_EQ(b.steps_accepted, static_cast<std::uint64_t>(buffer.size()));
  // Its exit summary: "... N published, 0 dropped; ...".
  EXPECT_TRUE(std::regex_search(log("gateway"), std::regex("[0-9]+ published, 0 dropped"))) << log("gateway");
}

// Must-show: when one robot's poses stop, its commanded speed is zero within
// 200 ms while the others keep moving.
TEST_F(GatewayTest, LostPosesStopThatRobotOnly) {
  constexpr std::uint32_t kDomain = 82;
  Recorder rec(kDomain);
  emulator(kDomain, 5, {"--hide", "2@3"});
  gateway(kDomain);
  // Poses of robot 2 stop 3 s after the emulator starts: wait until none has
  // come for a second (a loaded machine may make it stale for a moment before).
  ASSERT_TRUE(rec.poll_until([&] {
    const auto last = rec.last_capture_ns(2);
    return last && dds::now_ns() - *last > 1'000'000'000;
  }, seconds(30))) << log("emulator");
  rec.poll();
  const std::optional<std::int64_t> last_capture = rec.last_capture_ns(2);
  ASSERT_TRUE(last_capture);
  // The emulator published robot 2's last pose 10 ms (its latency) after capture.
  const std::int64_t last_published = *last_capture + 10'000'000;
  const std::vector<mact::msg::WheelCmd> two = rec.of(2);
  std::optional<std::int64_t> first_zero;
  for (const auto& c : two) {
    if (c.stamp_ns() > last_published && (c.stop_reasons() & kStale) && c.left() == 0.0f && c.right() == 0.0f) {
      first_zero = c.stamp_ns();
      break;
    }
  }
  ASSERT_TRUE(first_zero);
  EXPECT_LE(*first_zero - last_published, 200'000'000) << "zero within 200 ms of the last pose";
  for (const auto& c : two) {
    if (c.stamp_ns() > *first_zero) {
      EXPECT_EQ(c.left(), 0.0f);
      EXPECT_EQ(c.right(), 0.0f);
    }
  }
  int others_moving = 0;
  for (std::uint32_t r : {0u, 1u, 3u, 4u}) {
    for (const auto& c : rec.of(r)) {
      if (c.stamp_ns() > *first_zero + 500'000'000 && moving(c)) {
        ++others_moving;
        break;
      }
    }
  }
  EXPECT_EQ(others_moving, 4) << "the other robots keep moving";
  const std::vector<RobotRow> rows = metrics();
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[2].left, 0.0);
  EXPECT_EQ(rows[2].right, 0.0);
}

// Must-show: mact/estop stops every robot within one control period; one
// source's release does not clear another's stop.
TEST_F(GatewayTest, EStopStopsAllAndIsLatchedPerSource) {
  constexpr std::uint32_t kDomain = 83;
  Recorder rec(kDomain);
  emulator(kDomain, 5);
  gateway(kDomain);
  ASSERT_TRUE(rec.poll_until([&] { return rec.log().size() > 50 * 5; }, seconds(30))) << log("gateway");
  dds::Writer<mact::msg::EStopPubSubType> alice(rec.participant(), dds::topic_name(dds::kEStopTopic),
                                                dds::kEStopQos.writer);
  dds::Writer<mact::msg::EStopPubSubType> bob(rec.participant(), dds::topic_name(dds::kEStopTopic),
                                              dds::kEStopQos.writer);
  ASSERT_TRUE(alice.wait_for_readers(1, seconds(10)));
  ASSERT_TRUE(bob.wait_for_readers(1, seconds(10)));
  auto estop = [&](dds::Writer<mact::msg::EStopPubSubType>& w, const std::string& source, bool active) {
    mact::msg::EStop e;
    e.source(source);
    e.active(active);
    e.reason("test");
    e.stamp_ns(dds::now_ns());
    EXPECT_TRUE(w.write(e));
    EXPECT_TRUE(w.wait_for_acknowledgments(seconds(5)));
    return e.stamp_ns();
  };
  const std::size_t before = rec.log().size();
  const std::int64_t stop_stamp = estop(alice, "alice", true);
  ASSERT_TRUE(rec.poll_until([&] { return rec.log().size() > before + 5 * 10; }, seconds(10)));
  // The first step stamped after the stop was written may have been computed
  // before it arrived; from the step after it on, every robot's command is
  // zero with the e-stop bit: stopped within one control period.
  std::uint64_t first_after = 0;
  for (std::size_t k = before; k < rec.log().size(); ++k) {
    if (rec.log()[k].stamp_ns() >= stop_stamp) {
      first_after = rec.log()[k].step();
      break;
    }
  }
  ASSERT_GT(first_after, 0u);
  int checked = 0;
  for (std::size_t k = before; k < rec.log().size(); ++k) {
    const auto& c = rec.log()[k];
    if (c.step() > first_after) {
      ++checked;
      EXPECT_TRUE(c.stop_reasons() & kEStop) << "robot " << c.robot_id() << " step " << c.step();
      EXPECT_EQ(c.left(), 0.0f);
      EXPECT_EQ(c.right(), 0.0f);
    }
  }
  EXPECT_GE(checked, 5 * 9);

  // Bob releases what he never set: nothing changes. Bob stops too, Alice
  // releases: still stopped. Bob releases: the robots move again.
  auto stopped_since = [&](std::size_t from) {
    for (std::size_t k = from; k < rec.log().size(); ++k) if (!(rec.log()[k].stop_reasons() & kEStop)) return false;
    return true;
  };
  std::size_t mark = rec.log().size();
  estop(bob, "bob", false);
  ASSERT_TRUE(rec.poll_until([&] { return rec.log().size() > mark + 5 * 15; }, seconds(10)));
  EXPECT_TRUE(stopped_since(mark)) << "a release by a source that never stopped changes nothing";
  estop(bob, "bob", true);
  mark = rec.log().size();
  estop(alice, "alice", false);
  ASSERT_TRUE(rec.poll_until([&] { return rec.log().size() > mark + 5 * 15; }, seconds(10)));
  EXPECT_TRUE(stopped_since(mark)) << "alice's release does not clear bob's stop";
  EXPECT_TRUE(all_robots([](const RobotRow& r) { return r.left == 0.0 && r.right == 0.0; }, seconds(5)))
      << metrics_text();
  mark = rec.log().size();
  estop(bob, "bob", false);
  EXPECT_TRUE(rec.poll_until([&] {
    for (std::size_t k = mark; k < rec.log().size(); ++k) if (moving(rec.log()[k])) return true;
    return false;
  }, seconds(10))) << "moving again once every source released";
}

// Must-show: a policy with another observation spec is refused and the old
// one keeps running; a promoted policy is swapped in mid-run, the commands'
// policy version changes, and no command is missed.
TEST_F(GatewayTest, RefusesAMismatchedPolicyAndHotSwapsAPromotedOne) {
  constexpr std::uint32_t kDomain = 84;
  Recorder rec(kDomain);
  emulator(kDomain, 5);
  gateway(kDomain, {"--policy-source", "promoted"});
  ASSERT_TRUE(rec.poll_until([&] { return rec.log().size() > 30 * 5; }, seconds(30))) << log("gateway");

  // The SAC policy's network under another observation-spec hash.
  const std::uint64_t lab_hash =
      common::make_observation_spec(common::load_scenario_config("deploy/configs/scenario_10.yaml")).hash();
  const common::GaussianPolicy sac = common::GaussianPolicy::load(kSacFile, lab_hash);
  mact::msg::Policy bad;
  dds::to_msg(sac, 5, 0, bad);
  bad.obs_spec_hash(lab_hash ^ 0x5a5a);
  bad.stamp_ns(dds::now_ns());
  {
    dds::Writer<mact::msg::PolicyPubSubType> w(rec.participant(), dds::topic_name(dds::kPromotedPolicyTopic),
                                               dds::kPolicyQos.writer);
    ASSERT_TRUE(w.wait_for_readers(1, seconds(10)));
    ASSERT_TRUE(w.write(bad));
    ASSERT_TRUE(w.wait_for_acknowledgments(seconds(5)));
    ASSERT_TRUE(wait_until([&] { return log("gateway").find("refused promoted policy version 5") != std::string::npos; },
                           seconds(10)))
        << log("gateway");
  }
  const std::size_t mark = rec.log().size();
  ASSERT_TRUE(rec.poll_until([&] { return rec.log().size() > mark + 5 * 10; }, seconds(10)));
  for (std::size_t k = mark; k < rec.log().size(); ++k) EXPECT_EQ(rec.log()[k].policy_version(), 0u);

  // Promote the SAC file as version 42 while the robots run.
  ChildProcess& promote = start("promote", {kBin + "/gateway/mact_promote", "--file", kSacFile, "--version", "42",
                                            "--domain", std::to_string(kDomain)});
  const auto status = promote.wait_for_exit(seconds(30));
  ASSERT_TRUE(status);
  EXPECT_EQ(process::exit_code(*status), 0) << log("promote");
  ASSERT_TRUE(rec.poll_until([&] {
    for (const auto& c : rec.of(0)) if (c.policy_version() == 42) return true;
    return false;
  }, seconds(10))) << log("gateway");
  ASSERT_TRUE(rec.poll_until([&] { return rec.of(0).back().step() > 5 + rec.of(0).front().step(); }, seconds(5)));
  for (std::uint32_t robot = 0; robot < 5; ++robot) {
    const std::vector<mact::msg::WheelCmd> cmds = rec.of(robot);
    EXPECT_TRUE(consecutive(cmds)) << "robot " << robot << ": a command missed across the swap";
    std::size_t swaps = 0;
    for (std::size_t k = 1; k < cmds.size(); ++k) {
      if (cmds[k].policy_version() != cmds[k - 1].policy_version()) {
        ++swaps;
        EXPECT_EQ(cmds[k - 1].policy_version(), 0u);
        EXPECT_EQ(cmds[k].policy_version(), 42u);
      }
    }
    EXPECT_EQ(swaps, 1u) << "robot " << robot;
  }
}

// Following the training policy is an explicit option (--policy-source
// live): the gateway takes each newer version on mact/policy and ignores an
// older one.
TEST_F(GatewayTest, LiveSourceFollowsNewerTrainingPolicies) {
  constexpr std::uint32_t kDomain = 78;
  Recorder rec(kDomain);
  emulator(kDomain, 3);
  gateway(kDomain, {"--policy-source", "live"});
  ASSERT_TRUE(rec.poll_until([&] { return rec.log().size() > 10 * 3; }, seconds(30))) << log("gateway");
  const std::uint64_t lab_hash =
      common::make_observation_spec(common::load_scenario_config("deploy/configs/scenario_10.yaml")).hash();
  const common::GaussianPolicy sac = common::GaussianPolicy::load(kSacFile, lab_hash);
  dds::Writer<mact::msg::PolicyPubSubType> w(rec.participant(), dds::topic_name(dds::kPolicyTopic),
                                             dds::kPolicyQos.writer);
  ASSERT_TRUE(w.wait_for_readers(1, seconds(10)));
  auto publish = [&](std::uint64_t version) {
    mact::msg::Policy msg;
    dds::to_msg(sac, version, 0, msg);
    msg.stamp_ns(dds::now_ns());
    ASSERT_TRUE(w.write(msg));
    ASSERT_TRUE(w.wait_for_acknowledgments(seconds(5)));
  };
  publish(7);
  ASSERT_TRUE(rec.poll_until([&] { return rec.log().back().policy_version() == 7; }, seconds(10))) << log("gateway");
  publish(5);  // older than the one in use: ignored
  const std::size_t mark = rec.log().size();
  ASSERT_TRUE(rec.poll_until([&] { return rec.log().size() > mark + 10 * 3; }, seconds(10)));
  for (std::size_t k = mark; k < rec.log().size(); ++k) EXPECT_EQ(rec.log()[k].policy_version(), 7u);
  publish(9);
  EXPECT_TRUE(rec.poll_until([&] { return rec.log().back().policy_version() == 9; }, seconds(10))) << log("gateway");
}

// Must-show: stopping the gateway with SIGINT or SIGTERM leaves every
// emulated robot at zero speed.
TEST_F(GatewayTest, SignalsLeaveEveryRobotAtZero) {
  for (const int sig : {SIGINT, SIGTERM}) {
    SCOPED_TRACE(sig == SIGINT ? "SIGINT" : "SIGTERM");
    const std::uint32_t domain = sig == SIGINT ? 85 : 86;
    emulator(domain, 5);
    gateway(domain);
    ASSERT_TRUE(all_robots([](const RobotRow& r) { return r.left != 0.0 || r.right != 0.0; }, seconds(30)))
        << metrics_text() << log("gateway");
    ASSERT_TRUE(child("gateway").signal(sig));
    const auto status = child("gateway").wait_for_exit(seconds(10));
    ASSERT_TRUE(status);
    EXPECT_EQ(process::exit_code(*status), 0) << log("gateway");
    EXPECT_TRUE(all_robots([](const RobotRow& r) { return r.left == 0.0 && r.right == 0.0; }, seconds(5)))
        << metrics_text();
    child("emulator").stop(seconds(5));
    std::filesystem::remove(robots_file());
    std::filesystem::remove(metrics_file());
  }
}

// Must-show: after a kill -9 of the gateway the emulated robots, like real
// E-puck2s with no command watchdog, keep their last speed; mact_watchdog
// (the guard the lab guide prescribes) stops them.
TEST_F(GatewayTest, KilledGatewayLeavesRobotsDrivingUnlessTheWatchdogStopsThem) {
  for (const bool guarded : {false, true}) {
    SCOPED_TRACE(guarded ? "with mact_watchdog" : "without a guard");
    const std::uint32_t domain = guarded ? 88 : 87;
    emulator(domain, 5);
    if (guarded) {
      start("watchdog", {kBin + "/gateway/mact_watchdog", "--robots", robots_file(), "--domain",
                         std::to_string(domain)});
    }
    gateway(domain);
    ASSERT_TRUE(all_robots([](const RobotRow& r) { return r.left != 0.0 || r.right != 0.0; }, seconds(30)))
        << metrics_text() << log("gateway");
    ASSERT_TRUE(child("gateway").signal(SIGKILL));
    ASSERT_TRUE(child("gateway").wait_for_exit(seconds(5)));
    if (guarded) {
      EXPECT_TRUE(all_robots([](const RobotRow& r) { return r.left == 0.0 && r.right == 0.0; }, seconds(5)))
          << metrics_text() << log("watchdog");
      EXPECT_NE(log("watchdog").find("zero speeds delivered"), std::string::npos) << log("watchdog");
      child("watchdog").stop(seconds(5));
    } else {
      std::this_thread::sleep_for(milliseconds(1500));
      int driving = 0;
      for (const RobotRow& r : metrics()) driving += (r.left != 0.0 || r.right != 0.0) ? 1 : 0;
      EXPECT_EQ(driving, 5) << "no guard: every robot keeps its last speed\n" << metrics_text();
    }
    child("emulator").stop(seconds(5));
    std::filesystem::remove(robots_file());
    std::filesystem::remove(metrics_file());
  }
}

}  // namespace
}  // namespace mact
