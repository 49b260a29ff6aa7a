#pragma once
/// The in-process PPO trainer: simulator (several arenas) + on-policy PPO
/// (learner/ppo.h) in one process, one thread. Mirrors learner/local_trainer:
/// same training arenas and arrival mode, same evaluation protocol
/// (common/rollout/evaluation.h, deterministic tanh(mean) on the fixed evaluation
/// seeds), same curve.csv columns, progress lines, policy.bin format.
///
/// One rollout = n_steps steps of every arena (n_steps x num_arenas env steps,
/// n_steps x total agents samples), then one PPO update. Arenas are not reset
/// at rollout boundaries: an agent's episode continues into the next rollout
/// and the segment end bootstraps from V(obs).

#include <yaml-cpp/yaml.h>

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "common/sim/scenario_config.h"
#include "learner/local_trainer.h"
#include "learner/ppo.h"

namespace mact::learner {

struct PpoTrainerConfig {
  /// Path of the scenario YAML (relative to the working directory).
  std::string scenario_path = "deploy/configs/scenario_10.yaml";
  /// The scenario (loaded from scenario_path by load_ppo_trainer_config).
  /// Evaluation uses it as is, in stop mode.
  common::ScenarioConfig scenario;
  /// Arrival mode of the TRAINING arenas, as TrainerConfig::train_arrival_mode:
  /// continue (default): r_arrival every step inside the radius, no terminal,
  /// the episode's end is a truncation (bootstrap); stop: arrival ends the
  /// agent's episode (terminal iff the scenario's arrival_terminal).
  common::ArrivalMode train_arrival_mode = common::ArrivalMode::kContinue;
  /// Run seed: network init, action noise, minibatch order, training episodes.
  std::uint64_t seed = 1;
  /// Budget of env steps (one step of one arena), > 0. The last rollout is
  /// shortened so that training stops exactly at the budget. The shipped
  /// deploy/configs/train_ppo_*.yaml set 300k, as the SAC/MACT configs do.
  std::int64_t env_steps = 1'000'000;
  /// Arenas stepped together; their agents share one batched inference, >= 1.
  int num_arenas = 4;
  /// Steps of every arena per rollout, >= 1.
  int n_steps = 256;
  /// Evaluate every this many env steps (and at the start and the end), > 0.
  std::int64_t eval_every = 10'000;
  /// Episodes (evaluation seeds) per evaluation, >= 1.
  int eval_episodes = 20;
  /// Print a progress line every this many seconds, > 0.
  double progress_seconds = 10.0;
  /// Output folder: curve.csv, policy.bin, checkpoint.bin.
  std::string output_dir = "runs/ppo_latest";
  /// Empty (default): fresh networks. Otherwise the checkpoint.bin of an
  /// earlier PPO run with the same sizes and observation spec: policy, value
  /// network, Adam states, RNG and gradient-step count continue from it (a
  /// second training stage, as TrainerConfig::init_checkpoint; a staged
  /// config's later stages start so, learner/training_stages.h). Env steps
  /// count from 0; the curve's `updates` go on from the checkpoint's count.
  std::string init_checkpoint;

  PpoConfig ppo;

  /// Throws ConfigError naming the first bad field.
  void validate() const;
};

/// Reads a PPO trainer YAML strictly (unknown keys throw ConfigError naming
/// them; `algorithm`, if present, must be "ppo"), loads the scenario it names
/// and validates everything.
PpoTrainerConfig load_ppo_trainer_config(const std::string& path);

/// The same from a YAML tree already loaded (e.g. one stage's merged config,
/// learner/training_stages.h); `context` names it in errors ("file.yaml",
/// "file.yaml:stages[1] (stage2)"). A tree holding `stages:` is refused:
/// stages are expanded by load_training_stages, not read as one config.
PpoTrainerConfig read_ppo_trainer_config(const YAML::Node& root, const std::string& context);

/// True when the YAML file at `path` has `algorithm: ppo` (throws
/// ConfigError if the file cannot be read). Lets mact_train dispatch.
bool config_file_selects_ppo(const std::string& path);

class PpoTrainer {
 public:
  explicit PpoTrainer(const PpoTrainerConfig& config);
  ~PpoTrainer();
  PpoTrainer(const PpoTrainer&) = delete;
  PpoTrainer& operator=(const PpoTrainer&) = delete;

  /// Runs to the env-step budget or until stop(). Writes curve.csv (the
  /// columns of LocalTrainer's; beta and energy 0, alpha = entropy_coef,
  /// updates = gradient steps), policy.bin and checkpoint.bin into
  /// config.output_dir. `on_point` sees each curve row.
  void run(const std::function<void(const CurvePoint&)>& on_point = {});
  /// Thread- and signal-safe: ends run() after the current env step (the
  /// partial rollout is dropped), with a final evaluation and checkpoint.
  void stop() { stop_requested_.store(true); }

  const Ppo& ppo() const;

 private:
  struct Impl;
  PpoTrainerConfig config_;
  std::atomic<bool> stop_requested_{false};
  std::unique_ptr<Impl> impl_;
};

}  // namespace mact::learner
