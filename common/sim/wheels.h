#pragma once
/// The one mapping between a policy's action and the E-puck2's wheels, shared
/// by the simulator (Arena::set_actions), the gateway (policy action -> wheel
/// command) and the lab emulator (wheel command -> simulated robot):
///
///   action (left, right) in [-1, 1]  --x v_max-->  wheel surface speeds (m/s)
///   v = (left + right) / 2,  omega = (right - left) / axle_length
///
/// Actions outside [-1, 1] are clamped; a non-finite action entry gives 0
/// (the simulator refuses those before calling this).

#include <algorithm>
#include <cmath>

namespace mact::common {

/// Wheel surface speeds, metres per second, forward positive.
struct WheelSpeeds {
  double left = 0.0;
  double right = 0.0;

  bool operator==(const WheelSpeeds&) const = default;
};

/// Body velocity of a differential-drive robot: forward speed (m/s) and yaw
/// rate (rad/s, counter-clockwise positive).
struct BodyTwist {
  double v = 0.0;
  double omega = 0.0;
};

/// One action entry (wheel speed / v_max) to a wheel surface speed, m/s.
inline double action_to_wheel_speed(float action, double v_max) {
  if (!std::isfinite(action)) return 0.0;
  return std::clamp(static_cast<double>(action), -1.0, 1.0) * v_max;
}

/// `action` points at (left, right).
inline WheelSpeeds action_to_wheel_speeds(const float* action, double v_max) {
  return {action_to_wheel_speed(action[0], v_max), action_to_wheel_speed(action[1], v_max)};
}

/// The inverse for |speed| <= v_max (v_max > 0): wheel speed / v_max, clamped to [-1, 1].
inline float wheel_speed_to_action(double speed, double v_max) {
  if (!std::isfinite(speed)) return 0.0f;
  return static_cast<float>(std::clamp(speed / v_max, -1.0, 1.0));
}

inline BodyTwist wheels_to_twist(const WheelSpeeds& wheels, double axle_length) {
  return {0.5 * (wheels.left + wheels.right), (wheels.right - wheels.left) / axle_length};
}

/// The wheel speeds that drive `twist` (ROS 2 cmd_vel: linear.x, angular.z).
inline WheelSpeeds twist_to_wheels(const BodyTwist& twist, double axle_length) {
  const double half = 0.5 * twist.omega * axle_length;
  return {twist.v - half, twist.v + half};
}

}  // namespace mact::common
