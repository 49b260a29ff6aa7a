#pragma once
/// The differential-drive mapping shared by the planners: a desired holonomic
/// velocity (robot frame, m/s) becomes (left, right) wheel commands in [-1, 1].
///
///   e     = atan2(u_y, u_x)                     heading error to the desired velocity
///   omega = clamp(heading_gain * e, +-omega_max)
///   v     = |u| * max(cos e, 0)                 projection of u onto the heading
///   v     = min(v, v_max - |omega| axle / 2)    turning has priority over speed
///   left  = (v - omega axle / 2) / v_max,  right = (v + omega axle / 2) / v_max
///
/// The robot never reverses: a desired velocity behind it makes it turn in
/// place first. The projection means the executed velocity is the component
/// of u along the heading, which differs from u by at most a rotation towards
/// it, so planners keep a safety margin on their radii.

#include <array>
#include <string>

#include "common/sim/types.h"
#include "common/util/yaml_fields.h"

namespace mact::common {

struct DriveConfig {
  /// Yaw rate per radian of heading error, 1/s; finite and > 0.
  double heading_gain = 4.0;
  /// Below this desired speed the robot only turns towards `fallback`, m/s;
  /// finite and >= 0 (avoids turning on the noise of a near-zero vector).
  double min_speed = 1e-4;

  /// Throws ConfigError naming `context`.field.
  void validate(const std::string& context) const;
};

/// Reads the `drive` sub-mapping of a planner's YAML (strict: unknown keys throw).
void read_drive_config(FieldReader& planner, DriveConfig& config);

/// Wheel commands for the desired robot-frame velocity `desired` (m/s).
/// `fallback` (robot frame, any length) is the direction to turn towards when
/// |desired| < config.min_speed; (0, 0) means "do not turn".
/// v_max (m/s) and axle_length (m) must be positive.
std::array<float, 2> velocity_to_wheels(Vec2 desired, Vec2 fallback, double v_max,
                                        double axle_length, const DriveConfig& config);

}  // namespace mact::common
