#pragma once
/// The gateway process (DESIGN.md): GatewayCore wired to DDS and the robots.
///
/// In: poses from mact/mocap or ROS 2 rt/<prefix>/<body>/pose (best-effort
/// readers, so vrpn_mocap's best-effort writers match), mact/estop, and the
/// policy the lab chose (a pinned file; mact/promoted_policy, promoted on
/// purpose with mact_promote; or, explicitly, the live mact/policy).
/// Out, by config: mact/wheel_cmd, ROS 2 rt/<body>/cmd_vel, E-puck2 Wi-Fi;
/// and, with transitions.publish, the robots' transitions on mact/transitions
/// (LabTransitions, lab_transitions.h) as actor transitions.actor_id: never
/// blocking the loop (a write that finds the learner's history full is
/// retried at the next step; chunks wait, at most 128, while no learner is
/// matched; beyond that the oldest are dropped, counted and logged), and
/// handed over for up to 2 s at exit.
///
/// The loop waits for mocap data; a control step runs on the first pose
/// that arrives once the step is due (steps keep the control period on
/// average), or on a timer when poses stop (so a stale robot is stopped).
/// A new policy is installed between steps; the commands' policy_version
/// changes and their step numbers stay consecutive. On stop() (SIGINT,
/// SIGTERM) every robot gets zero speeds on every output before run()
/// returns.

#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "gateway/gateway_config.h"

namespace mact::gateway {

struct GatewayServiceCounters {
  std::uint64_t steps = 0;
  std::uint64_t policies_applied = 0;
  std::uint64_t policies_refused = 0;
  std::uint64_t chunks_published = 0;  ///< transition chunks written (transitions.publish)
  std::uint64_t chunks_dropped = 0;    ///< transition chunks dropped: held too long, or left at exit
  /// Mocap pose received -> every output written, per data-driven step, ms.
  std::vector<double> latency_ms;
};

class GatewayService {
 public:
  explicit GatewayService(const GatewayConfig& config);
  /// Runs until stop(). Throws ConfigError (bad policy file) or DdsError.
  void run();
  /// Signal-safe.
  void stop() { stop_.store(true); }
  const GatewayServiceCounters& counters() const { return counters_; }

 private:
  GatewayConfig config_;
  std::atomic<bool> stop_{false};
  GatewayServiceCounters counters_;
};

}  // namespace mact::gateway
