#pragma once
/// Angle wrapping shared by the gateway's pose handling (mocap frames, the
/// velocity estimator).

#include <cmath>
#include <numbers>

namespace mact::gateway {

/// `angle` (radians, finite) wrapped to (-pi, pi].
inline double wrap_angle(double angle) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  double wrapped = std::remainder(angle, kTwoPi);  // [-pi, pi]
  if (wrapped <= -std::numbers::pi) wrapped += kTwoPi;
  return wrapped;
}

}  // namespace mact::gateway
