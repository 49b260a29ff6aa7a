// mact_learner: the learner process of the MACT service (learner/learner_service.h).
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <csignal>
#include <iostream>
#include <vector>

#include "common/dds/profiles.h"
#include "common/util/config_error.h"
#include "learner/learner_service.h"

namespace {
mact::learner::LearnerService* g_service = nullptr;
void on_signal(int) {
  if (g_service) g_service->stop();
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"mact_learner: trains SAC or MACT from the chunks on mact/transitions, publishes the policy\n"
               "(mact/policy) and stats, evaluates into curve.csv and checkpoints into the output folder;\n"
               "resumes from <out>/learner_checkpoint.bin when it exists. SIGINT/SIGTERM: final evaluation,\n"
               "checkpoint, exit 0."};
  std::string config_path = "deploy/configs/reference_10.yaml";
  std::string output_dir, algorithm;
  std::int64_t domain = -1, env_steps = -1, seed = -1, eval_every = -1, checkpoint_every = -1;
  bool ros2_names = false;
  double updates_per_env_step = -1.0;
  int update_threads = -1;
  std::vector<int> helper_cpus;
  app.add_option("-c,--config", config_path, "training YAML, one stage (a staged file such as train_10.yaml runs through mact_launch or mact_train)")->capture_default_str();
  app.add_option("-o,--out", output_dir, "override: output folder");
  app.add_option("-a,--algorithm", algorithm, "override: sac | mact");
  app.add_option("--domain", domain, "override: DDS domain id (service.domain)");
  app.add_option("-n,--env-steps", env_steps, "override: env-step budget");
  app.add_option("-s,--seed", seed, "override: run seed");
  app.add_option("--eval-every", eval_every, "override: env steps between evaluations");
  app.add_option("--checkpoint-every", checkpoint_every, "override: updates between checkpoints (service.checkpoint_every)");
  app.add_option("--updates-per-env-step", updates_per_env_step, "override: SAC updates per env step (the rate limiter's target)");
  app.add_option("--update-threads", update_threads, "override: threads per SAC update, 1 or 2 (0: 2 if this process may use more than one CPU; service.update_threads)");
  app.add_option("--helper-cpus", helper_cpus, "override: CPUs of the update's helper thread, e.g. 0 or 0,2 (service.update_helper_cpus)")->delimiter(',');
  app.add_flag("--ros2-names", ros2_names, "override: also publish stats under ROS 2 names (service.ros2_names)");
  CLI11_PARSE(app, argc, argv);
  try {
    mact::learner::TrainerConfig config = mact::learner::load_trainer_config(config_path);
    if (!output_dir.empty()) config.output_dir = output_dir;
    if (!algorithm.empty()) config.algorithm = mact::learner::parse_algorithm(algorithm, "--algorithm");
    if (domain >= 0) config.service.domain = static_cast<std::uint32_t>(domain);
    if (env_steps >= 0) config.env_steps = env_steps;
    if (seed >= 0) config.seed = static_cast<std::uint64_t>(seed);
    if (eval_every >= 0) config.eval_every = eval_every;
    if (checkpoint_every >= 0) config.service.checkpoint_every = static_cast<int>(checkpoint_every);
    if (ros2_names) config.service.ros2_names = true;
    if (updates_per_env_step > 0) config.updates_per_env_step = updates_per_env_step;
    if (update_threads >= 0) config.service.update_threads = update_threads;
    if (!helper_cpus.empty()) config.service.update_helper_cpus = helper_cpus;
    config.validate();
    mact::common::dds::load_profiles(mact::common::dds::default_profiles_path());
    mact::learner::LearnerService service(config);
    g_service = &service;
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    service.run();
    g_service = nullptr;
  } catch (const mact::common::ConfigError& e) {
    std::cerr << "mact_learner: " << e.what() << std::endl;
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "mact_learner: error: " << e.what() << std::endl;
    return 1;
  }
  return 0;
}
