#pragma once
/// The in-process trainer: the three parts the service's processes run -
/// common::Rollout (arenas, exploration, chunks), LearnerCore (buffer, SAC,
/// mixup) and common::DiscriminatorCore (energy model, beta solver) -
/// wired in one process, one thread, with one-step chunks handed straight to
/// the learner.

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include <yaml-cpp/yaml.h>

#include "common/dds/service_config.h"
#include "common/energy/beta_solver.h"
#include "common/energy/discriminator_core.h"
#include "common/energy/energy_model.h"
#include "common/replay/mixup.h"
#include "common/sim/scenario_config.h"
#include "learner/learner_core.h"
#include "learner/learning_curve.h"
#include "learner/policy_selector.h"
#include "learner/sac.h"

namespace mact::learner {

struct TrainerConfig {
  /// sac: plain SAC with parameter sharing; mact: SAC + continuous transitions.
  Algorithm algorithm = Algorithm::kMact;
  /// Path of the scenario YAML (relative to the working directory).
  std::string scenario_path = "deploy/configs/scenario_10.yaml";
  /// The scenario itself (loaded from scenario_path by load_trainer_config).
  /// Evaluation uses it as is, in stop mode.
  common::ScenarioConfig scenario;
  /// Arrival mode of the TRAINING arenas. continue (default): eq. 5 as the
  /// paper writes it, r_arrival on every step inside the radius and no
  /// terminal. stop: arrival ends the agent's episode (terminal iff the
  /// scenario's arrival_terminal). Measured in docs/RESULTS.md: with stop +
  /// terminal, SAC's deterministic policy learns to park 7-8 cm short.
  common::ArrivalMode train_arrival_mode = common::ArrivalMode::kContinue;
  /// Run seed: network init, exploration, training episodes. Evaluation seeds
  /// are a fixed list independent of it (common/rollout/evaluation.h).
  std::uint64_t seed = 1;
  /// Budget of env steps (one step of one arena = num_agents transitions), > 0.
  std::int64_t env_steps = 300'000;
  /// Arenas stepped together; their agents share one batched inference, >= 1.
  int num_arenas = 4;
  /// Uniform random actions for the first env steps, >= 0.
  std::int64_t warmup_env_steps = 2'000;
  /// SAC gradient steps per env step (fractions accumulate), > 0.
  double updates_per_env_step = 1.0;
  /// Do not update before the buffer holds this many transitions, >= batch.
  std::int64_t learning_starts = 5'000;
  /// Evaluate every this many env steps (and at the end), > 0.
  std::int64_t eval_every = 10'000;
  /// Episodes (evaluation seeds) per evaluation, >= 1.
  int eval_episodes = 20;
  /// Transition capacity of the continuous buffer, > 0.
  std::int64_t buffer_capacity = 1'000'000;
  /// Discriminator: train the energy model and step beta every this many SAC updates, >= 1.
  int discriminator_every = 4;
  /// Print a progress line every this many seconds, > 0.
  double progress_seconds = 10.0;
  /// Output folder: curve.csv, policy.bin, checkpoint.bin.
  std::string output_dir = "runs/latest";
  /// Empty (default): start from freshly initialised networks. Otherwise the
  /// checkpoint.bin of an earlier run with the same network sizes and
  /// observation spec: actor, critics, targets, Adam states, alpha and update
  /// count continue from it (a second training stage, e.g. a stronger
  /// collision penalty). The buffer, the energy model and beta start afresh;
  /// env steps and the curve count from 0 again. Set warmup_env_steps to 0 to
  /// refill the buffer with the loaded policy instead of random actions.
  std::string init_checkpoint;

  SacConfig sac;
  common::MixupConfig mixup;
  common::EnergyModelConfig energy;
  common::BetaSolverConfig beta_solver;
  /// Which policy the run ships as policy.bin (learner/policy_selector.h):
  /// off by default (the last); the shipped recipes choose on validation seeds.
  PolicySelectionConfig select_policy;
  /// The distributed service's settings (mact_actor, mact_learner,
  /// mact_discriminator); the in-process trainer ignores them.
  common::dds::ServiceConfig service;

  /// Throws ConfigError naming the first bad field.
  void validate() const;
  /// The scenario of the TRAINING arenas: `scenario` in train_arrival_mode.
  common::ScenarioConfig training_scenario() const;
  /// The learner step's definition (algorithm, buffer, SAC, mixup, the
  /// service's max_policy_lag), for the in-process trainer and mact_learner.
  LearnerCoreConfig learner_core_config() const;
};

/// Reads a trainer YAML strictly (unknown keys throw ConfigError naming them),
/// loads the scenario it names and validates everything.
TrainerConfig load_trainer_config(const std::string& path);

/// The same from a YAML tree already loaded (e.g. one stage's merged config,
/// learner/training_stages.h); `context` names it in errors ("file.yaml",
/// "file.yaml:stages[1] (stage2)"). A tree holding `stages:` is refused:
/// stages are expanded by load_training_stages, not read as one config.
TrainerConfig read_trainer_config(const YAML::Node& root, const std::string& context);

class LocalTrainer {
 public:
  explicit LocalTrainer(const TrainerConfig& config);
  ~LocalTrainer();

  /// Runs to the env-step budget or until stop(). Writes the curve, policy and
  /// checkpoint into config.output_dir. `on_point` sees each curve row.
  void run(const std::function<void(const CurvePoint&)>& on_point = {});
  /// Thread- and signal-safe: ends run() after the current step (with a final
  /// evaluation and checkpoint).
  void stop() { stop_requested_.store(true); }

  const Sac& sac() const;
  /// The learner's counters (mixup rows and those the guard left unmixed).
  const LearnerCounters& learner_counters() const;
  /// The energy model and beta solver (beta, last energy, effective M, steps).
  const common::DiscriminatorCore& discriminator() const;

 private:
  struct Impl;
  TrainerConfig config_;
  std::atomic<bool> stop_requested_{false};
  std::unique_ptr<Impl> impl_;
};

}  // namespace mact::learner
