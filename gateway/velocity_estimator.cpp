#include "gateway/velocity_estimator.h"

#include <cmath>
#include <limits>
#include <numbers>

#include "common/util/config_error.h"
#include "gateway/angle.h"

namespace mact::gateway {

void VelocityEstimatorConfig::validate(const std::string& context) const {
  common::require_positive(context, "window", window);
  common::require(min_samples >= 2, context, "min_samples", min_samples, ">= 2");
  common::require_in_range(context, "min_span", min_span, 0.0, window);
  common::require_positive(context, "max_gap", max_gap);
  common::require(max_samples >= 2 && max_samples <= 4096, context, "max_samples", max_samples,
                  "in [2, 4096]");
  common::require(max_samples >= min_samples, context, "max_samples", max_samples,
                  ">= min_samples (" + std::to_string(min_samples) + ")");
}

VelocityEstimator::VelocityEstimator(const VelocityEstimatorConfig& config) : config_(config) {
  config_.validate("velocity_estimator");
  ring_.resize(static_cast<std::size_t>(config_.max_samples));
}

const VelocityEstimator::Sample& VelocityEstimator::at(int k) const {
  return ring_[static_cast<std::size_t>((head_ + k) % config_.max_samples)];
}

bool VelocityEstimator::add(const PoseSample& pose) {
  if (!std::isfinite(pose.t) || !std::isfinite(pose.x) || !std::isfinite(pose.y) ||
      !std::isfinite(pose.yaw)) {
    ++rejected_;
    return false;
  }
  Sample sample{pose.t, pose.x, pose.y, pose.yaw};
  if (count_ > 0) {
    const Sample& newest = at(count_ - 1);
    if (!(pose.t > newest.t)) {
      ++rejected_;
      return false;
    }
    if (pose.t - newest.t > config_.max_gap) {
      count_ = 0;
      ++restarts_;
    } else {
      sample.yaw = newest.yaw + wrap_angle(pose.yaw - last_raw_yaw_);
    }
  }
  last_raw_yaw_ = pose.yaw;

  // A robot spinning for hours would grow the unwrapped yaw without bound:
  // shift the whole window by whole turns now and then (fit unchanged).
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  if (std::abs(sample.yaw) > 64.0 * kTwoPi) {
    const double shift = kTwoPi * std::round(sample.yaw / kTwoPi);
    sample.yaw -= shift;
    for (int k = 0; k < count_; ++k) {
      ring_[static_cast<std::size_t>((head_ + k) % config_.max_samples)].yaw -= shift;
    }
  }

  if (count_ == config_.max_samples) {
    head_ = (head_ + 1) % config_.max_samples;
    --count_;
  }
  ring_[static_cast<std::size_t>((head_ + count_) % config_.max_samples)] = sample;
  ++count_;
  while (count_ > 1 && at(0).t < pose.t - config_.window) {
    head_ = (head_ + 1) % config_.max_samples;
    --count_;
  }
  return true;
}

std::optional<common::AgentKinematics> VelocityEstimator::estimate() const {
  if (count_ == 0) return std::nullopt;
  const Sample& newest = at(count_ - 1);
  common::AgentKinematics k;
  k.x = newest.x;
  k.y = newest.y;
  k.heading = wrap_angle(newest.yaw);
  if (count_ < config_.min_samples || newest.t - at(0).t < config_.min_span) return k;

  // Least-squares line per coordinate in tau = t - t_newest, values relative
  // to the newest sample (small numbers, no cancellation); evaluated at tau = 0.
  const double n = count_;
  double mean_tau = 0.0, mean_x = 0.0, mean_y = 0.0, mean_yaw = 0.0;
  for (int i = 0; i < count_; ++i) {
    const Sample& s = at(i);
    mean_tau += s.t - newest.t;
    mean_x += s.x - newest.x;
    mean_y += s.y - newest.y;
    mean_yaw += s.yaw - newest.yaw;
  }
  mean_tau /= n;
  mean_x /= n;
  mean_y /= n;
  mean_yaw /= n;
  double s_tt = 0.0, s_tx = 0.0, s_ty = 0.0, s_tyaw = 0.0;
  for (int i = 0; i < count_; ++i) {
    const Sample& s = at(i);
    const double dt = s.t - newest.t - mean_tau;
    s_tt += dt * dt;
    s_tx += dt * (s.x - newest.x - mean_x);
    s_ty += dt * (s.y - newest.y - mean_y);
    s_tyaw += dt * (s.yaw - newest.yaw - mean_yaw);
  }
  // s_tt > 0: at least two samples with strictly increasing stamps.
  k.vx = s_tx / s_tt;
  k.vy = s_ty / s_tt;
  k.omega = s_tyaw / s_tt;
  k.x = newest.x + mean_x - k.vx * mean_tau;
  k.y = newest.y + mean_y - k.vy * mean_tau;
  k.heading = wrap_angle(newest.yaw + mean_yaw - k.omega * mean_tau);
  k.v = k.vx * std::cos(k.heading) + k.vy * std::sin(k.heading);
  return k;
}

double VelocityEstimator::last_time() const {
  return count_ > 0 ? at(count_ - 1).t : -std::numeric_limits<double>::infinity();
}

void VelocityEstimator::reset() {
  head_ = 0;
  count_ = 0;
}

}  // namespace mact::gateway
