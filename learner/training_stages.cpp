#include "learner/training_stages.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <filesystem>
#include <fstream>

#include "common/util/config_error.h"
#include "common/util/yaml_fields.h"
#include "learner/policy_selector.h"

namespace mact::learner {

namespace {

bool valid_stage_name(const std::string& name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](char ch) {
    return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_';
  });
}

std::string scalar_string(const YAML::Node& node, const std::string& context) {
  if (!node.IsScalar()) throw common::ConfigError(context + ": must be a string");
  return node.Scalar();
}

// A stage runs PPO when its effective config says `algorithm: ppo`; anything
// else (no key, sac, mact, a bad value) is read_trainer_config's to judge.
bool selects_ppo(const YAML::Node& effective) {
  const YAML::Node algorithm = effective["algorithm"];
  return algorithm && algorithm.IsScalar() && algorithm.Scalar() == "ppo";
}

std::string algorithm_of(const YAML::Node& effective) {
  const YAML::Node algorithm = effective["algorithm"];
  return algorithm && algorithm.IsScalar() ? algorithm.Scalar() : to_string(TrainerConfig{}.algorithm);
}

// The fields a PPO stage shares with a SAC/MACT one (TrainingStage::config).
TrainerConfig shared_fields(const PpoTrainerConfig& ppo) {
  TrainerConfig config;
  config.scenario_path = ppo.scenario_path;
  config.scenario = ppo.scenario;
  config.train_arrival_mode = ppo.train_arrival_mode;
  config.seed = ppo.seed;
  config.env_steps = ppo.env_steps;
  config.num_arenas = ppo.num_arenas;
  config.eval_every = ppo.eval_every;
  config.eval_episodes = ppo.eval_episodes;
  config.progress_seconds = ppo.progress_seconds;
  config.output_dir = ppo.output_dir;
  config.init_checkpoint = ppo.init_checkpoint;
  return config;
}

// Runs one stage's trainer, stoppable through `current` while it runs.
template <typename Trainer>
void run_stoppable(Trainer& trainer, std::atomic<Trainer*>& current, const std::atomic<bool>& stop_requested,
                   const std::function<void()>& before_run, const std::function<void(const CurvePoint&)>& on_point) {
  current.store(&trainer);
  if (stop_requested.load()) trainer.stop();
  before_run();
  trainer.run(on_point);
  current.store(nullptr);
}

}  // namespace

void write_effective_config(const TrainingStage& stage, const std::string& plan_path, int num_stages,
                            const std::string& written_by) {
  const std::string path = stage.dir + "/config.yaml";
  std::ofstream file(path, std::ios::trunc);
  if (!file) throw common::ConfigError(path + ": cannot open for writing");
  YAML::Emitter out;
  out << stage.effective;
  file << "# The effective config of stage " << stage.index + 1 << " of " << num_stages << " ('"
       << stage.name << "') of " << plan_path << ",\n"
       << "# written by " << written_by << "; runs this stage alone: mact_train -c " << path << "\n"
       << out.c_str() << '\n';
  if (!file) throw common::ConfigError(path + ": write failed");
}

CurvePoint StageCurveOffsets::shifted(CurvePoint point) const {
  point.env_steps += env_steps;
  point.wall_seconds += wall_seconds;
  point.updates += updates;
  return point;
}

StageCurveOffsets append_stage_curve(CurveWriter& combined, const std::vector<CurvePoint>& points,
                                     const std::string& stage, const StageCurveOffsets& offsets,
                                     StageUpdateCount updates) {
  for (const CurvePoint& p : points) combined.write(offsets.shifted(p), stage);
  StageCurveOffsets next = offsets;
  if (points.empty()) return next;
  next.env_steps += points.back().env_steps;
  next.wall_seconds += points.back().wall_seconds;
  if (updates == StageUpdateCount::kFromZero) next.updates += points.back().updates;
  return next;
}

int StagedTrainingPlan::stage_index(const std::string& name) const {
  std::string names;
  for (const TrainingStage& stage : stages) {
    if (stage.name == name) return stage.index;
    names += (names.empty() ? "" : ", ") + stage.name;
  }
  throw common::ConfigError(path + ": no stage named '" + name + "' (stages: " + names + ")");
}

