#include "deploy/tools/cluster_stages.h"

#include <spdlog/spdlog.h>

#include <filesystem>
#include <utility>

#include "common/util/config_error.h"
#include "learner/learning_curve.h"
#include "learner/policy_selector.h"

namespace mact::launch {

namespace fs = std::filesystem;

namespace {

// Files of a stage's folder that an earlier run's learner left and that would
// change a fresh stage: the resume file (the learner would resume from it)
// and the outputs (a stage that fails must not look finished).
constexpr const char* kStaleFiles[] = {"learner_checkpoint.bin", "checkpoint.bin", learner::kBestCheckpointFile,
                                        "policy.bin", learner::kLastPolicyFile};

std::string context_of(const ClusterConfig& config) {
  return config.source.empty() ? std::string("cluster") : config.source;
}

bool same_file(const std::string& a, const std::string& b) {
  std::error_code ignored;
  return a == b || fs::equivalent(a, b, ignored);
}

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

}  // namespace

std::string StagedClusterPlan::label(int stage) const {
  return "stage " + std::to_string(stage + 1) + "/" + std::to_string(num_stages()) + " " +
         training.stages[static_cast<std::size_t>(stage)].name;
}

std::string StagedClusterPlan::config_path(int stage) const {
  return training.stages[static_cast<std::size_t>(stage)].dir + "/config.yaml";
}

bool cluster_has_stages(const ClusterConfig& config) {
  return !config.flags.config.empty() && !config.learner.config.empty() &&
         learner::config_file_has_stages(config.learner.config);
}

StagedClusterPlan plan_cluster_stages(const ClusterConfig& config) {
  const std::string c = context_of(config);
  if (config.flags.config.empty()) {
    throw common::ConfigError(c + ".flags.config = '': the stages of " + config.learner.config +
                              " are given to the children with it");
  }
  struct Role {
    const char* field;
    const RoleConfig& role;
    bool used;
  };
  const Role others[] = {{"discriminator", config.discriminator, config.discriminator_enabled},
                         {"actors", config.actor, config.actor_count > 0}};
  for (const Role& other : others) {
    if (!other.used || same_file(other.role.config, config.learner.config)) continue;
    if (learner::config_file_has_stages(other.role.config)) {
      throw common::ConfigError(c + "." + other.field + ".config = '" + other.role.config +
                                "': a staged config of its own; the stages are the learner's (" +
                                config.learner.config + "): give this role that file, or one stage");
    }
  }

  StagedClusterPlan plan;
  YAML::Node overrides(YAML::NodeType::Map);
  overrides["output_dir"] = config.output_dir;
  plan.training = learner::load_training_stages(config.learner.config, overrides);
  if (plan.training.runs_ppo()) {
    throw common::ConfigError(c + ".learner.config = '" + config.learner.config +
                              "': PPO stages (algorithm: ppo); the distributed service (mact_learner, "
                              "mact_actor) trains SAC and MACT only: run this file with mact_train -c " +
                              config.learner.config);
  }
  plan.output_dir = config.output_dir;
  for (std::size_t k = 0; k < plan.training.stages.size(); ++k) {
    const std::string file = plan.config_path(static_cast<int>(k));
    ClusterConfig stage = config;
    stage.output_dir = plan.training.stages[k].dir;
    stage.learner.config = file;
    if (same_file(config.discriminator.config, config.learner.config)) stage.discriminator.config = file;
    if (same_file(config.actor.config, config.learner.config)) stage.actor.config = file;
    plan.clusters.push_back(std::move(stage));
  }
  return plan;
}

void write_combined_curve(const StagedClusterPlan& plan, int last_stage) {
  std::vector<std::pair<std::string, std::vector<learner::CurvePoint>>> curves;
  for (int k = 0; k <= last_stage; ++k) {
    const learner::TrainingStage& stage = plan.training.stages[static_cast<std::size_t>(k)];
    const std::string path = stage.dir + "/curve.csv";
    if (fs::exists(path)) curves.emplace_back(stage.name, learner::read_curve(path));
  }
  learner::CurveWriter combined(plan.output_dir + "/curve.csv", false, true);
  learner::StageCurveOffsets offsets;
  for (const auto& [name, points] : curves) {
    offsets = learner::append_stage_curve(combined, points, name, offsets,
                                          learner::StageUpdateCount::kFromCheckpoint);
  }
}

StagedClusterRun::StagedClusterRun(StagedClusterPlan plan) : plan_(std::move(plan)) {
  if (plan_.clusters.empty()) throw common::ConfigError(plan_.training.path + ".stages: no stages");
}

int StagedClusterRun::run(const std::string& from_stage, const std::atomic<bool>& stop_requested,
                          const std::atomic<bool>& hurry) {
  const std::vector<learner::TrainingStage>& stages = plan_.training.stages;
  const int num_stages = plan_.num_stages();
  const int first = from_stage.empty() ? 0 : plan_.training.stage_index(from_stage);

  // Everything a resumed run needs is checked before anything is written.
  for (int k = 0; k < first; ++k) learner::read_curve(stages[static_cast<std::size_t>(k)].dir + "/curve.csv");
  if (first > 0) {
    const std::string& checkpoint = stages[static_cast<std::size_t>(first)].config.init_checkpoint;
    if (!fs::exists(checkpoint)) {
      throw common::ConfigError(checkpoint + ": no checkpoint of stage '" +
                                stages[static_cast<std::size_t>(first - 1)].name + "' to start stage '" +
                                from_stage + "' from");
    }
  }

  fs::create_directories(plan_.output_dir);
  // The run's folder holds a final policy only once every stage has finished.
  std::error_code ignored;
  learner::remove_final_files(plan_.output_dir);
  write_combined_curve(plan_, first - 1);

  for (int k = first; k < num_stages; ++k) {
    const learner::TrainingStage& stage = stages[static_cast<std::size_t>(k)];
    const std::string label = plan_.label(k);
    if (stop_requested.load()) {
      spdlog::info("stopped before {}: it does not start", label);
      return 0;
    }
    fs::create_directories(stage.dir);
    const std::string resume_file = stage.dir + "/learner_checkpoint.bin";
    if (k == first && !from_stage.empty()) {
      if (fs::exists(resume_file)) spdlog::info("{}: the learner resumes from {}", label, resume_file);
    } else {
      for (const char* name : kStaleFiles) {
        const std::string path = stage.dir + "/" + name;
        if (fs::remove(path, ignored)) spdlog::info("{}: removed {} (an earlier run's; the stage starts afresh)",
                                                    label, path);
      }
    }
    learner::write_effective_config(stage, plan_.training.path, num_stages, "mact_launch");
    ClusterConfig cluster = plan_.clusters[static_cast<std::size_t>(k)];
    cluster.validate();
    spdlog::info("{}: {} env steps into {}{}", label, stage.config.env_steps, stage.dir,
                 stage.config.init_checkpoint.empty() ? "" : ", from " + stage.config.init_checkpoint);

    ClusterLauncher launcher(cluster);
    launcher.set_stage_label(label);
    if (setup_) setup_(launcher, k);
    launcher.start();
    const ClusterRunResult result = launcher.run(stop_requested, hurry);
    try {
      write_combined_curve(plan_, k);
    } catch (const common::ConfigError& e) {
      spdlog::error("{}: the combined curve {}/curve.csv is not complete: {}", label, plan_.output_dir, e.what());
      return 1;
    }

    if (result.stop_requested) {
      spdlog::info("{} stopped: no later stage starts; mact_launch --from-stage {} resumes this stage from "
                   "{} (its learner's last checkpoint)", label, stage.name, resume_file);
      return 0;
    }
    if (!result.learner_finished) {
      spdlog::error("{}: the learner failed: no later stage starts", label);
      return 1;
    }
    const bool last = k + 1 == num_stages;
    if (!result.failed.empty() && !last) {
      spdlog::error("{}: {} failed during the stage: no later stage starts (--from-stage {} runs the rest from "
                    "this stage's checkpoint)",
                    label, joined(result.failed), stages[static_cast<std::size_t>(k + 1)].name);
      return 1;
    }
    if (!last) {
      const std::string& next_start = stages[static_cast<std::size_t>(k + 1)].config.init_checkpoint;
      if (!fs::exists(next_start)) {
        spdlog::error("{}: the learner exited 0 but left no {}: no later stage starts", label, next_start);
        return 1;
      }
    }
    spdlog::info("{} done", label);
  }

  const learner::TrainingStage& final_stage = stages.back();
  const std::string copied = learner::copy_final_files(final_stage.dir, plan_.output_dir);
  spdlog::info("all {} stages done: wrote {}/curve.csv and copied stage '{}''s {} there", num_stages,
               plan_.output_dir, final_stage.name, copied);
  return 0;
}

}  // namespace mact::launch
