#pragma once
/// Keeps the learner's updates per insert (the service inserts env steps:
/// EnvStepCounter) inside a band, with Reverb's SampleToInsertRatio semantics (reverb/rate_limiter.h): with
/// spi = samples_per_insert and diff = inserts * spi - samples,
///   inserts pass while the buffer is below min_size_to_sample, and while
///     diff <= spi * min_size_to_sample + error_buffer;
///   updates (samples) wait until the buffer holds min_size_to_sample and
///     while diff - 1 < spi * min_size_to_sample - error_buffer.
/// So fast actors cannot make the learner fall behind the ratio by more than
/// error_buffer updates (their inserts wait: the learner stops taking chunks,
/// DDS's reliable history fills and the actors' writes block - nothing is
/// dropped), and slow actors cannot make it overfit (its updates wait).
/// Plain counters; one thread.

#include <cstdint>

namespace mact::learner {

struct RateLimiterConfig {
  double samples_per_insert = 0.1;         ///< updates per insert, > 0
  std::int64_t min_size_to_sample = 5000;  ///< inserts before the first update, >= 1
  double error_buffer = 1000.0;            ///< tolerated drift in updates, >= 1

  /// Throws common::ConfigError naming the field.
  void validate() const;
};

class RateLimiter {
 public:
  explicit RateLimiter(const RateLimiterConfig& config);

  /// Another chunk may be taken now (its size is not known before: one chunk
  /// may overshoot the band by its own size).
  bool can_insert() const;
  /// Another update may run now.
  bool can_update() const;
  void inserted(std::int64_t inserts) { inserts_ += inserts; }
  void updated(std::int64_t updates = 1) { samples_ += updates; }

  /// Restores the counters of a resumed learner.
  void restore(std::int64_t inserts, std::int64_t samples) {
    inserts_ = inserts;
    samples_ = samples;
  }
  std::int64_t inserts() const { return inserts_; }
  std::int64_t samples() const { return samples_; }
  /// samples / inserts (0 before any insert).
  double ratio() const;
  const RateLimiterConfig& config() const { return config_; }

 private:
  double diff() const;

  RateLimiterConfig config_;
  std::int64_t inserts_ = 0;
  std::int64_t samples_ = 0;
};

}  // namespace mact::learner
