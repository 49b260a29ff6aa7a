#pragma once
/// Plain geometric structs shared by the simulator, the observation builder,
/// the baselines and the real-robot gateway. No Box2D here.

namespace mact::common {

/// A point or vector in the world frame, metres.
struct Vec2 {
  double x = 0.0;
  double y = 0.0;
};

/// A static cylinder seen from above: centre (metres, world frame) and radius
/// (metres, must be positive).
struct Obstacle {
  double x = 0.0;
  double y = 0.0;
  double radius = 0.1;
};

/// The state of one differential-drive robot as the policy sees it.
struct AgentKinematics {
  double x = 0.0;        ///< world position, metres
  double y = 0.0;        ///< world position, metres
  double heading = 0.0;  ///< yaw, radians, counter-clockwise from +x
  double v = 0.0;        ///< forward speed along the heading, metres per second
  double omega = 0.0;    ///< yaw rate, radians per second, counter-clockwise positive
  double vx = 0.0;       ///< world-frame velocity, metres per second
  double vy = 0.0;       ///< world-frame velocity, metres per second
};

}  // namespace mact::common
