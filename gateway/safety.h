#pragma once
/// The gateway's safety layer: per robot and per control step, the wheel
/// speeds that actually go out. Neither the E-puck2 firmware nor its ROS 2
/// driver stops the wheels when commands stop arriving, so every reason to
/// stop is decided here, and a stop is sent as explicit zeros.
///
/// Rules, in this order:
///   - any stop reason (no pose yet, a pose older than stale_pose_timeout,
///     an e-stop, the geofence, arrival, no policy, shutdown, a non-finite
///     command): both wheels exactly 0 at once, no ramp;
///   - otherwise each wheel is clamped to +-max_wheel_speed, and a non-zero
///     command is ramped from the previous OUTPUT by at most
///     max_wheel_acceleration * dt per wheel (so after a stop the robot ramps
///     up again from 0); an all-zero command is sent at once.
/// The geofence and arrival stops are latched: they stay until
/// clear_latches() (an operator action), even if the robot is carried back.
///
///   SafetyLayer safety(config.safety, num_robots);
///   EStopLatch estop;                          // fed from mact/estop samples
///   SafetyInput in;  in.now = now;  in.pose_time = estimator.last_time();  ...
///   in.estop = estop.active();
///   const SafetyOutput out = safety.filter(robot, in, now - previous_command_time);
///   if (out.reasons) log(describe_stop_reasons(out.reasons));

#include <cstdint>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "common/sim/types.h"
#include "common/sim/wheels.h"

namespace mact::gateway {

/// Why a robot's wheels were set to zero; a bit set (several may hold).
enum StopReason : std::uint8_t {
  kStopNone = 0,
  kStopNoPose = 1,        ///< no pose of this robot yet
  kStopStalePose = 2,     ///< newest pose older than stale_pose_timeout
  kStopEStop = 4,         ///< an e-stop source is active
  kStopGeofence = 8,      ///< left the geofence (latched)
  kStopArrived = 16,      ///< reached its goal (latched)
  kStopNoPolicy = 32,     ///< no (matching) policy to drive it
  kStopShutdown = 64,     ///< the gateway is stopping
  kStopBadCommand = 128,  ///< the desired speeds were not finite
};

/// "stale pose, e-stop" (in bit order, ", "-separated); "" for none.
std::string describe_stop_reasons(std::uint8_t reasons);

struct SafetyConfig {
  /// Seconds since the newest pose beyond which the robot stops, > 0.
  double stale_pose_timeout = 0.15;
  /// m/s, clamp on each wheel, > 0 (v_max = 0.14 m/s).
  double max_wheel_speed = 0.14;
  /// m/s^2 per wheel on policy commands (stops are immediate), > 0:
  /// 2 m/s^2 is 0.064 m/s per 0.032 s control step.
  double max_wheel_acceleration = 2.0;
  /// The acceleration clamp counts a longer dt (a stalled loop) as this many
  /// seconds, > 0, so a late step cannot jump from full ahead to full astern.
  double max_acceleration_dt = 0.1;
  /// Metres, > 0: |x| or |y| beyond it stops the robot (latched). Walls are
  /// at 1 m, a robot's radius is 0.04 m.
  double geofence_half_size = 0.97;
  /// Metres, >= 0: closer than this to its goal the robot stops and stays
  /// stopped (latched; the scenario's arrival radius). 0: never.
  double arrival_radius = 0.03;

  /// Throws ConfigError naming `context`.field.
  void validate(const std::string& context) const;
};

/// mact/estop is keyed per source: a stop stays until the SAME source
/// releases it.
class EStopLatch {
 public:
  /// active: set that source's stop; else release it (a release by a source
  /// that holds no stop changes nothing).
  void apply(const std::string& source, bool active);
  /// True while any source holds a stop.
  bool active() const { return !sources_.empty(); }
  /// The sources holding a stop, sorted.
  std::vector<std::string> active_sources() const;

 private:
  std::set<std::string> sources_;
};

/// One robot at one control step.
struct SafetyInput {
  double now = 0.0;  ///< seconds, same clock as pose_time
  /// Stamp of this robot's newest pose, seconds; -infinity (or any
  /// non-finite value): no pose yet.
  double pose_time = -std::numeric_limits<double>::infinity();
  common::Vec2 position;        ///< arena frame, metres
  common::Vec2 goal;            ///< arena frame, metres
  common::WheelSpeeds desired;  ///< from the policy, m/s
  bool have_policy = true;
  bool estop = false;
  bool shutdown = false;
};

struct SafetyOutput {
  common::WheelSpeeds speeds;          ///< m/s, what to send
  std::uint8_t reasons = kStopNone;    ///< StopReason bits; non-zero: speeds are 0
};

class SafetyLayer {
 public:
  /// Validates `config` (context "safety"); num_robots >= 0.
  SafetyLayer(const SafetyConfig& config, int num_robots);

  /// The speeds for `robot` (in [0, num_robots)) now. dt: seconds since this
  /// robot's previous command (for the acceleration clamp; non-finite or
  /// negative counts as 0, more than max_acceleration_dt as that).
  SafetyOutput filter(int robot, const SafetyInput& input, double dt);

  /// Latched arrival / geofence stop of `robot`.
  bool arrived(int robot) const;
  bool fenced(int robot) const;
  /// Operator action: forget the arrival and geofence latches of one robot
  /// (the next filter() latches again if it is still outside or at its goal).
  void clear_latches(int robot);
  int num_robots() const { return static_cast<int>(robots_.size()); }

  /// Commands with a non-finite speed seen for `robot` since construction.
  std::uint64_t bad_commands(int robot) const;
  /// The speeds last returned for `robot` (0, 0 before the first filter()).
  common::WheelSpeeds last_output(int robot) const;
  const SafetyConfig& config() const { return config_; }

 private:
  struct RobotState {
    common::WheelSpeeds output;
    bool arrived = false;
    bool fenced = false;
    std::uint64_t bad_commands = 0;
  };
  RobotState& state(int robot);
  const RobotState& state(int robot) const;

  SafetyConfig config_;
  std::vector<RobotState> robots_;
};

}  // namespace mact::gateway
