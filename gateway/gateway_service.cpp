#include "gateway/gateway_service.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <memory>
#include <optional>
#include <thread>

#include <fastdds/dds/core/condition/WaitSet.hpp>
#include <fastdds/dds/core/status/StatusMask.hpp>

#include "common/baselines/baselines_config.h"
#include "common/dds/endpoint.h"
#include "common/dds/messages.h"
#include "common/dds/participant.h"
#include "common/dds/topics.h"
#include "common/nn/gaussian_policy.h"
#include "common/policy/policy_factory.h"
#include "common/replay/incarnation.h"
#include "common/util/config_error.h"
#include "common/util/percentile.h"
#include "gateway/epuck_link.h"
#include "gateway/epuck_protocol.h"
#include "gateway/gateway_core.h"
#include "gateway/lab_transitions.h"
#include "idl/estopPubSubTypes.h"
#include "idl/mocapPubSubTypes.h"
#include "idl/policyPubSubTypes.h"
#include "idl/ros2_geometry_msgsPubSubTypes.h"
#include "idl/transitionsPubSubTypes.h"
#include "idl/wheel_cmdPubSubTypes.h"

namespace mact::gateway {
namespace {

namespace dds = common::dds;
namespace fdds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;
using PoseStampedType = geometry_msgs::msg::dds_::PoseStamped_PubSubType;
using TwistType = geometry_msgs::msg::dds_::Twist_PubSubType;

// Transition chunks held while no learner is matched or its history is full
// (a write never waits: max_blocking_time 0); beyond this the oldest is
// dropped, never the control loop stalled. 128 chunks of 50 steps are ~1.5 MB,
// 2.5 min of 8 robots' transitions at 31 steps/s.
constexpr std::size_t kMaxPendingChunks = 128;

double seconds_since(Clock::time_point origin, Clock::time_point t) {
  return std::chrono::duration<double>(t - origin).count();
}

void attach(fdds::WaitSet& waitset, fdds::DataReader* reader) {
  fdds::StatusCondition& condition = reader->get_statuscondition();
  condition.set_enabled_statuses(fdds::StatusMask::data_available());
  waitset.attach_condition(condition);
}

}  // namespace

GatewayService::GatewayService(const GatewayConfig& config) : config_(config) { config_.validate(); }

void GatewayService::run() {
  GatewayCore core(config_);
  const int n = core.num_robots();
  const std::string& prefix = config_.topic_prefix;

  // The policy the lab chose (a bad file is a ConfigError before any DDS).
  if (!config_.policy.spec.empty()) {
    const common::BaselinesConfig baselines = common::load_baselines_config(config_.baselines_path);
    std::string why;
    if (!core.set_policy(common::make_policy(common::parse_policy_spec(config_.policy.spec), config_.scenario,
                                             baselines),
                         0, why)) {
      throw common::ConfigError("policy " + config_.policy.spec + ": " + why);
    }
  }

  dds::Participant participant(config_.domain);
  fdds::WaitSet waitset;
  std::unique_ptr<dds::Reader<mact::msg::MocapPosePubSubType>> mocap_reader;
  std::vector<std::unique_ptr<dds::Reader<PoseStampedType>>> ros2_readers;
  if (config_.mocap.input == MocapInput::kMact) {
    mocap_reader = std::make_unique<dds::Reader<mact::msg::MocapPosePubSubType>>(
        participant, dds::topic_name(prefix, dds::kMocapTopic), dds::kMocapQos.reader);
    attach(waitset, mocap_reader->native());
  } else {
    for (int i = 0; i < n; ++i) {
      ros2_readers.push_back(std::make_unique<dds::Reader<PoseStampedType>>(
          participant, dds::ros2_topic_name(config_.mocap.ros2_prefix + "/", core.robot(i).body + "/pose"),
          dds::kMocapQos.reader));
      attach(waitset, ros2_readers.back()->native());
    }
  }
  dds::Reader<mact::msg::EStopPubSubType> estop_reader(participant, dds::topic_name(prefix, dds::kEStopTopic),
                                                       dds::kEStopQos.reader);
  attach(waitset, estop_reader.native());
  std::unique_ptr<dds::Reader<mact::msg::PolicyPubSubType>> policy_reader;
  if (config_.policy.source != PolicySource::kFile) {
    const std::string_view topic =
        config_.policy.source == PolicySource::kLive ? dds::kPolicyTopic : dds::kPromotedPolicyTopic;
    policy_reader = std::make_unique<dds::Reader<mact::msg::PolicyPubSubType>>(
        participant, dds::topic_name(prefix, topic), dds::kPolicyQos.reader);
    attach(waitset, policy_reader->native());
  }

  std::unique_ptr<dds::Writer<mact::msg::WheelCmdPubSubType>> wheel_writer;
  if (config_.outputs.wheel_cmd) {
    wheel_writer = std::make_unique<dds::Writer<mact::msg::WheelCmdPubSubType>>(
        participant, dds::topic_name(prefix, dds::kWheelCmdTopic), dds::kWheelCmdQos.writer);
  }
  std::vector<std::unique_ptr<dds::Writer<TwistType>>> cmd_vel_writers;
  if (config_.outputs.cmd_vel) {
    for (int i = 0; i < n; ++i) {
      cmd_vel_writers.push_back(std::make_unique<dds::Writer<TwistType>>(
          participant, dds::ros2_topic_name("", core.robot(i).body + "/cmd_vel"), dds::kWheelCmdQos.writer));
    }
  }
  // The robots' transitions (transitions.publish): one actor on mact/transitions.
  std::unique_ptr<LabTransitions> lab;
  std::unique_ptr<dds::Writer<mact::msg::TransitionBatchPubSubType>> chunk_writer;
  if (config_.transitions.publish) {
    lab = std::make_unique<LabTransitions>(config_.transitions, common::clock_incarnation(), config_.scenario,
                                           config_.safety.arrival_radius, core.obs_spec().dim(), n);
    chunk_writer = std::make_unique<dds::Writer<mact::msg::TransitionBatchPubSubType>>(
        participant, dds::topic_name(prefix, dds::kTransitionsTopic), dds::kTransitionsQos.writer);
  }
  std::vector<std::unique_ptr<EpuckLink>> links(static_cast<std::size_t>(n));
  if (config_.outputs.tcp) {
    for (int i = 0; i < n; ++i) {
      if (core.robot(i).tcp.empty()) continue;
      std::string host;
      int port = 0;
      parse_tcp_address(core.robot(i).tcp, "robot " + std::to_string(core.robot(i).id) + " tcp", host, port);
      links[static_cast<std::size_t>(i)] = std::make_unique<EpuckLink>(host, port, config_.outputs.link);
    }
  }

  const auto origin = Clock::now();
  auto now_s = [&] { return seconds_since(origin, Clock::now()); };
  const double period = config_.period();
  spdlog::info("gateway: {} robots, policy {} ({}), mocap {}, control every {:.1f} ms, outputs{}{}{}, domain {}", n,
               core.policy_name(), to_string(config_.policy.source),
               config_.mocap.input == MocapInput::kMact ? dds::topic_name(prefix, dds::kMocapTopic)
                                                        : "rt/" + config_.mocap.ros2_prefix + "/<body>/pose",
               period * 1e3, wheel_writer ? " wheel_cmd" : "", cmd_vel_writers.empty() ? "" : " cmd_vel",
               config_.outputs.tcp ? " tcp" : "", config_.domain);
  if (lab) {
    spdlog::info("gateway: publishing the robots' transitions on {} as actor {} (incarnation {}), chunks of up to "
                 "{} steps, with the policy's version (0 for a pinned file)",
                 dds::topic_name(prefix, dds::kTransitionsTopic), config_.transitions.actor_id, lab->incarnation(),
                 config_.transitions.chunk_length);
  }

  mact::msg::MocapPose pose_msg;
  geometry_msgs::msg::dds_::PoseStamped_ ros2_pose;
  mact::msg::EStop estop_msg;
  mact::msg::Policy policy_msg;
  mact::msg::WheelCmd wheel_msg;
  geometry_msgs::msg::dds_::Twist_ twist_msg;
  const std::uint64_t lab_hash = core.obs_spec().hash();

  auto send = [&](const std::vector<RobotCommand>& commands, bool blocking) {
    const double t = now_s();
    const std::int64_t stamp = dds::now_ns();
    for (std::size_t i = 0; i < commands.size(); ++i) {
      const RobotCommand& c = commands[i];
      if (wheel_writer) {
        wheel_msg.robot_id(c.robot_id);
        wheel_msg.left(static_cast<float>(c.speeds.left));
        wheel_msg.right(static_cast<float>(c.speeds.right));
        wheel_msg.policy_version(c.policy_version);
        wheel_msg.stamp_ns(stamp);
        wheel_msg.step(c.step);
        wheel_msg.stop_reasons(c.reasons);
        wheel_writer->write(wheel_msg);
      }
      if (!cmd_vel_writers.empty()) {
        const common::BodyTwist twist = common::wheels_to_twist(c.speeds, config_.scenario.agents.axle_length);
        twist_msg.linear().x(twist.v);
        twist_msg.angular().z(twist.omega);
        cmd_vel_writers[i]->write(twist_msg);
      }
      if (EpuckLink* link = links[i].get()) {
        EpuckCommand packet;
        packet.left_steps = speed_to_steps(c.speeds.left, config_.outputs.epuck);
        packet.right_steps = speed_to_steps(c.speeds.right, config_.outputs.epuck);
        if (blocking) {
          if (!link->send_blocking(encode(packet), std::chrono::milliseconds(300))) {
            spdlog::warn("gateway: robot {} ({}): could not send the stop packet", c.robot_id, link->endpoint());
          }
        } else {
          link->send(encode(packet), t);
        }
      }
    }
  };

  // Chunks wait here for a matched learner (volatile: written before, they
  // would reach no one) or room in the writer's history.
  // They travel together: every chunk held (up to 64) in one sample.
  std::deque<mact::msg::TransitionChunk> pending;
  std::vector<LabRobotStep> lab_steps;
  mact::msg::TransitionBatch batch_msg;
  auto flush_chunks = [&] {
    while (!pending.empty() && chunk_writer->matched_readers() > 0) {
      const std::size_t take = std::min<std::size_t>(pending.size(), 64);
      batch_msg.chunks().assign(pending.begin(), pending.begin() + static_cast<std::ptrdiff_t>(take));
      if (!chunk_writer->write(batch_msg)) break;
      counters_.chunks_published += take;
      pending.erase(pending.begin(), pending.begin() + static_cast<std::ptrdiff_t>(take));
    }
  };
  auto queue_ready = [&] {
    for (const common::TransitionChunk& chunk : lab->ready()) {
      if (pending.size() >= kMaxPendingChunks) {
        pending.pop_front();
        if (counters_.chunks_dropped++ == 0) {
          spdlog::warn("gateway: no learner takes the robots' transitions ({} chunks held): dropping the oldest",
                       kMaxPendingChunks);
        }
      }
      pending.emplace_back();
      dds::to_msg(chunk, pending.back());
    }
    lab->clear_ready();
    flush_chunks();
  };
  // After every control step: the step's transitions, then what the writer takes now.
  auto record_transitions = [&] {
    if (!lab) return;
    core.lab_steps(lab_steps);
    lab->record(lab_steps);
    queue_ready();
  };

  auto take_policies = [&] {
    if (!policy_reader) return;
    bool got = false;
    while (policy_reader->take(policy_msg)) got = true;  // keep-last 1: the newest matters
    if (!got) return;
    if (config_.policy.source == PolicySource::kLive && core.has_policy() &&
        policy_msg.version() <= core.policy_version()) {
      return;
    }
    std::string why;
    std::optional<common::GaussianPolicy> network = dds::from_msg(policy_msg, lab_hash, why);
    if (network) {
      why = common::learned_policy_mismatch(*network, core.obs_spec());
      if (!why.empty()) network.reset();
    }
    const std::string name = config_.policy.source == PolicySource::kLive ? "live" : "promoted";
    if (network && core.set_policy(common::make_learned_policy(std::move(*network), name), policy_msg.version(),
                                   why)) {
      ++counters_.policies_applied;
      spdlog::info("gateway: {} policy version {} in use (from step {})", name, policy_msg.version(),
                   core.counters().steps + 1);
    } else {
      ++counters_.policies_refused;
      spdlog::warn("gateway: refused {} policy version {}: {}; policy {} v{} stays", name, policy_msg.version(), why,
                   core.policy_name(), core.policy_version());
    }
  };

  // True when a stop was newly set: the caller stops the robots at once.
  auto take_estops = [&] {
    bool newly_set = false;
    while (estop_reader.take(estop_msg)) {
      const bool was = core.estop().active();
      core.on_estop(estop_msg.source(), estop_msg.active());
      if (estop_msg.active()) {
        spdlog::warn("gateway: E-STOP by '{}': {}", estop_msg.source(), estop_msg.reason());
      } else {
        spdlog::info("gateway: e-stop released by '{}'{}", estop_msg.source(),
                     core.estop().active() ? " (still stopped by others)" : "");
      }
      if (was && !core.estop().active()) spdlog::info("gateway: no e-stop active: robots may move");
      newly_set = newly_set || (!was && core.estop().active());
    }
    return newly_set;
  };

  // Returns the receive time of the newest pose taken (nullopt: none).
  auto take_poses = [&]() -> std::optional<double> {
    std::optional<double> newest;
    if (mocap_reader) {
      while (mocap_reader->take(pose_msg)) {
        const double t = now_s();
        const std::optional<int> robot = core.robot_by_id(pose_msg.id());
        if (!robot || !pose_msg.valid()) continue;
        if (core.on_pose(*robot, static_cast<double>(pose_msg.stamp_ns()) * 1e-9, pose_msg.x(), pose_msg.y(),
                         pose_msg.yaw(), t)) {
          newest = t;
        }
      }
    }
    for (int i = 0; i < static_cast<int>(ros2_readers.size()); ++i) {
      while (ros2_readers[static_cast<std::size_t>(i)]->take(ros2_pose)) {
        const double t = now_s();
        const auto& q = ros2_pose.pose().orientation();
        const std::optional<double> yaw = yaw_from_quaternion(q.x(), q.y(), q.z(), q.w());
        if (!yaw) continue;
        const auto& stamp = ros2_pose.header().stamp();
        const double capture = static_cast<double>(stamp.sec()) + 1e-9 * static_cast<double>(stamp.nanosec());
        if (core.on_pose(i, capture, ros2_pose.pose().position().x(), ros2_pose.pose().position().y(), *yaw, t)) {
          newest = t;
        }
      }
    }
    return newest;
  };

  double next_step = now_s() + period;
  double next_status = now_s() + config_.status_period;
  // When poses stop, a step still runs this long after it was due.
  const double timer_grace = std::min(0.5 * config_.safety.stale_pose_timeout, period);
  fdds::ConditionSeq active;
  while (!stop_.load()) {
    const double wait = std::clamp(next_step + timer_grace - now_s(), 0.0, 0.05);
    waitset.wait(active, eprosima::fastrtps::Duration_t(wait));
    if (take_estops()) {
      // Not at the next step: now (an extra step, numbered as any other).
      send(core.step(now_s()), false);
      ++counters_.steps;
      record_transitions();
    }
    const std::optional<double> pose_received = take_poses();
    // Every wake (a sample left untaken would keep the wait set triggered):
    // outside core.step(), so a swap always falls between two steps.
    take_policies();
    const double t = now_s();
    if (t < next_step || (!pose_received && t < next_step + timer_grace)) continue;
    send(core.step(t), false);
    ++counters_.steps;
    // The final percentiles are over the first 10M steps (~3.6 days at 31 Hz; 80 MB).
    if (pose_received && counters_.latency_ms.size() < 10'000'000) {
      counters_.latency_ms.push_back((now_s() - *pose_received) * 1e3);
    }
    record_transitions();
    next_step += period;
    if (next_step < t) next_step = t + period;  // fell behind: do not burst
    if (t >= next_status) {
      next_status = t + config_.status_period;
      int moving = 0;
      std::string stopped;
      const std::vector<RobotCommand>& last = core.last_commands();
      for (const RobotCommand& c : last) {
        if (c.reasons == kStopNone) {
          ++moving;
        } else if (c.reasons != kStopArrived) {
          stopped += " " + std::to_string(c.robot_id) + " (" + describe_stop_reasons(c.reasons) + ")";
        }
      }
      const std::size_t k = std::min<std::size_t>(counters_.latency_ms.size(), 2000);
      const std::vector<double> recent(counters_.latency_ms.end() - static_cast<std::ptrdiff_t>(k),
                                       counters_.latency_ms.end());
      spdlog::info("gateway: step {}, policy {} v{}, {} of {} moving{}{}; pose-in to command-out p50 {:.2f} ms, "
                   "p99 {:.2f} ms{}", core.counters().steps, core.policy_name(), core.policy_version(), moving, n,
                   stopped.empty() ? "" : ", stopped:", stopped, common::percentile(recent, 50),
                   common::percentile(recent, 99),
                   config_.scenario.safety_filter.enabled
                       ? fmt::format("; safety filter changed {} actions", core.counters().actions_filtered)
                       : std::string());
      if (lab) {
        spdlog::info("gateway: transitions: {} chunks published, {} waiting, {} dropped; {} episodes, {} arrivals",
                     counters_.chunks_published, pending.size(), counters_.chunks_dropped, lab->counters().episodes,
                     lab->counters().arrivals);
      }
    }
  }

  // Every robot to zero, on every output, before returning.
  send(core.stop_all(), true);
  if (wheel_writer) wheel_writer->wait_for_acknowledgments(std::chrono::seconds(1));
  for (auto& w : cmd_vel_writers) w->wait_for_acknowledgments(std::chrono::seconds(1));
  if (lab) {
    // Every open segment ends (truncated); hand what is left to a matched
    // learner for at most 2 s, the robots already stopped.
    lab->finish();
    queue_ready();
    const auto give_up = Clock::now() + std::chrono::seconds(2);
    while (!pending.empty() && chunk_writer->matched_readers() > 0 && Clock::now() < give_up) {
      flush_chunks();
      if (!pending.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    chunk_writer->wait_for_acknowledgments(std::chrono::seconds(2));
    counters_.chunks_dropped += pending.size();
    const LabTransitionsCounters& lc = lab->counters();
    spdlog::info("gateway: transitions: {} chunks ({} steps) recorded, {} published, {} dropped; {} episodes, {} "
                 "arrivals, {} ended by a stop, {} steps without an observed outcome",
                 lc.chunks, lc.transitions, counters_.chunks_published, counters_.chunks_dropped, lc.episodes,
                 lc.arrivals, lc.stops, lc.unknown_outcomes);
  }
  spdlog::info("gateway: stopped every robot; done: {} control steps, {} policies applied, {} refused, pose-in to "
               "command-out p50 {:.3f} ms p99 {:.3f} ms over {} steps",
               counters_.steps, counters_.policies_applied, counters_.policies_refused,
               common::percentile(counters_.latency_ms, 50), common::percentile(counters_.latency_ms, 99),
               counters_.latency_ms.size());
}

}  // namespace mact::gateway
