#pragma once
/// Motion-capture frame to arena frame, and the yaw of a ROS 2 orientation
/// quaternion. The mocap system's origin, axes and units rarely match the
/// arena's (centre at the origin, +x and +y along the walls, metres): a
/// `frame:` section of the gateway config says how they differ,
///
///   frame:
///     offset: [0.012, -0.004]   # metres, added after rotating
///     rotation_deg: 90          # mocap +x seen in the arena, degrees CCW
///     scale: 0.001              # mocap millimetres to metres
///
/// and every pose goes through
///
///   arena = R(rotation) * (scale * p_mocap) + offset,   yaw_arena = yaw_mocap + rotation.
///
/// Only the plane is mapped: mocap z must be the arena's up axis (a mocap
/// system with y up needs its own driver settings, not this transform).
///
///   const std::optional<double> yaw = yaw_from_quaternion(q.x, q.y, q.z, q.w);
///   const common::Vec2 p = to_arena(frame, pose.x, pose.y);
///   const double heading = yaw_to_arena(frame, *yaw);

#include <array>
#include <optional>
#include <string>

#include "common/sim/types.h"
#include "common/util/yaml_fields.h"

namespace mact::gateway {

/// arena = rotation(R) * (scale * p_mocap) + offset; yaw_arena = yaw_mocap + rotation.
struct MocapFrameTransform {
  double offset_x = 0.0;  ///< metres, finite
  double offset_y = 0.0;  ///< metres, finite
  double rotation = 0.0;  ///< radians, finite (any value; 2 pi is a full turn)
  double scale = 1.0;     ///< mocap units to metres, > 0 (e.g. 0.001 for millimetres)

  /// Throws ConfigError naming `context`.field.
  void validate(const std::string& context) const;
};

/// Yaw (rotation about +z, radians in (-pi, pi]) of a quaternion (x, y, z, w)
/// as ROS 2 gives it: the heading of the body's +x axis projected on the
/// ground plane, so a small roll or pitch (a robot on a bump, a marker set a
/// little off) does not change it. Normalises a non-unit quaternion; nullopt
/// for a zero or non-finite one, or one whose +x axis points straight up or
/// down (no heading).
std::optional<double> yaw_from_quaternion(double qx, double qy, double qz, double qw);

/// The quaternion (x, y, z, w) of a pure yaw, radians (for emulators and tests).
std::array<double, 4> quaternion_from_yaw(double yaw);

/// A mocap position (mocap units) in the arena frame, metres.
common::Vec2 to_arena(const MocapFrameTransform& t, double x, double y);

/// A mocap yaw (radians) in the arena frame, wrapped to (-pi, pi].
double yaw_to_arena(const MocapFrameTransform& t, double yaw);

/// Reads the `frame:` mapping {offset: [x, y], rotation_deg: d, scale: s}
/// strictly: `reader` is that mapping's reader (e.g. root.child("frame")).
/// Missing keys keep `out`'s values; unknown keys, an offset that is not two
/// numbers and invalid values throw ConfigError naming the field. Calls
/// reader.finish() and out.validate(reader.context()).
void read_mocap_frame(common::FieldReader& reader, MocapFrameTransform& out);

}  // namespace mact::gateway
