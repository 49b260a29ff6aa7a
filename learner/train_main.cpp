// mact_train: the in-process trainer (simulator + learner + discriminator in
// one process). See learner/local_trainer.h and docs/RESULTS.md; PPO (a
// baseline) runs learner/ppo_trainer.h when the config says algorithm: ppo
// (docs/PPO.md). A config with `stages:` runs its stages one after another
// (learner/training_stages.h), SAC/MACT stages or PPO ones.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <csignal>
#include <iostream>

#include "common/util/config_error.h"
#include "learner/local_trainer.h"
#include "learner/ppo_trainer.h"
#include "learner/training_stages.h"

namespace {
mact::learner::LocalTrainer* g_trainer = nullptr;
mact::learner::PpoTrainer* g_ppo_trainer = nullptr;
mact::learner::StagedTrainer* g_staged_trainer = nullptr;
void on_signal(int) {
  if (g_trainer) g_trainer->stop();
  if (g_ppo_trainer) g_ppo_trainer->stop();
  if (g_staged_trainer) g_staged_trainer->stop();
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

// The command-line overrides as trainer keys, laid over every stage.
YAML::Node override_node(const Overrides& o, const std::string& algorithm) {
  YAML::Node node(YAML::NodeType::Map);
  if (!algorithm.empty()) node["algorithm"] = algorithm;
  if (!o.scenario.empty()) node["scenario"] = o.scenario;
  if (o.seed >= 0) node["seed"] = o.seed;
  if (o.env_steps >= 0) node["env_steps"] = o.env_steps;
  if (o.eval_every >= 0) node["eval_every"] = o.eval_every;
  if (!o.output_dir.empty()) node["output_dir"] = o.output_dir;
  if (!o.init_checkpoint.empty()) node["init_checkpoint"] = o.init_checkpoint;
  return node;
}

// Runs a staged config; returns the exit code (0, or 130 when stopped).
int run_stages(const std::string& config_path, const Overrides& o, const std::string& algorithm,
               const std::string& from_stage) {
  using mact::learner::StagedTrainer;
  StagedTrainer trainer(mact::learner::load_training_stages(config_path, override_node(o, algorithm)));
  const auto& plan = trainer.plan();
  if (!from_stage.empty() && plan.stage_index(from_stage) > 0 && !o.init_checkpoint.empty()) {
    throw mact::common::ConfigError("--init-checkpoint is the first stage's start; --from-stage " + from_stage +
                                    " starts from the previous stage's checkpoint");
  }
  g_staged_trainer = &trainer;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  const mact::learner::StagedRunResult result = trainer.run(from_stage);
  g_staged_trainer = nullptr;
  if (result.completed) return 0;

  const int num_stages = static_cast<int>(plan.stages.size());
  const int k = result.last_stage;
  const std::string again = "mact_train -c " + config_path + " (with the same overrides) --from-stage ";
  if (k < 0) {
    spdlog::warn("stopped before any stage started; nothing was trained");
    return 130;
  }
  const auto& stage = plan.stages[static_cast<std::size_t>(k)];
  if (result.last_stage_env_steps >= stage.config.env_steps) {
    const auto& next = plan.stages[static_cast<std::size_t>(k + 1)];
    spdlog::warn("stopped after stage {} of {} ('{}') finished; stage '{}' and later did not start. "
                 "To resume: {}{}",
                 k + 1, num_stages, stage.name, next.name, again, next.name);
    return 130;
  }
  spdlog::warn("stage {} of {} ('{}') stopped at {} of {} env steps; its curve.csv, policy.bin and "
               "checkpoint.bin are in {}. Later stages did not start.",
               k + 1, num_stages, stage.name, result.last_stage_env_steps, stage.config.env_steps, stage.dir);
  spdlog::warn("to rerun it from its start: {}{}", again, stage.name);
  if (k + 1 < num_stages) {
    const auto& next = plan.stages[static_cast<std::size_t>(k + 1)];
    spdlog::warn("to go on from its checkpoint as it stands: {}{}", again, next.name);
  }
  return 130;
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"mact_train: train SAC, MACT (SAC + continuous transitions) or PPO in one process.\n"
               "A config with algorithm: ppo (deploy/configs/train_ppo_*.yaml) runs the PPO\n"
               "trainer. Writes curve.csv, policy.bin and checkpoint.bin into the output folder\n"
               "(with select_policy on, as in the shipped recipes, policy.bin is the policy\n"
               "chosen on the validation seeds, policy_last.bin the last, selection.csv the\n"
               "candidates; checkpoint.bin is always the last state).\n"
               "A config with stages: (learner/training_stages.h; SAC/MACT or PPO stages) runs\n"
               "them one after another, each from the previous one's checkpoint, into\n"
               "<out>/<k>_<name>/; the overrides below then apply to every stage\n"
               "(--init-checkpoint: to the first)."};
  std::string config_path = "deploy/configs/train_10.yaml";
  std::string algorithm;
  std::string from_stage;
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
  app.add_option("--from-stage", from_stage,
                 "staged configs: run the stages from this one on, starting from the previous stage's "
                 "checkpoint.bin on disk (after a Ctrl-C)");
  CLI11_PARSE(app, argc, argv);

  try {
    if (mact::learner::config_file_has_stages(config_path)) {
      return run_stages(config_path, o, algorithm, from_stage);
    }
    if (!from_stage.empty()) {
      throw mact::common::ConfigError("--from-stage " + from_stage + ": " + config_path + " has no stages");
    }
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
