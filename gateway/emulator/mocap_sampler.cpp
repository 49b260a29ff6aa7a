#include "gateway/emulator/mocap_sampler.h"

#include <cmath>
#include <numbers>
#include <utility>

#include "common/util/config_error.h"

namespace mact::gateway {
namespace {

// Simulated times are sums of physics steps (k / physics_rate): compare them
// with slot and release times with this slack, or k / 240 s against j / 120 s
// falls a rounding error short.
constexpr double kTimeSlack = 1e-9;

// Uniform in (0, 1] from the top 53 bits (the same on every standard library,
// unlike std::normal_distribution, so a seed means the same noise everywhere).
double uniform_open_closed(common::Rng& rng) { return (static_cast<double>(rng() >> 11) + 1.0) * 0x1.0p-53; }

}  // namespace

void MocapSimConfig::validate(const std::string& context) const {
  common::require_in_range(context, "mocap_rate", rate, 1.0, 1000.0);
  common::require_in_range(context, "noise", noise, 0.0, 0.1);
  common::require_in_range(context, "yaw_noise", yaw_noise, 0.0, 1.0);
  common::require_in_range(context, "latency", latency, 0.0, 1.0);
  common::require_in_range(context, "drop", drop, 0.0, 1.0);
}

MocapSampler::MocapSampler(const MocapSimConfig& config, std::vector<HideRule> hide, std::uint64_t seed)
    : config_(config), hide_(std::move(hide)), rng_(seed) {
  config_.validate("mocap");
}

double MocapSampler::standard_normal() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_normal_;
  }
  const double radius = std::sqrt(-2.0 * std::log(uniform_open_closed(rng_)));
  const double angle = 2.0 * std::numbers::pi * uniform_open_closed(rng_);
  spare_normal_ = radius * std::sin(angle);
  has_spare_ = true;
  return radius * std::cos(angle);
}

bool MocapSampler::capture_due(double time) const {
  return time + kTimeSlack >= static_cast<double>(next_slot_) / config_.rate;
}

bool MocapSampler::hidden(int robot, double time) const {
  for (const HideRule& rule : hide_) {
    if (rule.robot == robot && time + kTimeSlack >= rule.after) return true;
  }
  return false;
}

void MocapSampler::capture(double time, std::int64_t stamp_ns, std::span<const BodyPose> truth) {
  MocapFrame frame;
  frame.capture_time = time;
  frame.stamp_ns = stamp_ns;
  frame.poses.reserve(truth.size());
  for (const BodyPose& body : truth) {
    // Every body draws its noise and its drop whether or not it is reported,
    // so hiding one robot does not change the others' noise.
    BodyPose seen = body;
    seen.x += config_.noise * standard_normal();
    seen.y += config_.noise * standard_normal();
    seen.yaw = std::remainder(body.yaw + config_.yaw_noise * standard_normal(), 2.0 * std::numbers::pi);
    const bool dropped = uniform_open_closed(rng_) <= config_.drop;
    if (hidden(body.id, time)) {
      ++counters_.poses_hidden;
    } else if (dropped) {
      ++counters_.poses_dropped;
    } else {
      frame.poses.push_back(seen);
      ++counters_.poses;
    }
  }
  ++counters_.frames;
  queue_.push_back(std::move(frame));
  next_slot_ = static_cast<std::int64_t>(std::floor(time * config_.rate + 1e-6)) + 1;
}

std::size_t MocapSampler::release(double time, std::vector<MocapFrame>& out) {
  std::size_t released = 0;
  while (!queue_.empty() && queue_.front().capture_time + config_.latency <= time + kTimeSlack) {
    out.push_back(std::move(queue_.front()));
    queue_.pop_front();
    ++released;
  }
  return released;
}

}  // namespace mact::gateway
