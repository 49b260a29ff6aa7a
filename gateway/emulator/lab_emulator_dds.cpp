// The lab emulator's DDS edge and real-time loop (LabEmulator): MocapPose and
// PoseStamped out, WheelCmd and Twist in; everything else is LabCore.
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <thread>
#include <vector>

#include "common/dds/endpoint.h"
#include "common/dds/participant.h"
#include "common/dds/topics.h"
#include "gateway/emulator/lab_emulator.h"
#include "idl/mocapPubSubTypes.h"
#include "idl/ros2_geometry_msgsPubSubTypes.h"
#include "idl/wheel_cmdPubSubTypes.h"

namespace mact::gateway {
namespace {

namespace dds = common::dds;
namespace ros = geometry_msgs::msg::dds_;
using Clock = std::chrono::steady_clock;

std::int64_t system_now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

// More than this behind real time, the loop drops the backlog instead of
// running the missed steps back to back.
constexpr std::chrono::milliseconds kMaxBacklog{250};
// A step started later than this after its slot counts as late.
constexpr std::chrono::milliseconds kLateStep{5};

void to_pose_stamped(const BodyPose& pose, std::int64_t stamp_ns, const std::string& frame_id, ros::PoseStamped_& msg) {
  const std::int64_t sec = stamp_ns / 1'000'000'000;
  msg.header().stamp().sec(static_cast<std::int32_t>(sec));
  msg.header().stamp().nanosec(static_cast<std::uint32_t>(stamp_ns - sec * 1'000'000'000));
  msg.header().frame_id(frame_id);
  msg.pose().position().x(pose.x);
  msg.pose().position().y(pose.y);
  msg.pose().position().z(0.0);
  // Yaw about +z; ROS 2's default w = 1 is not on the wire: always set w.
  msg.pose().orientation().x(0.0);
  msg.pose().orientation().y(0.0);
  msg.pose().orientation().z(std::sin(0.5 * pose.yaw));
  msg.pose().orientation().w(std::cos(0.5 * pose.yaw));
}

}  // namespace

LabEmulator::LabEmulator(const LabEmulatorConfig& config) : core_(std::make_unique<LabCore>(config)) {}
LabEmulator::~LabEmulator() = default;

void LabEmulator::run() {
  LabCore& core = *core_;
  const LabEmulatorConfig& config = core.config();
  const int n = core.num_robots();
  const bool mact_out = config.mocap_output != MocapOutput::kRos2;
  const bool ros2_out = config.mocap_output != MocapOutput::kMact;

  dds::Participant participant(config.domain);
  std::unique_ptr<dds::Writer<mact::msg::MocapPosePubSubType>> mocap_writer;
  if (mact_out) {
    mocap_writer = std::make_unique<dds::Writer<mact::msg::MocapPosePubSubType>>(
        participant, dds::topic_name(config.topic_prefix, dds::kMocapTopic), dds::kMocapQos.writer);
  }
  // vrpn_mocap publishes with sensor-data QoS (best effort), as the mocap profile does.
  std::vector<std::unique_ptr<dds::Writer<ros::PoseStamped_PubSubType>>> pose_writers;
  // A best-effort reader (the mocap reader profile) matches cmd_vel publishers
  // of either reliability; ROS 2 tools publish reliable by default.
  std::vector<std::unique_ptr<dds::Reader<ros::Twist_PubSubType>>> twist_readers;
  for (int i = 0; i < n; ++i) {
    if (ros2_out) {
      pose_writers.push_back(std::make_unique<dds::Writer<ros::PoseStamped_PubSubType>>(
          participant, dds::ros2_topic_name(config.ros2_prefix + "/" + config.body_name(i) + "/", "pose"),
          dds::kMocapQos.writer));
    }
    twist_readers.push_back(std::make_unique<dds::Reader<ros::Twist_PubSubType>>(
        participant, dds::ros2_topic_name(config.cmd_vel_prefix + config.body_name(i) + "/", "cmd_vel"),
        dds::kMocapQos.reader));
  }
  dds::Reader<mact::msg::WheelCmdPubSubType> wheel_reader(
      participant, dds::topic_name(config.topic_prefix, dds::kWheelCmdTopic), dds::kWheelCmdQos.reader);

  if (!config.robots_out.empty()) write_text_atomically(config.robots_out, core.robots_yaml());
  std::string ports;
  for (int i = 0; i < n; ++i) {
    if (i > 0) ports += ',';
    ports += std::to_string(core.tcp_port(i));
  }
  spdlog::info("lab emulator: {} robots ({}), physics {} Hz, mocap {} Hz ({}; noise {} m, {} rad, latency {} s, "
               "drop {}), TCP 127.0.0.1 ports {}{}, domain {}{}",
               n, config.scenario_source, config.physics_rate, config.mocap.rate, to_string(config.mocap_output),
               config.mocap.noise, config.mocap.yaw_noise, config.mocap.latency, config.mocap.drop, ports,
               config.stop_on_link_loss ? " (stop on link loss)" : "", config.domain,
               config.robots_out.empty() ? std::string() : ", robots in " + config.robots_out);
  for (const HideRule& rule : config.hide) {
    spdlog::info("lab emulator: robot {} hidden from mocap from {} s on", rule.robot, rule.after);
  }

  mact::msg::WheelCmd wheel_cmd;
  ros::Twist_ twist;
  mact::msg::MocapPose mocap_msg;
  ros::PoseStamped_ pose_msg;
  std::vector<MocapFrame> frames;
  std::vector<bool> was_connected(static_cast<std::size_t>(n), false);

  const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(core.dt()));
  const auto metrics_period =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(config.metrics_period));
  const auto start = Clock::now();
  auto slot = start;  // when the next step is due
  auto next_metrics = start + metrics_period;
  auto last_late_log = start - std::chrono::hours(1);
  std::uint64_t late_steps = 0;
  double dropped_seconds = 0.0;
  double worst_lag_ms = 0.0;
  std::uint64_t poses_published = 0;

