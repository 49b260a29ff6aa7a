// mact_train: the in-process trainer (simulator + learner + discriminator in
// one process). See learner/local_trainer.h and docs/RESULTS.md; PPO (a
// baseline) runs learner/ppo_trainer.h when the config says algorithm: ppo
// (docs/PPO.md).
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <csignal>
#include <iostream>

#include "common/util/config_error.h"
#include "learner/local_trainer.h"
#include "learner/ppo_trainer.h"

namespace {
mact::learner::LocalTrainer* g_trainer = nullptr;
mact::learner::PpoTrainer* g_ppo_trainer = nullptr;
void on_signal(int) {
  if (g_trainer) g_trainer->stop();
  if (g_ppo_trainer) g_ppo_trainer->stop();
}

struct Overrides {
  std::string scenario, output_dir, init_checkpoint;
  std::int64_t seed = -1, env_steps = -1, eval_every = -1;
};

// Both trainer configs share these fields.
template <typename Config>
void apply_overrides(const Overrides& o, Config& config) {
  if (!o.scenario.empty()) {
    config.scenario_path = o.scenario;
    config.scenario = mact::common::load_scenario_config(o.scenario);
  }
  if (o.seed >= 0) config.seed = static_cast<std::uint64_t>(o.seed);
  if (o.env_steps >= 0) config.env_steps = o.env_steps;
  if (o.eval_every >= 0) config.eval_every = o.eval_every;
  if (!o.output_dir.empty()) config.output_dir = o.output_dir;
  if (!o.init_checkpoint.empty()) config.init_checkpoint = o.init_checkpoint;
  config.validate();
}

template <typename Trainer>
void run_trainer(Trainer& trainer, Trainer*& global) {
  global = &trainer;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  trainer.run();
  global = nullptr;
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"mact_train: train SAC, MACT (SAC + continuous transitions) or PPO in one process.\n"
               "A config with algorithm: ppo (deploy/configs/train_ppo_*.yaml) runs the PPO\n"
               "trainer. Writes curve.csv, policy.bin and checkpoint.bin into the output folder."};
  std::string config_path = "deploy/configs/train_10.yaml";
  std::string algorithm;
  Overrides o;
  app.add_option("-c,--config", config_path, "trainer YAML")->capture_default_str();
  app.add_option("-a,--algorithm", algorithm,
                 "override: sac | mact (SAC configs); ppo needs a PPO config");
  app.add_option("--scenario", o.scenario, "override: scenario YAML");
  app.add_option("-s,--seed", o.seed, "override: run seed (>= 0)");
  app.add_option("-n,--env-steps", o.env_steps, "override: env-step budget");
  app.add_option("--eval-every", o.eval_every, "override: env steps between evaluations");
  app.add_option("-o,--out", o.output_dir, "override: output folder");
  app.add_option("--init-checkpoint", o.init_checkpoint,
                 "override: start from this checkpoint.bin of an earlier run of the same algorithm");
  CLI11_PARSE(app, argc, argv);

  try {
    if (algorithm == "ppo" || (algorithm.empty() && mact::learner::config_file_selects_ppo(config_path))) {
      mact::learner::PpoTrainerConfig config = mact::learner::load_ppo_trainer_config(config_path);
      apply_overrides(o, config);
      mact::learner::PpoTrainer trainer(config);
      run_trainer(trainer, g_ppo_trainer);
      return 0;
    }
    mact::learner::TrainerConfig config = mact::learner::load_trainer_config(config_path);
    if (!algorithm.empty()) config.algorithm = mact::learner::parse_algorithm(algorithm, "--algorithm");
    apply_overrides(o, config);
    mact::learner::LocalTrainer trainer(config);
    run_trainer(trainer, g_trainer);
  } catch (const mact::common::ConfigError& e) {
    std::cerr << "mact_train: " << e.what() << std::endl;
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "mact_train: error: " << e.what() << std::endl;
    return 1;
  }
  return 0;
}
