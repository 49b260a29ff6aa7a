#pragma once
/// A staged training config (learner/training_stages.h) on a local cluster:
/// when the learner's config has `stages:`, mact_launch runs the whole cluster
/// once per stage, in order (docs/CLUSTER.md, "Training stages").
///
///   StagedClusterPlan plan = plan_cluster_stages(cluster);  // cluster: validated
///   StagedClusterRun run(plan);
///   int exit_code = run.run(from_stage, stop_requested, hurry);
///
/// Stage k (0-based) lives in <output_dir>/<k>_<name>/, the layout mact_train
/// uses: config.yaml (the stage's effective config, which every role reading
/// the learner's file is given with -c), the learner's output (-o: curve.csv,
/// policy.bin, checkpoint.bin, learner_checkpoint.bin) and logs/<child>.log.
/// Stage k > 0 starts from stage k-1's checkpoint.bin (init_checkpoint). A
/// stage ends when its learner exits 0 (its env-step budget); the next one
/// starts only then. <output_dir>/curve.csv is the stages' curves one after
/// another (append_stage_curve); when every stage has finished, the last
/// stage's policy.bin and checkpoint.bin are copied to <output_dir>/.

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "deploy/tools/cluster_config.h"
#include "deploy/tools/cluster_launcher.h"
#include "learner/training_stages.h"

namespace mact::launch {

/// A cluster config whose learner reads a staged training config, expanded.
struct StagedClusterPlan {
  /// The stages as load_training_stages() reads the learner's config, with
  /// output_dir = the cluster's output_dir.
  learner::StagedTrainingPlan training;
  /// One cluster per stage: output_dir = the stage's folder, and every role
  /// whose config is the learner's file reads <stage dir>/config.yaml instead
  /// (a file written when the stage starts: not validated here).
  std::vector<ClusterConfig> clusters;
  /// The cluster's own output_dir (the run's folder).
  std::string output_dir;

  int num_stages() const { return static_cast<int>(clusters.size()); }
  /// "stage 2/2 stage2" for stage index 1 of 2 named stage2.
  std::string label(int stage) const;
  /// <stage dir>/config.yaml.
  std::string config_path(int stage) const;
};

/// True when the learner role is given a config (flags.config is set) and
/// that file has `stages:` (learner::config_file_has_stages).
bool cluster_has_stages(const ClusterConfig& config);

/// Expands the stages of the learner's config for `config` (validated).
/// Throws common::ConfigError for a bad staged config (naming the stage and
/// the key), for PPO stages (the service has no PPO), or when another role
/// reads a staged file of its own.
StagedClusterPlan plan_cluster_stages(const ClusterConfig& config);

/// Rewrites <output_dir>/curve.csv from the curve.csv of stages 0..last_stage
/// (those that have one), continued: env steps and wall seconds counted on from
/// the stages before, updates as the learners count them (each stage's
/// learner carries on from its init_checkpoint's count), a trailing `stage`
/// column. Throws common::ConfigError naming a file it cannot read or write.
void write_combined_curve(const StagedClusterPlan& plan, int last_stage);

/// Runs a StagedClusterPlan: one ClusterLauncher per stage.
class StagedClusterRun {
 public:
  /// Called with each stage's launcher before it starts (main sets its
  /// progress hook there).
  using StageSetup = std::function<void(ClusterLauncher& launcher, int stage)>;

  explicit StagedClusterRun(StagedClusterPlan plan);

  void set_stage_setup(StageSetup setup) { setup_ = std::move(setup); }

  /// Runs the stages from `from_stage` (a stage name; empty: the first) to the
  /// last, one cluster at a time. Starting at stage k > 0 needs stage k-1's
  /// curve.csv and checkpoint.bin (ConfigError naming the missing file; then
  /// nothing is started). A stage that is started afresh (every stage but the
  /// `from_stage` one) first loses the learner_checkpoint.bin, checkpoint.bin
  /// and policy.bin an earlier run left in its folder; the `from_stage` stage
  /// keeps them, so its learner resumes from its learner_checkpoint.bin when
  /// there is one (a stage stopped by Ctrl-C).
  ///
  /// The run ends after a stage whose learner failed for good (exit code 1),
  /// in which another child failed for good (1; the stage itself ran on as
  /// always: ClusterRunResult::failed), or which was stopped by
  /// `stop_requested` (0): no later stage starts. Returns 0
  /// when every stage has finished (policy.bin and checkpoint.bin copied) or
  /// after a stop request. Throws std::runtime_error when a child cannot be
  /// started (ClusterLauncher::start).
  int run(const std::string& from_stage, const std::atomic<bool>& stop_requested,
          const std::atomic<bool>& hurry);

  const StagedClusterPlan& plan() const { return plan_; }

 private:
  StagedClusterPlan plan_;
  StageSetup setup_;
};

}  // namespace mact::launch
