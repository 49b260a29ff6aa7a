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
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"mact_train: train SAC, MACT (SAC + continuous transitions) or PPO in one process.\n"
               "A config with algorithm: ppo (deploy/configs/train_ppo_*.yaml) runs the PPO\n"
               "trainer. Writes curve.csv, policy.bin and checkpoint.bin into the output folder."};
  std::string config_path = "deploy/configs/train_10.yaml";
  std::string algorithm, scenario, output_dir;
  std::int64_t seed = -1, env_steps = -1, eval_every = -1;
  app.add_option("-c,--config", config_path, "trainer YAML")->capture_default_str();
  app.add_option("-a,--algorithm", algorithm,
                 "override: sac | mact (SAC configs); ppo needs a PPO config");
  app.add_option("--scenario", scenario, "override: scenario YAML");
  app.add_option("-s,--seed", seed, "override: run seed (>= 0)");
  app.add_option("-n,--env-steps", env_steps, "override: env-step budget");
  app.add_option("--eval-every", eval_every, "override: env steps between evaluations");
  app.add_option("-o,--out", output_dir, "override: output folder");
  CLI11_PARSE(app, argc, argv);

  try {
    if (algorithm == "ppo" || (algorithm.empty() && mact::learner::config_file_selects_ppo(config_path))) {
      mact::learner::PpoTrainerConfig config = mact::learner::load_ppo_trainer_config(config_path);
      if (!scenario.empty()) {
        config.scenario_path = scenario;
        config.scenario = mact::common::load_scenario_config(scenario);
      }
      if (seed >= 0) config.seed = static_cast<std::uint64_t>(seed);
      if (env_steps >= 0) config.env_steps = env_steps;
      if (eval_every >= 0) config.eval_every = eval_every;
      if (!output_dir.empty()) config.output_dir = output_dir;
      config.validate();

      mact::learner::PpoTrainer trainer(config);
      g_ppo_trainer = &trainer;
      std::signal(SIGINT, on_signal);
      std::signal(SIGTERM, on_signal);
      trainer.run();
      g_ppo_trainer = nullptr;
      return 0;
    }
    mact::learner::TrainerConfig config = mact::learner::load_trainer_config(config_path);
    if (!algorithm.empty()) config.algorithm = mact::learner::parse_algorithm(algorithm, "--algorithm");
    if (!scenario.empty()) {
      config.scenario_path = scenario;
      config.scenario = mact::common::load_scenario_config(scenario);
    }
    if (seed >= 0) config.seed = static_cast<std::uint64_t>(seed);
    if (env_steps >= 0) config.env_steps = env_steps;
    if (eval_every >= 0) config.eval_every = eval_every;
    if (!output_dir.empty()) config.output_dir = output_dir;
    config.validate();

    mact::learner::LocalTrainer trainer(config);
    g_trainer = &trainer;
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    trainer.run();
    g_trainer = nullptr;
  } catch (const mact::common::ConfigError& e) {
    std::cerr << "mact_train: " << e.what() << std::endl;
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "mact_train: error: " << e.what() << std::endl;
    return 1;
  }
  return 0;
}
