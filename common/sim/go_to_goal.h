#pragma once
/// A simple go-to-goal controller for differential-drive robots: turn towards
/// the goal, drive forward when roughly aligned, slow down near it. Ignores
/// other agents and obstacles (a reference, not a baseline).

#include <array>

#include "common/sim/types.h"

namespace mact::common {

struct GoToGoalParams {
  /// Drive forward only when |bearing error| is below this, radians.
  double align_angle = 0.5;
  /// Turning gain: normalised turn command per radian of bearing error.
  double turn_gain = 1.5;
  /// Start slowing down this close to the goal, metres.
  double slow_radius = 0.1;
  /// Smallest forward command while slowing down, in [0, 1].
  double min_speed = 0.15;
};

/// (left, right) wheel commands in [-1, 1] that drive `self` towards `goal`.
std::array<float, 2> go_to_goal(const AgentKinematics& self, Vec2 goal,
                                const GoToGoalParams& params = {});

}  // namespace mact::common
