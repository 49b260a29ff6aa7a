#include "common/sim/go_to_goal.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace mact::common {

std::array<float, 2> go_to_goal(const AgentKinematics& self, Vec2 goal,
                                const GoToGoalParams& params) {
  const double dx = goal.x - self.x;
  const double dy = goal.y - self.y;
  const double distance = std::hypot(dx, dy);
  const double error = std::remainder(std::atan2(dy, dx) - self.heading, 2.0 * std::numbers::pi);
  const double turn = std::clamp(params.turn_gain * error, -1.0, 1.0);
  double forward = 0.0;
  if (std::abs(error) < params.align_angle) {
    const double alignment = std::cos(error * (std::numbers::pi / 2.0) / params.align_angle);
    const double approach = std::clamp(distance / params.slow_radius, params.min_speed, 1.0);
    forward = alignment * approach;
  }
  // Keep the wheels inside [-1, 1] while preserving the turn command.
  const double scale = std::max(1.0, std::abs(forward) + std::abs(turn));
  const double left = (forward - turn) / scale;
  const double right = (forward + turn) / scale;
  return {static_cast<float>(left), static_cast<float>(right)};
}

}  // namespace mact::common