bool config_file_has_stages(const std::string& path) {
  const YAML::Node root = common::load_yaml_file(path);
  return root.IsMap() && root["stages"];
}

StagedTrainingPlan load_training_stages(const std::string& path, const YAML::Node& overrides) {
  const YAML::Node root = common::load_yaml_file(path);
  if (!root.IsMap()) throw common::ConfigError(path + ": expected a mapping of key: value");
  const YAML::Node list = root["stages"];
  if (!list || !list.IsSequence() || list.size() == 0) {
    throw common::ConfigError(path + ".stages: must be a non-empty list of stages (mappings: name, then "
                              "the keys the stage changes)");
  }
  YAML::Node shared = YAML::Clone(root);
  shared.remove("stages");

  YAML::Node run_overrides =
      overrides && overrides.IsMap() ? YAML::Clone(overrides) : YAML::Node(YAML::NodeType::Map);
  StagedTrainingPlan plan;
  plan.path = path;
  plan.output_dir = TrainerConfig{}.output_dir;
  if (shared["output_dir"]) plan.output_dir = scalar_string(shared["output_dir"], path + ".output_dir");
  if (run_overrides["output_dir"]) {
    plan.output_dir = scalar_string(run_overrides["output_dir"], "output_dir (override)");
    run_overrides.remove("output_dir");
  }
  if (plan.output_dir.empty()) throw common::ConfigError(path + ".output_dir: must be a non-empty path");
  std::string first_init_checkpoint;
  if (run_overrides["init_checkpoint"]) {
    first_init_checkpoint = scalar_string(run_overrides["init_checkpoint"], "init_checkpoint (override)");
    run_overrides.remove("init_checkpoint");
  }

  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node stage_node = list[i];
    const int k = static_cast<int>(i);
    std::string where = path + ":stages[" + std::to_string(k) + "]";
    if (!stage_node.IsMap()) {
      throw common::ConfigError(where + ": must be a mapping (name, then the keys the stage changes)");
    }
    if (!stage_node["name"]) throw common::ConfigError(where + ".name: required (letters, digits, '_')");
    const std::string name = scalar_string(stage_node["name"], where + ".name");
    if (!valid_stage_name(name)) {
      throw common::ConfigError(where + ".name = '" + name + "': only letters, digits and '_'");
    }
    for (const TrainingStage& earlier : plan.stages) {
      if (earlier.name == name) {
        throw common::ConfigError(where + ".name = '" + name + "': stages[" + std::to_string(earlier.index) +
                                  "] has that name too (names must be unique)");
      }
    }
    where += " (" + name + ")";
    if (stage_node["output_dir"]) {
      throw common::ConfigError(where + ".output_dir: a stage writes into <output_dir>/" + std::to_string(k) +
                                "_" + name + "; set output_dir once, outside the stages");
    }
    if (stage_node["stages"] || stage_node["base"]) {
      throw common::ConfigError(where + (stage_node["stages"] ? ".stages" : ".base") +
                                ": not allowed inside a stage");
    }
    if (k > 0 && stage_node["init_checkpoint"]) {
      throw common::ConfigError(where + ".init_checkpoint: only the first stage may set it; stage " +
                                std::to_string(k) + " starts from stage " + std::to_string(k - 1) +
                                "'s checkpoint.bin");
    }

    // Which state of the previous stage this one starts from: its last
    // (checkpoint.bin) or its best on the validation seeds (checkpoint_best.bin).
    std::string start_from = "last";
    if (stage_node["start_from"]) {
      if (k == 0) {
        throw common::ConfigError(where + ".start_from: the first stage has no earlier stage to start from "
                                  "(init_checkpoint sets its start)");
      }
      start_from = scalar_string(stage_node["start_from"], where + ".start_from");
      if (start_from != "last" && start_from != "best") {
        throw common::ConfigError(where + ".start_from = '" + start_from + "': last or best");
      }
      const TrainingStage& previous = plan.stages.back();
      if (start_from == "best" && (previous.ppo || !previous.config.select_policy.enabled())) {
        throw common::ConfigError(where + ".start_from = 'best': stage " + std::to_string(k - 1) + " (" +
                                  previous.name + ") chooses no best state (it needs "
                                  "select_policy.validation_episodes > 0" + (previous.ppo ? ", not PPO)" : ")"));
      }
    }

    TrainingStage stage;
    stage.name = name;
    stage.index = k;
    stage.dir = plan.output_dir + "/" + std::to_string(k) + "_" + name;
    YAML::Node overlay = YAML::Clone(stage_node);
    overlay.remove("name");
    overlay.remove("start_from");
    stage.effective = YAML::Clone(shared);
    common::merge_yaml(stage.effective, overlay);
    common::merge_yaml(stage.effective, run_overrides);
    stage.effective["output_dir"] = stage.dir;
    if (k > 0) {
      stage.effective["init_checkpoint"] =
          plan.stages.back().dir + "/" + (start_from == "best" ? kBestCheckpointFile : "checkpoint.bin");
    } else if (!first_init_checkpoint.empty()) {
      stage.effective["init_checkpoint"] = first_init_checkpoint;
    }
    const bool ppo = selects_ppo(stage.effective);
    if (k > 0 && ppo != plan.stages.front().ppo.has_value()) {
      const TrainingStage& first = plan.stages.front();
      throw common::ConfigError(where + ".algorithm = '" + algorithm_of(stage.effective) + "': stage 0 (" +
                                first.name + ") runs " + (first.ppo ? "ppo" : algorithm_of(first.effective)) +
                                "; the stages of one file are all PPO stages or none (a PPO checkpoint "
                                "does not start SAC or MACT, nor the other way round)");
    }
    try {
      if (ppo) {
        stage.ppo = read_ppo_trainer_config(stage.effective, where);
        stage.config = shared_fields(*stage.ppo);
      } else {
        stage.config = read_trainer_config(stage.effective, where);
      }
    } catch (const common::ConfigError& e) {
      // Range checks name "trainer.<field>" (or the scenario file): say which stage.
      const std::string message = e.what();
      if (message.find(where) != std::string::npos) throw;
      throw common::ConfigError(where + ": " + message);
    }
    plan.stages.push_back(std::move(stage));
  }
  return plan;
}

