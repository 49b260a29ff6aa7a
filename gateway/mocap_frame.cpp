#include "gateway/mocap_frame.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "common/util/config_error.h"
#include "gateway/angle.h"

namespace mact::gateway {

void MocapFrameTransform::validate(const std::string& context) const {
  common::require(std::isfinite(offset_x), context, "offset_x", offset_x, "finite");
  common::require(std::isfinite(offset_y), context, "offset_y", offset_y, "finite");
  common::require(std::isfinite(rotation), context, "rotation", rotation, "finite");
  common::require_positive(context, "scale", scale);
}

std::optional<double> yaw_from_quaternion(double qx, double qy, double qz, double qw) {
  // Scale by the largest component first: no overflow in the squares, and
  // both atan2 arguments below scale with |q|^2, so this is the normalisation.
  const double largest = std::max({std::abs(qx), std::abs(qy), std::abs(qz), std::abs(qw)});
  if (!std::isfinite(largest) || largest == 0.0) return std::nullopt;
  const double x = qx / largest, y = qy / largest, z = qz / largest, w = qw / largest;
  const double norm2 = x * x + y * y + z * z + w * w;
  // The body +x axis in the world is (R00, R10, R20) / norm2; its heading on
  // the ground plane is the yaw of the ZYX (yaw-pitch-roll) decomposition.
  const double r00 = w * w + x * x - y * y - z * z;
  const double r10 = 2.0 * (x * y + w * z);
  constexpr double kVertical = 1e-9;  // |horizontal part of +x| below this: no heading
  if (std::hypot(r00, r10) < kVertical * norm2) return std::nullopt;
  return wrap_angle(std::atan2(r10, r00));
}

std::array<double, 4> quaternion_from_yaw(double yaw) {
  return {0.0, 0.0, std::sin(0.5 * yaw), std::cos(0.5 * yaw)};
}

common::Vec2 to_arena(const MocapFrameTransform& t, double x, double y) {
  const double c = std::cos(t.rotation), s = std::sin(t.rotation);
  const double sx = t.scale * x, sy = t.scale * y;
  return {c * sx - s * sy + t.offset_x, s * sx + c * sy + t.offset_y};
}

double yaw_to_arena(const MocapFrameTransform& t, double yaw) {
  return wrap_angle(yaw + t.rotation);
}

void read_mocap_frame(common::FieldReader& reader, MocapFrameTransform& out) {
  const std::string& context = reader.context();
  if (reader.has("offset")) {
    const YAML::Node node = reader.raw("offset");
    if (!node.IsSequence() || node.size() != 2) {
      throw common::ConfigError(context + ".offset: expected [x, y] in metres");
    }
    std::vector<double> offset;
    reader.read("offset", offset);
    common::require(std::isfinite(offset[0]), context, "offset[0]", offset[0], "finite");
    common::require(std::isfinite(offset[1]), context, "offset[1]", offset[1], "finite");
    out.offset_x = offset[0];
    out.offset_y = offset[1];
  }
  if (reader.has("rotation_deg")) {
    double degrees = 0.0;
    reader.read("rotation_deg", degrees);
    common::require(std::isfinite(degrees), context, "rotation_deg", degrees, "finite");
    out.rotation = degrees * std::numbers::pi / 180.0;
  }
  reader.read("scale", out.scale);
  reader.finish();
  out.validate(context);
}

}  // namespace mact::gateway
