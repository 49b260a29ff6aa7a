#include "learner/rate_limiter.h"

#include "common/util/config_error.h"

namespace mact::learner {

void RateLimiterConfig::validate() const {
  const std::string c = "rate_limiter";
  common::require_positive(c, "samples_per_insert", samples_per_insert);
  common::require(min_size_to_sample >= 1, c, "min_size_to_sample", static_cast<double>(min_size_to_sample),
                  ">= 1");
  common::require(error_buffer >= 1.0, c, "error_buffer", error_buffer, ">= 1");
}

RateLimiter::RateLimiter(const RateLimiterConfig& config) : config_(config) { config_.validate(); }

double RateLimiter::diff() const {
  return static_cast<double>(inserts_) * config_.samples_per_insert - static_cast<double>(samples_);
}

bool RateLimiter::can_insert() const {
  if (inserts_ < config_.min_size_to_sample) return true;
  const double offset = config_.samples_per_insert * static_cast<double>(config_.min_size_to_sample);
  return diff() <= offset + config_.error_buffer;
}

bool RateLimiter::can_update() const {
  if (inserts_ < config_.min_size_to_sample) return false;
  const double offset = config_.samples_per_insert * static_cast<double>(config_.min_size_to_sample);
  return diff() - 1.0 >= offset - config_.error_buffer;
}

double RateLimiter::ratio() const {
  return inserts_ == 0 ? 0.0 : static_cast<double>(samples_) / static_cast<double>(inserts_);
}

}  // namespace mact::learner
