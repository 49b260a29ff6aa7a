#pragma once
/// The actor process (DESIGN.md): a Rollout of several training arenas, SAC
/// exploration with the newest policy from mact/policy, chunks on
/// mact/transitions, results on mact/episodes, stats on mact/actor_stats.
/// It starts stepping when the learner's first policy has arrived (the
/// learner publishes its initial network at once; chunks written before
/// would reach no one), acts uniformly at random through its warm-up, then
/// samples the newest policy.
///
/// A new policy is installed between steps, never during one; one with
/// another observation-spec hash (or a malformed one) is refused, counted and
/// logged, and the running one stays. If the learner goes away the actor
/// keeps acting with the last policy. When the learner cannot take more
/// (its rate limiter, or a full reliable history) writes block and the actor
/// waits: chunks are never dropped.

#include <atomic>
#include <cstdint>
#include <string>

#include "common/dds/service_config.h"
#include "common/replay/incarnation.h"
#include "common/rollout/rollout.h"
#include "common/sim/scenario_config.h"

namespace mact::actor {

struct ActorServiceConfig {
  std::string scenario_path = "deploy/configs/scenario_10.yaml";
  common::ScenarioConfig scenario;  ///< training scenario (arrival mode applied)
  common::RolloutConfig rollout;            ///< actor_id, incarnation and seed set by the caller
  std::uint64_t base_seed = 1;      ///< the run seed; rollout.seed derives from it, the id and incarnation
  /// Random actions for the training's first env steps, >= 0: as in the
  /// in-process trainer, over `num_arenas` arenas in all, so an actor of
  /// rollout.num_arenas arenas takes its share (warmup_steps()).
  std::int64_t warmup_env_steps = 2000;
  /// The training's arenas (num_arenas as the config gives it, before
  /// --arenas): what warmup_env_steps is spread over, >= 1.
  int num_arenas = 4;
  common::dds::ServiceConfig service;
  /// Stop after this many env steps (0: run until stopped); for tests and benchmarks.
  std::int64_t max_env_steps = 0;
  /// Benchmark mode: after one chunk per agent, resend those chunks (as later
  /// steps) as fast as the learner takes them, without stepping the arenas.
  bool synthetic = false;

  void validate() const;
  /// This actor's random warm-up: warmup_env_steps x rollout.num_arenas /
  /// num_arenas, rounded (2 of 4 arenas: 1,000 of 2,000), so that actors
  /// that together step the training's arenas take one process's warm-up.
  std::int64_t warmup_steps() const;
};

/// Reads the actor's keys of a training config (scenario, train_arrival_mode,
/// seed, num_arenas, warmup_env_steps, service); other processes' keys are
/// allowed, unknown keys throw ConfigError naming them.
ActorServiceConfig load_actor_config(const std::string& path);

/// A unique incarnation from the wall clock (common/replay/incarnation.h).
using common::clock_incarnation;

struct ActorCounters {
  std::int64_t env_steps = 0;
  std::uint64_t chunks_published = 0;
  std::uint64_t transitions_published = 0;
  std::uint64_t episodes = 0;
  std::uint64_t episodes_succeeded = 0;
  std::uint64_t policies_applied = 0;
  std::uint64_t policies_refused = 0;
  std::uint64_t policy_version = 0;
  double throttled_seconds = 0.0;  ///< waited for the learner: its pause, a full queue, or the pace
  double paced_seconds = 0.0;      ///< of which waiting for a policy version (service.env_steps_per_policy)
};

class ActorService {
 public:
  explicit ActorService(const ActorServiceConfig& config);
  ~ActorService();
  /// Runs until stop() or max_env_steps. Throws DdsError/ConfigError when DDS
  /// cannot be set up.
  void run();
  /// Signal-safe.
  void stop() { stop_.store(true); }
  const ActorCounters& counters() const { return counters_; }

 private:
  ActorServiceConfig config_;
  std::atomic<bool> stop_{false};
  ActorCounters counters_;
};

}  // namespace mact::actor
