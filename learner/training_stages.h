#pragma once
/// Training stages: one trainer config that holds several stages, run one
/// after another by one command (mact_train; mact_launch runs one cluster per
/// stage, deploy/tools/cluster_stages.h), each starting from the previous
/// stage's checkpoint. The stages are SAC/MACT stages (LocalTrainer) or, when
/// their effective config says `algorithm: ppo` (`base:
/// deploy/configs/train_ppo_10.yaml`, as deploy/configs/table1/ppo_10.yaml),
/// PPO stages (PpoTrainer; mact_train only: the distributed service has no
/// PPO); one file does not mix the two.
///
///   base: deploy/configs/reference_10.yaml  # optional (common/util/yaml_fields.h)
///   output_dir: runs/recipe_10
///   stages:
///     - name: stage1                        # letters, digits, '_'; unique
///       env_steps: 600000
///     - name: stage2
///       scenario: deploy/configs/experiments/scenario_10_stage2.yaml
///       warmup_env_steps: 0
///
/// An overlay on a staged file (`base:`) patches its stages by name
/// (`stages: {stage2: {env_steps: 300000}}`: the other stages and keys stay)
/// or, with a list, replaces them all (common::merge_yaml).
/// Each stage is an overlay (common::merge_yaml, the rule of `base:`) on the
/// config without its `stages` key, read as strictly as any trainer config
/// (an unknown key is an error naming the stage and the key). Stage k writes
/// into <output_dir>/<k>_<name>/ (curve.csv, policy.bin, checkpoint.bin and
/// config.yaml, its exact effective config, runnable alone with mact_train -c).
/// Stage k > 0 starts from stage k-1's checkpoint.bin (as init_checkpoint
/// does; SAC/MACT: networks, Adam states, alpha and update count, with
/// buffer, energy model and beta afresh; PPO: policy, value network, Adam
/// states, RNG and gradient-step count); only the first stage may set
/// init_checkpoint, no stage may set output_dir. A stage k > 0 with
/// `start_from: best` starts from stage k-1's checkpoint_best.bin instead:
/// its state at the evaluation that scored best on the validation seeds
/// (stage k-1 needs select_policy on; learner/policy_selector.h); the
/// default is `start_from: last`. <output_dir>/curve.csv
/// continues across the stages: env steps, wall seconds and updates counted
/// from the run's start (PPO's own curves already count gradient steps on
/// from their init_checkpoint), and a trailing `stage` column. When every
/// stage has finished, the last stage's policy.bin and checkpoint.bin are
/// copied to <output_dir>/.
///
/// Usage: StagedTrainer trainer(load_training_stages(path)); trainer.run();
/// stop() (signal-safe) ends the running stage as LocalTrainer::stop() does
/// (PpoTrainer::stop()) and starts no later stage; run(from_stage) reruns
/// the stages from one on.

#include <yaml-cpp/yaml.h>

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "learner/learning_curve.h"
#include "learner/local_trainer.h"
#include "learner/ppo_trainer.h"

namespace mact::learner {

/// One stage, expanded.
struct TrainingStage {
  std::string name;      ///< letters, digits, '_'
  int index = 0;         ///< position in `stages:`, from 0
  std::string dir;       ///< <output_dir>/<index>_<name>
  YAML::Node effective;  ///< the merged YAML this stage runs (written to dir/config.yaml)
  /// A SAC/MACT stage: `effective` read strictly and validated (LocalTrainer
  /// runs it). A PPO stage: only the fields both trainer configs have
  /// (scenario_path, scenario, train_arrival_mode, seed, env_steps,
  /// num_arenas, eval_every, eval_episodes, progress_seconds, output_dir,
  /// init_checkpoint) are the stage's, the rest TrainerConfig's defaults.
  TrainerConfig config;
  /// Set for a PPO stage (`algorithm: ppo`): `effective` read strictly and
  /// validated (PpoTrainer runs it).
  std::optional<PpoTrainerConfig> ppo;
};

/// A staged config, expanded.
struct StagedTrainingPlan {
  std::string path;        ///< the config file
  std::string output_dir;  ///< the run's folder
  std::vector<TrainingStage> stages;  ///< at least one; all PPO stages or none

