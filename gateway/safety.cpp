#include "gateway/safety.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "common/check.h"
#include "common/util/config_error.h"

namespace mact::gateway {

std::string describe_stop_reasons(std::uint8_t reasons) {
  static constexpr std::array<const char*, 8> kNames = {
      "no pose", "stale pose", "e-stop", "geofence", "arrived", "no policy", "shutdown",
      "bad command"};
  std::string text;
  for (std::size_t bit = 0; bit < kNames.size(); ++bit) {
    if (!(reasons & (1u << bit))) continue;
    if (!text.empty()) text += ", ";
    text += kNames[bit];
  }
  return text;
}

void SafetyConfig::validate(const std::string& context) const {
  common::require_positive(context, "stale_pose_timeout", stale_pose_timeout);
  common::require_positive(context, "max_wheel_speed", max_wheel_speed);
  common::require_positive(context, "max_wheel_acceleration", max_wheel_acceleration);
  common::require_positive(context, "max_acceleration_dt", max_acceleration_dt);
  common::require_positive(context, "geofence_half_size", geofence_half_size);
  common::require_non_negative(context, "arrival_radius", arrival_radius);
}

void EStopLatch::apply(const std::string& source, bool active) {
  if (active) {
    sources_.insert(source);
  } else {
    sources_.erase(source);
  }
}

std::vector<std::string> EStopLatch::active_sources() const {
  return {sources_.begin(), sources_.end()};
}

SafetyLayer::SafetyLayer(const SafetyConfig& config, int num_robots) : config_(config) {
  config_.validate("safety");
  MACT_CHECK(num_robots >= 0) << "num_robots = " << num_robots;
  robots_.resize(static_cast<std::size_t>(num_robots));
}

SafetyLayer::RobotState& SafetyLayer::state(int robot) {
  MACT_CHECK(robot >= 0 && robot < num_robots()) << "robot " << robot << " of " << num_robots();
  return robots_[static_cast<std::size_t>(robot)];
}

const SafetyLayer::RobotState& SafetyLayer::state(int robot) const {
  MACT_CHECK(robot >= 0 && robot < num_robots()) << "robot " << robot << " of " << num_robots();
  return robots_[static_cast<std::size_t>(robot)];
}

SafetyOutput SafetyLayer::filter(int robot, const SafetyInput& input, double dt) {
  RobotState& s = state(robot);
  std::uint8_t reasons = kStopNone;
  if (input.shutdown) reasons |= kStopShutdown;
  if (input.estop) reasons |= kStopEStop;
  if (!input.have_policy) reasons |= kStopNoPolicy;
  if (!std::isfinite(input.pose_time)) {
    reasons |= kStopNoPose;
  } else {
    // Written so that a NaN clock counts as stale.
    if (!(input.now - input.pose_time <= config_.stale_pose_timeout)) reasons |= kStopStalePose;
    // The latches look at every pose the robot has, fresh or not; a
    // non-finite position is outside the fence.
    const double half = config_.geofence_half_size;
    if (!(std::abs(input.position.x) <= half && std::abs(input.position.y) <= half)) {
      s.fenced = true;
    }
    const double to_goal =
        std::hypot(input.position.x - input.goal.x, input.position.y - input.goal.y);
    if (to_goal < config_.arrival_radius) s.arrived = true;
  }
  if (s.fenced) reasons |= kStopGeofence;
  if (s.arrived) reasons |= kStopArrived;
  if (!std::isfinite(input.desired.left) || !std::isfinite(input.desired.right)) {
    reasons |= kStopBadCommand;
    ++s.bad_commands;
  }

  SafetyOutput out;
  out.reasons = reasons;
  if (reasons != kStopNone) {
    s.output = {};
    return out;
  }
  const double limit = config_.max_wheel_speed;
  const common::WheelSpeeds target{std::clamp(input.desired.left, -limit, limit),
                                   std::clamp(input.desired.right, -limit, limit)};
  if (target.left == 0.0 && target.right == 0.0) {
    s.output = {};
    return out;
  }
  const double ramp_dt = std::isfinite(dt) ? std::clamp(dt, 0.0, config_.max_acceleration_dt) : 0.0;
  const double step = config_.max_wheel_acceleration * ramp_dt;
  out.speeds = {s.output.left + std::clamp(target.left - s.output.left, -step, step),
                s.output.right + std::clamp(target.right - s.output.right, -step, step)};
  s.output = out.speeds;
  return out;
}

bool SafetyLayer::arrived(int robot) const { return state(robot).arrived; }

bool SafetyLayer::fenced(int robot) const { return state(robot).fenced; }

void SafetyLayer::clear_latches(int robot) {
  RobotState& s = state(robot);
  s.arrived = false;
  s.fenced = false;
}

std::uint64_t SafetyLayer::bad_commands(int robot) const { return state(robot).bad_commands; }

common::WheelSpeeds SafetyLayer::last_output(int robot) const { return state(robot).output; }

}  // namespace mact::gateway