  auto write_metrics = [&] {
    if (!config.metrics_out.empty()) write_text_atomically(config.metrics_out, metrics_csv(core.status()));
  };

  while (!stop_.load()) {
    if (config.max_seconds > 0.0 && core.time() >= config.max_seconds - 0.5 * core.dt()) break;

    // Commands: the newest per robot wins (TCP is serviced inside step()).
    while (wheel_reader.take(wheel_cmd)) core.command_wheels(wheel_cmd.robot_id(), wheel_cmd.left(), wheel_cmd.right());
    for (int i = 0; i < n; ++i) {
      while (twist_readers[static_cast<std::size_t>(i)]->take(twist)) {
        core.command_twist(i, twist.linear().x(), twist.angular().z());
      }
    }

    core.step(system_now_ns());

    frames.clear();
    core.release_frames(frames);
    for (const MocapFrame& frame : frames) {
      for (const BodyPose& pose : frame.poses) {
        if (mocap_writer) {
          mocap_msg.id(static_cast<std::uint32_t>(pose.id));
          mocap_msg.x(pose.x);
          mocap_msg.y(pose.y);
          mocap_msg.yaw(pose.yaw);
          mocap_msg.valid(true);
          mocap_msg.stamp_ns(frame.stamp_ns);
          mocap_writer->write(mocap_msg);
        }
        if (ros2_out) {
          to_pose_stamped(pose, frame.stamp_ns, config.frame_id, pose_msg);
          pose_writers[static_cast<std::size_t>(pose.id)]->write(pose_msg);
        }
        ++poses_published;
      }
    }

    for (int i = 0; i < n; ++i) {
      const bool now_connected = core.connected(i);
      if (now_connected != was_connected[static_cast<std::size_t>(i)]) {
        const common::WheelSpeeds w = core.wheels(i);
        spdlog::info("lab emulator: robot {} TCP client {} at {:.2f} s (wheels {:.4f}, {:.4f} m/s)", i,
                     now_connected ? "connected" : "gone", core.time(), w.left, w.right);
        was_connected[static_cast<std::size_t>(i)] = now_connected;
      }
    }

    const auto now = Clock::now();
    if (now >= next_metrics) {
      write_metrics();
      next_metrics = now + metrics_period;
    }

    // Real-time pacing: the next slot, or catch up when late.
    slot += period;
    const auto lag = now - slot;
    if (lag > kLateStep) {
      ++late_steps;
      worst_lag_ms = std::max(worst_lag_ms, std::chrono::duration<double, std::milli>(lag).count());
      if (lag > kMaxBacklog) {
        dropped_seconds += std::chrono::duration<double>(lag).count();
        slot = now;
      }
      if (now - last_late_log > std::chrono::seconds(5)) {
        spdlog::warn("lab emulator: behind real time by {:.1f} ms at {:.2f} s simulated ({} late steps, {:.2f} s "
                     "dropped so far)",
                     std::chrono::duration<double, std::milli>(lag).count(), core.time(), late_steps,
                     dropped_seconds);
        last_late_log = now;
      }
    }
    std::this_thread::sleep_until(slot);
  }

  write_metrics();
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();
  const MocapCounters& mocap = core.mocap().counters();
  spdlog::info("lab emulator: stopped: {}", core.summary());
  spdlog::info("lab emulator: {} mocap frames, {} poses published ({} dropped, {} hidden), {} TCP links lost; "
               "{:.1f} s wall, {} late steps (worst {:.1f} ms), {:.2f} s dropped",
               mocap.frames, poses_published, mocap.poses_dropped, mocap.poses_hidden, core.counters().links_lost,
               wall, late_steps, worst_lag_ms, dropped_seconds);
}

}  // namespace mact::gateway
