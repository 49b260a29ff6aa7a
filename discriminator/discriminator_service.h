#pragma once
/// The discriminator process (DESIGN.md): its own continuous-transition
/// buffer fed from mact/transitions through the same reliable reader the
/// learner uses (it takes every chunk at once, so it holds the actors back
/// only if it dies: until its 3 s lease ends), the
/// DiscriminatorCore stepped once per `discriminator_every` learner updates
/// (read from mact/learner_stats, as the in-process trainer does it, at most
/// service.discriminator_steps_per_second; StepBudget), and beta published on
/// mact/beta every service.beta_period seconds (reliable, transient-local).

#include <atomic>
#include <cstdint>

#include "common/dds/service_config.h"
#include "common/energy/beta_solver.h"
#include "common/energy/energy_model.h"
#include "common/sim/scenario_config.h"

namespace mact::discriminator {

struct DiscriminatorServiceConfig {
  common::ScenarioConfig scenario;   ///< for the observation size
  common::EnergyModelConfig energy;
  common::BetaSolverConfig solver;           ///< initial_beta from mixup.initial_beta
  bool adapt_beta = true;            ///< false (or plain SAC): publish the initial beta only
  std::int64_t buffer_capacity = 1'000'000;
  std::int64_t learning_starts = 5000;  ///< transitions before the first step
  int pairs_per_step = 256;          ///< sac.batch_size
  int discriminator_every = 4;       ///< learner updates per step
  std::uint64_t seed = 1;
  common::dds::ServiceConfig service;
  double max_seconds = 0.0;          ///< stop after this long (0: until stopped); tests
  double progress_seconds = 10.0;    ///< a progress line this often (the trainer's key), > 0

  void validate() const;
};

/// Reads the discriminator's keys of a training config (scenario, seed,
/// buffer_capacity, learning_starts, discriminator_every, progress_seconds, algorithm,
/// sac.batch_size, mixup.initial_beta/adapt_beta, energy_model, beta_solver,
/// service); unknown keys throw ConfigError naming them.
DiscriminatorServiceConfig load_discriminator_config(const std::string& path);

/// The discriminator's share of the learner's updates: one step per `every`
/// updates counted from the first update count it hears of, as the in-process
/// trainer's discriminator steps once per `every` updates of its own run. A
/// stage that starts from a checkpoint (its learner already counts the earlier
/// stages' updates) or a discriminator restarted mid-run starts at zero
/// instead of catching up on updates it never saw.
class StepBudget {
 public:
  explicit StepBudget(int every) : every_(static_cast<std::uint64_t>(every)) {}
  /// A learner's update count (mact/learner_stats; the newest counts).
  void observe(std::uint64_t learner_updates);
  /// Another step is due after `steps_taken` steps.
  bool due(std::int64_t steps_taken) const;
  /// Steps due but not taken after `steps_taken` steps (0 when up to date).
  std::int64_t behind(std::int64_t steps_taken) const;
  /// Steps the updates seen call for: one per `every` updates, the first at update 1.
  std::int64_t steps_due() const;
  /// Learner updates since the first count observed (0 before any).
  std::uint64_t updates_seen() const { return started_ ? newest_ - first_ : 0; }

 private:
  std::uint64_t every_;
  bool started_ = false;
  std::uint64_t first_ = 0;
  std::uint64_t newest_ = 0;
};

class DiscriminatorService {
 public:
  explicit DiscriminatorService(const DiscriminatorServiceConfig& config);
  void run();
  void stop() { stop_.store(true); }
  std::uint64_t betas_published() const { return published_; }

 private:
  DiscriminatorServiceConfig config_;
  std::atomic<bool> stop_{false};
  std::uint64_t published_ = 0;
};

}  // namespace mact::discriminator
