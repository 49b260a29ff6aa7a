#pragma once
/// An actor's pace, set by the learner's policy versions
/// (service.env_steps_per_policy; docs/CLUSTER.md, "Flow control").
///
/// Free-running actors step several times faster than the learner trains;
/// the learner's pause (its staging mark) reaches them only between two of
/// its updates, so they overshoot it in bursts: with 1-step chunks of two
/// 2-arena actors, staging held ~300 chunks whatever the mark (64 or 4) and a
/// step reached the buffer ~45 updates after it was acted (docs/RESULTS.md
/// section 30). Pacing clocks the actor by the learner instead: each new
/// policy version it applies gives it `env_steps_per_policy` env steps
/// (steps of one arena) of credit, and a step of all its arenas costs one
/// per arena. With `policy_every` K updates, A actors and one update per env
/// step, K / A keeps pace with the learner; a little more leaves the pause
/// to hold the rest. A fraction carries over (5 per version with 2 arenas:
/// 2 steps, then 3), but never more than one version's worth plus a step,
/// so an actor that waited does not burst.
///
/// The learner publishes no version while it cannot update (it is waiting
/// for its first transitions, or it is gone): when no new version came for
/// `stall` the actor steps on, as it would unpaced, until the next one.
/// Plain C++, no DDS; the caller passes the clock.

#include <algorithm>
#include <chrono>

namespace mact::actor {

class StepPacer {
 public:
  using Clock = std::chrono::steady_clock;

  /// env_steps_per_policy 0: no pacing (may_step is always true); stall:
  /// service.pace_stall.
  StepPacer(double env_steps_per_policy, int arenas, std::chrono::nanoseconds stall)
      : per_version_(env_steps_per_policy), cost_(static_cast<double>(arenas)), stall_(stall) {}

  bool enabled() const { return per_version_ > 0.0; }

  /// A newer policy version was applied at `now`.
  void on_policy(Clock::time_point now) {
    last_version_ = now;
    have_version_ = true;
    credit_ = std::min(credit_ + per_version_, per_version_ + cost_);
  }

  /// Whether a step of all arenas may be taken at `now`.
  bool may_step(Clock::time_point now) const {
    if (!enabled() || !have_version_) return true;
    return credit_ >= cost_ - 1e-9 || now - last_version_ >= stall_;
  }

  /// A step of all arenas was taken.
  void stepped() {
    if (enabled()) credit_ = std::max(0.0, credit_ - cost_);
  }

  double credit() const { return credit_; }

 private:
  double per_version_;
  double cost_;
  std::chrono::nanoseconds stall_;
  double credit_ = 0.0;
  bool have_version_ = false;
  Clock::time_point last_version_{};
};

}  // namespace mact::actor
