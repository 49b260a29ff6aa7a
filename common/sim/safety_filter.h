#pragma once
/// The safety filter: a deterministic last check on every robot's action
/// before it is executed, so that no action of a policy can drive a robot into
/// a danger state (scenario key `safety_filter`, off by default; the gateway
/// can run the same filter on real robots).
///
/// Per robot and step, the action (left, right) is turned into a forward speed
/// v and a yaw rate omega; omega is kept (turning in place moves no part of a
/// disc closer to anything) and v is clamped, towards 0, so that over the step
/// the centre closes on each other agent, cylinder and wall by at most
///   share * gain * max(0, d - d_min),
/// d the centre distance now, d_min the danger distance (danger.agent_distance,
/// danger.obstacle_danger_distance(r), the robot's radius +
/// danger.wall_contact_margin) plus `margin`. The share is 1/2 towards another
/// moving agent (it is filtered too, so the two together close at most gain *
/// the gap) and 1 otherwise. The bound uses the exact inequality |w| >= w.n
/// for a unit n: the distance after a straight step of length s along the
/// heading h is at least d - s (h.n), so the linear bound never lets a robot in,
/// whatever the other robot does within its own share. A robot already inside
/// d_min may move away or sideways, never closer. 0 is always allowed, so a
/// filtered action always exists.
///
///   SafetyScene scene{robots, obstacles, half_size, dt};
///   const int changed = filter_actions(config, scene, actions);  // num_robots x 2, in place

#include <span>

#include "common/sim/scenario_config.h"
#include "common/sim/types.h"

namespace mact::common {

/// One robot as the filter sees it: its centre and heading, and whether it
/// moves this step (an arrived robot in stop mode is a static obstacle: the
/// other robots take the whole gap to it, not half).
struct SafetyRobot {
  double x = 0.0;
  double y = 0.0;
  double heading = 0.0;
  bool moving = true;
};

struct SafetyScene {
  std::span<const SafetyRobot> robots;
  std::span<const Obstacle> obstacles;
  /// Walls at x, y = +-half_size, metres.
  double half_size = 1.0;
  /// Seconds the filtered actions hold (the simulator's episode.dt; the
  /// gateway's control period), > 0.
  double dt = 0.032;
};

/// Filters the actions of the moving robots in place (`actions`: robots x 2,
/// row-major (left, right) in [-1, 1]; entries of robots that do not move are
/// left alone). Returns how many robots' actions it changed. Uses
/// config.safety_filter (margin, gain; `enabled` is the caller's switch),
/// config.danger and config.agents (radius, v_max, axle_length).
int filter_actions(const ScenarioConfig& config, const SafetyScene& scene, float* actions);

}  // namespace mact::common