  /// Index of the stage called `name`; throws ConfigError listing the names.
  int stage_index(const std::string& name) const;
  /// True when the stages are PPO stages (TrainingStage::ppo set).
  bool runs_ppo() const { return !stages.empty() && stages.front().ppo.has_value(); }
};

/// A staged run's folder holds a final policy only once every stage has
/// finished: remove_final_files deletes policy.bin, policy_last.bin and
/// checkpoint.bin there before the run starts; copy_final_files copies them
/// from the last stage's folder (policy_last.bin when the stage chose its
/// policy.bin, learner/policy_selector.h) and says what it copied.
void remove_final_files(const std::string& output_dir);
std::string copy_final_files(const std::string& stage_dir, const std::string& output_dir);

/// True when the config file (after its `base:` chain) holds a `stages` key.
bool config_file_has_stages(const std::string& path);

/// Reads a staged config: `stages` must be a non-empty list of mappings, each
/// with a unique `name`; every stage's merged config is read strictly and
/// validated (errors name "<path>:stages[k] (<name>)" and the key), with
/// read_ppo_trainer_config when it says `algorithm: ppo`, else with
/// read_trainer_config; a PPO stage beside a SAC/MACT one is an error naming
/// the later stage.
/// `overrides` (a mapping of trainer keys, possibly null) is laid over every
/// stage after its own overlay - mact_train's command-line overrides - except
/// `output_dir` (the run's folder) and `init_checkpoint` (the first stage's).
StagedTrainingPlan load_training_stages(const std::string& path, const YAML::Node& overrides = {});

/// Writes <stage.dir>/config.yaml (the folder must exist): the stage's
/// effective config under a comment naming the stage, `plan_path` and
/// `written_by` (the program writing it). Throws ConfigError naming the file
/// when it cannot be written.
void write_effective_config(const TrainingStage& stage, const std::string& plan_path, int num_stages,
                            const std::string& written_by = "mact_train");

/// Where one stage's rows sit in a staged run's combined curve
/// (<output_dir>/curve.csv): what the stages before it ran.
struct StageCurveOffsets {
  std::int64_t env_steps = 0;
  double wall_seconds = 0.0;  ///< seconds
  std::int64_t updates = 0;

  /// `point`, counted from its stage's start, counted from the run's start.
  CurvePoint shifted(CurvePoint point) const;
};

/// How a stage's own curve.csv counts updates.
enum class StageUpdateCount {
  kFromZero,        ///< from 0 at the stage's start (mact_train: LocalTrainer)
  kFromCheckpoint,  ///< on from its init_checkpoint's update count (mact_learner, PpoTrainer): already the run's
};

/// Appends the rows of one stage's curve (`points`, stage-local counts as
/// read_curve gives them) to `combined` (a CurveWriter made with
/// stage_column), shifted by `offsets`, with `stage` in the stage column.
/// Returns the next stage's offsets: `offsets` plus the last row's env steps
/// and wall seconds, and its updates when they count kFromZero (`offsets`
/// unchanged when `points` is empty).
StageCurveOffsets append_stage_curve(CurveWriter& combined, const std::vector<CurvePoint>& points,
                                     const std::string& stage, const StageCurveOffsets& offsets,
                                     StageUpdateCount updates = StageUpdateCount::kFromZero);

/// How a staged run ended.
struct StagedRunResult {
  bool completed = false;  ///< every stage ran to its env-step budget
  int last_stage = -1;     ///< index of the last stage that ran (-1: none)
  std::int64_t last_stage_env_steps = 0;  ///< env steps that stage ran
};

/// Runs the stages of a plan in one process, one LocalTrainer (PPO stages:
/// PpoTrainer) at a time.
class StagedTrainer {
 public:
  explicit StagedTrainer(StagedTrainingPlan plan);

  /// Runs the stages from `from_stage` (a stage name; empty: the first) to
  /// the last, or until stop(). Starting at stage k > 0 needs stage k-1's
  /// checkpoint.bin and curve.csv on disk (a ConfigError names the missing
  /// file): the combined curve is rebuilt from stages 0..k-1's curves.
  /// `on_point` sees each stage's curve rows (stage-local counts) with the
  /// stage's index.
  StagedRunResult run(const std::string& from_stage = {},
                      const std::function<void(int stage, const CurvePoint&)>& on_point = {});
  /// Signal-safe: ends the running stage after its current step (it writes
  /// its files) and starts no later stage.
  void stop();

  const StagedTrainingPlan& plan() const { return plan_; }

 private:
  StagedTrainingPlan plan_;
  std::atomic<bool> stop_requested_{false};
  std::atomic<LocalTrainer*> current_{nullptr};
  std::atomic<PpoTrainer*> current_ppo_{nullptr};
};

}  // namespace mact::learner
