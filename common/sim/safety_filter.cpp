#include "common/sim/safety_filter.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/sim/wheels.h"

namespace mact::common {

namespace {

/// The interval of forward speeds [lo, hi] (always holding 0) that keeps the
/// closing distance along the unit normal (nx, ny) within `allowed` metres.
struct SpeedBounds {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();

  void add(double hx, double hy, double nx, double ny, double allowed, double dt) {
    const double u = hx * nx + hy * ny;  // closing distance per metre driven
    constexpr double kParallel = 1e-9;
    if (std::abs(u) < kParallel) return;
    const double limit = std::max(0.0, allowed) / (u * dt);
    if (u > 0.0) {
      hi = std::min(hi, limit);
    } else {
      lo = std::max(lo, limit);
    }
  }
};

}  // namespace

int filter_actions(const ScenarioConfig& config, const SafetyScene& scene, float* actions) {
  const SafetyFilterConfig& filter = config.safety_filter;
  const double dt = scene.dt;
  const double v_max = config.agents.v_max;
  const double axle = config.agents.axle_length;
  const double margin = filter.margin;
  const double gain = filter.gain;
  const double agent_min = config.danger.agent_distance + margin;
  const double wall_min = config.agents.radius + config.danger.wall_contact_margin + margin;
  const double h = scene.half_size;
  int changed = 0;
  const std::size_t n = scene.robots.size();
  for (std::size_t i = 0; i < n; ++i) {
    const SafetyRobot& me = scene.robots[i];
    if (!me.moving) continue;
    float* action = actions + 2 * i;
    const BodyTwist twist = wheels_to_twist(action_to_wheel_speeds(action, v_max), axle);
    const double hx = std::cos(me.heading);
    const double hy = std::sin(me.heading);
    SpeedBounds bounds;
    // A disc centred at (x, y) that must stay more than d_min from my centre,
    // `share` of the gap mine to close.
    const auto keep_from = [&](double x, double y, double d_min, double share) {
      const double dx = x - me.x;
      const double dy = y - me.y;
      const double d = std::hypot(dx, dy);
      if (d <= 0.0) return;  // coincident centres: no direction to keep
      bounds.add(hx, hy, dx / d, dy / d, share * gain * (d - d_min), dt);
    };
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i) continue;
      const SafetyRobot& other = scene.robots[j];
      keep_from(other.x, other.y, agent_min, other.moving ? 0.5 : 1.0);
    }
    for (const Obstacle& o : scene.obstacles) {
      keep_from(o.x, o.y, config.danger.obstacle_danger_distance(o.radius) + margin, 1.0);
    }
    bounds.add(hx, hy, 1.0, 0.0, gain * ((h - me.x) - wall_min), dt);
    bounds.add(hx, hy, -1.0, 0.0, gain * ((me.x + h) - wall_min), dt);
    bounds.add(hx, hy, 0.0, 1.0, gain * ((h - me.y) - wall_min), dt);
    bounds.add(hx, hy, 0.0, -1.0, gain * ((me.y + h) - wall_min), dt);

    const double v = std::clamp(twist.v, bounds.lo, bounds.hi);
    if (v == twist.v) continue;
    // |v| shrank towards 0 with omega kept, so both wheels stay within v_max.
    const WheelSpeeds wheels = twist_to_wheels({v, twist.omega}, axle);
    action[0] = wheel_speed_to_action(wheels.left, v_max);
    action[1] = wheel_speed_to_action(wheels.right, v_max);
    ++changed;
  }
  return changed;
}

}  // namespace mact::common
