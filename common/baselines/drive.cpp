#include "common/baselines/drive.h"

#include <algorithm>
#include <cmath>

#include "common/check.h"
#include "common/util/config_error.h"

namespace mact::common {

void DriveConfig::validate(const std::string& context) const {
  require_positive(context, "heading_gain", heading_gain);
  require_non_negative(context, "min_speed", min_speed);
}

std::array<float, 2> velocity_to_wheels(Vec2 desired, Vec2 fallback, double v_max,
                                        double axle_length, const DriveConfig& config) {
  MACT_CHECK(v_max > 0.0 && axle_length > 0.0) << "v_max " << v_max << " axle " << axle_length;
  const double speed = std::hypot(desired.x, desired.y);
  double error = 0.0;
  double v = 0.0;
  if (speed >= config.min_speed && speed > 0.0) {
    error = std::atan2(desired.y, desired.x);
    v = speed * std::max(std::cos(error), 0.0);
  } else if (fallback.x != 0.0 || fallback.y != 0.0) {
    error = std::atan2(fallback.y, fallback.x);
  }
  const double omega_max = 2.0 * v_max / axle_length;
  const double omega = std::clamp(config.heading_gain * error, -omega_max, omega_max);
  const double half_turn = omega * axle_length / 2.0;
  v = std::clamp(v, 0.0, std::max(0.0, v_max - std::abs(half_turn)));
  const double left = std::clamp((v - half_turn) / v_max, -1.0, 1.0);
  const double right = std::clamp((v + half_turn) / v_max, -1.0, 1.0);
  return {static_cast<float>(left), static_cast<float>(right)};
}

void read_drive_config(FieldReader& planner, DriveConfig& config) {
  FieldReader drive = planner.child("drive");
  drive.read("heading_gain", config.heading_gain);
  drive.read("min_speed", config.min_speed);
  drive.finish();
}

}  // namespace mact::common
