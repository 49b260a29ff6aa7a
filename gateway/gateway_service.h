#pragma once
/// The gateway process (DESIGN.md): GatewayCore wired to DDS and the robots.
///
/// In: poses from mact/mocap or ROS 2 rt/<prefix>/<body>/pose (best-effort
/// readers, so vrpn_mocap's best-effort writers match), mact/estop, and the
/// policy the lab chose (a pinned file; mact/promoted_policy, promoted on
/// purpose with mact_promote; or, explicitly, the live mact/policy).
/// Out, by config: mact/wheel_cmd, ROS 2 rt/<body>/cmd_vel, E-puck2 Wi-Fi.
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

/// p-th percentile (0..100) of `values` (nearest rank); 0 for none.
double percentile(std::vector<double> values, double p);

}  // namespace mact::gateway
