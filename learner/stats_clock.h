#pragma once
/// When the learner writes a mact/learner_stats sample (docs/CLUSTER.md, "The
/// `service:` block"): a periodic one every `stats_period` seconds, which
/// starts a new window for the rates and the policy lag; between them, every
/// `update_count_period` seconds (0: never), an extra one with the current
/// counts and the last window's rates. The discriminator steps once per
/// `discriminator_every` of the update counts it reads there, so with only
/// the periodic samples it learns of a second's updates at once and takes
/// their ~200 steps in a burst (docs/RESULTS.md section 32); the extra
/// samples clock it as one process's discriminator is clocked, and the
/// monitor's rates stay per `stats_period`. Plain C++; the caller passes the clock.

#include <chrono>

namespace mact::learner {

class StatsClock {
 public:
  using Clock = std::chrono::steady_clock;
  enum class Due { kNone, kPeriodic, kCount };

  /// stats_period > 0, update_count_period >= 0 (ServiceConfig::validate).
  StatsClock(double stats_period, double update_count_period, Clock::time_point start)
      : stats_period_(stats_period), count_period_(update_count_period), last_stats_(start), last_any_(start) {}

  /// The sample due at `now`, and marks it written.
  Due next(Clock::time_point now) {
    if (seconds(now - last_stats_) >= stats_period_) {
      close_window(now);
      return Due::kPeriodic;
    }
    if (count_period_ > 0.0 && seconds(now - last_any_) >= count_period_) {
      last_any_ = now;
      return Due::kCount;
    }
    return Due::kNone;
  }

  /// A periodic sample at `now` whatever the period (the learner's last one).
  void close_window(Clock::time_point now) {
    window_seconds_ = seconds(now - last_stats_);
    last_stats_ = now;
    last_any_ = now;
  }

  /// The length of the window the last periodic sample closed (its rates'
  /// denominator); 0 before the first.
  double window_seconds() const { return window_seconds_; }

 private:
  static double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

  double stats_period_;
  double count_period_;
  Clock::time_point last_stats_;
  Clock::time_point last_any_;
  double window_seconds_ = 0.0;
};

}  // namespace mact::learner