StagedTrainer::StagedTrainer(StagedTrainingPlan plan) : plan_(std::move(plan)) {
  if (plan_.stages.empty()) throw common::ConfigError(plan_.path + ".stages: no stages");
}

void StagedTrainer::stop() {
  stop_requested_.store(true);
  if (LocalTrainer* trainer = current_.load()) trainer->stop();
  if (PpoTrainer* trainer = current_ppo_.load()) trainer->stop();
}

StagedRunResult StagedTrainer::run(const std::string& from_stage,
                                   const std::function<void(int stage, const CurvePoint&)>& on_point) {
  namespace fs = std::filesystem;
  const int num_stages = static_cast<int>(plan_.stages.size());
  const int first = from_stage.empty() ? 0 : plan_.stage_index(from_stage);
  // LocalTrainer's curve counts updates from 0 in every stage; PpoTrainer's
  // goes on from its init_checkpoint's gradient steps.
  const StageUpdateCount update_count =
      plan_.runs_ppo() ? StageUpdateCount::kFromCheckpoint : StageUpdateCount::kFromZero;

  // Everything a resumed run needs is checked before the combined curve is rewritten.
  std::vector<std::vector<CurvePoint>> earlier_curves;
  for (int k = 0; k < first; ++k) {
    earlier_curves.push_back(read_curve(plan_.stages[static_cast<std::size_t>(k)].dir + "/curve.csv"));
  }
  if (first > 0) {
    const std::string& checkpoint = plan_.stages[static_cast<std::size_t>(first)].config.init_checkpoint;
    if (!fs::exists(checkpoint)) {
      throw common::ConfigError(checkpoint + ": no checkpoint of stage '" +
                                plan_.stages[static_cast<std::size_t>(first - 1)].name +
                                "' to start stage '" + from_stage + "' from");
    }
  }

  fs::create_directories(plan_.output_dir);
  // The run's folder holds a final policy only once every stage has finished.
  remove_final_files(plan_.output_dir);
  CurveWriter curve(plan_.output_dir + "/curve.csv", false, true);

  StageCurveOffsets offsets;
  for (int k = 0; k < first; ++k) {
    offsets = append_stage_curve(curve, earlier_curves[static_cast<std::size_t>(k)],
                                 plan_.stages[static_cast<std::size_t>(k)].name, offsets, update_count);
  }
  const auto start = std::chrono::steady_clock::now();
  const double resumed_wall = offsets.wall_seconds;

  StagedRunResult result;
  for (int k = first; k < num_stages && !stop_requested_.load(); ++k) {
    const TrainingStage& stage = plan_.stages[static_cast<std::size_t>(k)];
    fs::create_directories(stage.dir);
    write_effective_config(stage, plan_.path, num_stages);
    spdlog::info("stage {} of {}: '{}', {} env steps into {}/{}", k + 1, num_stages, stage.name,
                 stage.config.env_steps, stage.dir,
                 stage.config.init_checkpoint.empty() ? "" : ", from " + stage.config.init_checkpoint);
    StageCurveOffsets stage_offsets = offsets;
    const auto set_wall_offset = [&] {
      stage_offsets.wall_seconds =
          resumed_wall + std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    CurvePoint last;
    const auto record = [&](const CurvePoint& p) {
      last = p;
      curve.write(stage_offsets.shifted(p), stage.name);
      if (on_point) on_point(k, p);
    };
    if (stage.ppo) {
      PpoTrainer trainer(*stage.ppo);
      run_stoppable(trainer, current_ppo_, stop_requested_, set_wall_offset, record);
    } else {
      LocalTrainer trainer(stage.config);
      run_stoppable(trainer, current_, stop_requested_, set_wall_offset, record);
    }
    result.last_stage = k;
    result.last_stage_env_steps = last.env_steps;
    offsets.env_steps += last.env_steps;
    if (update_count == StageUpdateCount::kFromZero) offsets.updates += last.updates;
    if (last.env_steps < stage.config.env_steps) break;  // stopped inside this stage
  }

  const TrainingStage& final_stage = plan_.stages.back();
  result.completed =
      result.last_stage == num_stages - 1 && result.last_stage_env_steps >= final_stage.config.env_steps;
  if (result.completed) {
    const std::string copied = copy_final_files(final_stage.dir, plan_.output_dir);
    spdlog::info("all {} stages done: {} env steps; wrote {}/curve.csv and copied stage '{}''s {} there",
                 num_stages, offsets.env_steps, plan_.output_dir, final_stage.name, copied);
  }
  return result;
}

void remove_final_files(const std::string& output_dir) {
  namespace fs = std::filesystem;
  std::error_code ignored;
  for (const char* file : {"policy.bin", kLastPolicyFile, "checkpoint.bin"}) fs::remove(output_dir + "/" + file, ignored);
}

std::string copy_final_files(const std::string& stage_dir, const std::string& output_dir) {
  namespace fs = std::filesystem;
  fs::copy_file(stage_dir + "/policy.bin", output_dir + "/policy.bin", fs::copy_options::overwrite_existing);
  fs::copy_file(stage_dir + "/checkpoint.bin", output_dir + "/checkpoint.bin", fs::copy_options::overwrite_existing);
  // With policy selection on (learner/policy_selector.h) policy.bin is the
  // chosen policy and policy_last.bin the last.
  const std::string last = std::string("/") + kLastPolicyFile;
  if (!fs::exists(stage_dir + last)) return "policy.bin, checkpoint.bin";
  fs::copy_file(stage_dir + last, output_dir + last, fs::copy_options::overwrite_existing);
  return "policy.bin (chosen on the validation seeds), policy_last.bin, checkpoint.bin";
}

}  // namespace mact::learner
