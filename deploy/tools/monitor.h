#pragma once
/// What a training cluster looks like from the DDS domain: the newest
/// mact/learner_stats, each actor's newest mact/actor_stats (alive or silent),
/// the discriminator's newest mact/beta (its steps against those due) and the
/// training episodes from mact/episodes (a success-rate curve over env
/// steps). MonitorState is plain C++ (tested without DDS); Monitor reads the
/// topics into it. Used by mact_monitor and by mact_launch's progress line.

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace mact::launch {

/// The fields of mact/learner_stats the monitor shows.
struct LearnerView {
  std::uint64_t policy_version = 0;
  std::uint64_t updates = 0;
  float updates_per_second = 0;
  float critic_loss = 0;
  float actor_loss = 0;
  float alpha = 0;
  float beta = 0;
  float beta_age_seconds = -1;
  std::uint64_t buffer_transitions = 0;
  float policy_lag = 0;
  float updates_per_transition = 0;
  bool inserts_waiting = false;
  std::uint64_t chunks_received = 0;
  std::uint64_t dropped = 0;  ///< all reasons
  std::uint64_t gaps = 0;
  std::uint32_t incarnation = 0;
};

struct ActorView {
  std::uint32_t actor_id = 0;
  std::uint32_t incarnation = 0;
  std::uint64_t policy_version = 0;
  std::uint64_t env_steps = 0;
  float env_steps_per_second = 0;
  float policy_lag = 0;
  std::uint64_t episodes = 0;
  std::uint64_t policies_refused = 0;
  float throttled_seconds = 0;
};

/// The fields of mact/beta the monitor shows (the discriminator's side).
struct DiscriminatorView {
  std::uint64_t version = 0;
  double beta = 0;
  double energy = 0;
  double tolerance = 0;
  std::uint64_t steps = 0;      ///< discriminator steps taken
  std::uint64_t steps_due = 0;  ///< steps the learner's updates call for (0: beta fixed)

  /// Percent of the steps due that were taken (call only with steps_due > 0).
  double percent_of_due() const { return 100.0 * static_cast<double>(steps) / static_cast<double>(steps_due); }
};

struct EpisodeView {
  std::uint32_t actor_id = 0;
  std::uint64_t env_steps = 0;  ///< the actor's env steps when it ended
  bool success = false;
  std::uint32_t collisions = 0;
  float mean_return = 0;
};

class MonitorState {
 public:
  using Clock = std::chrono::steady_clock;
  /// An actor without stats for this long is shown as silent.
  explicit MonitorState(std::chrono::milliseconds silent_after = std::chrono::seconds(3))
      : silent_after_(silent_after) {}

  void on_learner(const LearnerView& view, Clock::time_point now);
  void on_actor(const ActorView& view, Clock::time_point now);
  void on_discriminator(const DiscriminatorView& view, Clock::time_point now);
  void on_episode(const EpisodeView& view);

  /// Sum of the newest env steps of every actor (all incarnations' last values).
  std::uint64_t total_env_steps() const;
  float env_steps_per_second(Clock::time_point now) const;  ///< over the live actors
  /// Success share of the last `window` training episodes (nullopt: none yet).
  std::optional<double> recent_success(std::size_t window = 50) const;
  bool actor_alive(std::uint32_t actor_id, Clock::time_point now) const;

  /// "env steps 120400 (1830/s)  updates 98211 (512/s)  success 62% (last 50)  beta 0.840  lag 3.2
  ///  discriminator 31% of its steps  actors 2/2" (the discriminator part once mact/beta was heard,
  /// with steps due)
  std::string progress_line(Clock::time_point now) const;
  /// The multi-line table: one row per actor, then the learner, then the discriminator.
  std::string table(Clock::time_point now) const;
  /// Writes "env_steps,success_rate,mean_return,episodes" rows, one per
  /// `bucket` training episodes in order of arrival (for the PNG); with fewer
  /// episodes than `bucket`, one row of all of them.
  void write_curve_csv(const std::string& path, std::size_t bucket = 20) const;

  const std::optional<LearnerView>& learner() const { return learner_; }
  std::size_t episodes() const { return episodes_.size(); }

 private:
  struct ActorEntry {
    ActorView view;
    Clock::time_point seen;
  };
  std::chrono::milliseconds silent_after_;
  std::optional<LearnerView> learner_;
  Clock::time_point learner_seen_{};
  std::optional<DiscriminatorView> discriminator_;
  Clock::time_point discriminator_seen_{};
  std::map<std::uint32_t, ActorEntry> actors_;
  std::map<std::uint64_t, std::uint64_t> steps_by_incarnation_;  // (actor << 32 | incarnation) -> env steps
  std::vector<EpisodeView> episodes_;
};

/// Reads mact/learner_stats, mact/actor_stats, mact/beta and mact/episodes of a domain
/// into a MonitorState. Call load_profiles() first. The DDS part lives in
/// monitor.cpp only.
class Monitor {
 public:
  Monitor(std::uint32_t domain, const std::string& topic_prefix);
  ~Monitor();
  /// Takes everything that arrived.
  void poll();
  MonitorState& state();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mact::launch
