// The shipped configs (every *.yaml under deploy/configs/) and the rules of
// issue 12, "Config overlays": every file loads with its own reader (trainer,
// PPO, staged, scenario, baselines, cluster, gateway, lab emulator); every
// experiments/*.yaml is an overlay (`base:`) that holds only what it changes
// (no key restates its base's value); no two runs write one folder (trainer
// and PPO output_dir, each staged config's folder and stage folders, a
// cluster's output_dir); and no config starts from another run's output (an
// init_checkpoint under runs/: the start is given with --init-checkpoint).
// The checks are run on scratch files that break each rule, too.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/learner/yaml_scalars.h"
#include <yaml-cpp/yaml.h>

#include "common/baselines/baselines_config.h"
#include "common/sim/scenario_config.h"
#include "common/util/yaml_fields.h"
#include "deploy/tools/cluster_config.h"
#include "gateway/emulator/lab_emulator.h"
#include "gateway/gateway_config.h"
#include "learner/local_trainer.h"
#include "learner/ppo_trainer.h"
#include "learner/training_stages.h"
#include "tests/common/process/process_test_util.h"

namespace mact::learner {
namespace {

namespace fs = std::filesystem;

const char kConfigRoot[] = "deploy/configs";
const char kExperiments[] = "deploy/configs/experiments";

enum class Kind { kTrainer, kPpo, kStaged, kScenario, kBaselines, kCluster, kGateway, kLabEmulator };

const char* to_string(Kind kind) {
  switch (kind) {
    case Kind::kTrainer: return "trainer";
    case Kind::kPpo: return "ppo";
    case Kind::kStaged: return "staged";
    case Kind::kScenario: return "scenario";
    case Kind::kBaselines: return "baselines";
    case Kind::kCluster: return "cluster";
    case Kind::kGateway: return "gateway";
    case Kind::kLabEmulator: return "lab_emulator";
  }
  return "?";
}

// Which reader a config file is for: by its name for the files that are not
// training configs, by its content for training configs (any other file is
// read as a trainer config, so a new kind of file fails until it is named here).
Kind kind_of(const std::string& path) {
  const std::string name = fs::path(path).filename().string();
  if (name == "baselines.yaml") return Kind::kBaselines;
  if (name.rfind("cluster_", 0) == 0) return Kind::kCluster;
  if (name == "gateway.yaml") return Kind::kGateway;
  if (name == "lab_emulator.yaml") return Kind::kLabEmulator;
  if (name.rfind("heldout_layouts", 0) == 0 || name.rfind("scenario_", 0) == 0) return Kind::kScenario;
  if (config_file_has_stages(path)) return Kind::kStaged;
  if (config_file_selects_ppo(path)) return Kind::kPpo;
  return Kind::kTrainer;
}

// Every *.yaml under `root` (recursively), sorted.
std::vector<std::string> yaml_files_under(const std::string& root) {
  std::vector<std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (entry.is_regular_file() && entry.path().extension() == ".yaml") files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

// A folder a run writes, and who writes it ("file" or "file:stages[k] (name)").
struct RunFolder {
  std::string folder;
  std::string owner;
};

// An init_checkpoint a config sets, and who sets it.
struct StartCheckpoint {
  std::string checkpoint;
  std::string owner;
};

// A config file read with its reader: what it writes and where it starts from.
struct LoadedConfig {
  Kind kind = Kind::kTrainer;
  std::vector<RunFolder> folders;
  std::vector<StartCheckpoint> starts;
};

// Reads `path` with the reader of its kind (throws what the reader throws).
LoadedConfig load_config(const std::string& path) {
  LoadedConfig loaded;
  loaded.kind = kind_of(path);
  switch (loaded.kind) {
    case Kind::kTrainer: {
      const TrainerConfig config = load_trainer_config(path);
      loaded.folders.push_back({config.output_dir, path});
      if (!config.init_checkpoint.empty()) loaded.starts.push_back({config.init_checkpoint, path});
      break;
    }
    case Kind::kPpo: {
      const PpoTrainerConfig config = load_ppo_trainer_config(path);
      loaded.folders.push_back({config.output_dir, path});
      if (!config.init_checkpoint.empty()) loaded.starts.push_back({config.init_checkpoint, path});
      break;
    }
    case Kind::kStaged: {
      const StagedTrainingPlan plan = load_training_stages(path);
      loaded.folders.push_back({plan.output_dir, path});
      for (const TrainingStage& stage : plan.stages) {
        const std::string owner = path + ":stages[" + std::to_string(stage.index) + "] (" + stage.name + ")";
        loaded.folders.push_back({stage.config.output_dir, owner});
        // Later stages start from the stage before (the plan's own folder);
        // only the first stage's start comes from the file.
        if (stage.index == 0 && !stage.config.init_checkpoint.empty()) {
          loaded.starts.push_back({stage.config.init_checkpoint, owner});
        }
      }
      break;
    }
    case Kind::kScenario:
      common::load_scenario_config(path);
      break;
    case Kind::kBaselines:
      common::load_baselines_config(path);
      break;
    case Kind::kCluster:
      loaded.folders.push_back({launch::load_cluster_config(path).output_dir, path});
      break;
    case Kind::kGateway:
      gateway::load_gateway_config(path);
      break;
    case Kind::kLabEmulator:
      gateway::load_lab_emulator_config(path);
      break;
  }
  return loaded;
}

// "a/b/" and "./a/b" are the folder "a/b".
std::string normal_folder(const std::string& folder) {
  std::string normal = fs::path(folder).lexically_normal().string();
  while (normal.size() > 1 && normal.back() == '/') normal.pop_back();
  return normal;
}

// One line per folder written by more than one run, naming the runs.
std::vector<std::string> shared_folders(const std::vector<RunFolder>& folders) {
  std::map<std::string, std::vector<std::string>> owners;
  for (const RunFolder& f : folders) owners[normal_folder(f.folder)].push_back(f.owner);
  std::vector<std::string> shared;
  for (const auto& [folder, who] : owners) {
    if (who.size() < 2) continue;
    std::string line = folder + " is written by";
    for (const std::string& owner : who) line += " " + owner;
    shared.push_back(line);
  }
  return shared;
}

// True when `path` lies in a runs/ folder: another run's output.
bool in_runs_folder(const std::string& path) {
  for (const auto& part : fs::path(path).lexically_normal()) {
    if (part == "runs") return true;
  }
  return false;
}

using testing::same_scalar;  // tests/learner/yaml_scalars.h

// Deep equality of two YAML values (maps by key, lists in order).
bool same_value(const YAML::Node& a, const YAML::Node& b) {
  if (a.Type() != b.Type()) return false;
  if (a.IsScalar()) return same_scalar(a.Scalar(), b.Scalar());
  if (a.IsSequence()) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (!same_value(a[i], b[i])) return false;
    }
    return true;
  }
  if (a.IsMap()) {
    if (a.size() != b.size()) return false;
    for (const auto& entry : a) {
      const YAML::Node other = b[entry.first.as<std::string>()];
      if (!other || !same_value(entry.second, other)) return false;
    }
    return true;
  }
  return true;  // both null
}

// Appends the keys of `overlay` whose value is already `base`'s (mappings
// compared key by key, as merge_yaml lays them over; anything else whole).
void restated_keys(const YAML::Node& overlay, const YAML::Node& base, const std::string& where,
                   std::vector<std::string>& restated) {
  for (const auto& entry : overlay) {
    const std::string key = entry.first.as<std::string>();
    if (where.empty() && key == "base") continue;
    const YAML::Node old = base[key];
    if (!old) continue;
    const std::string at = where.empty() ? key : where + "." + key;
    if (entry.second.IsMap() && old.IsMap()) {
      restated_keys(entry.second, old, at, restated);
    } else if (entry.second.IsMap() && old.IsSequence()) {
      // A patch of named entries (`stages:`): each patch against its entry.
      for (const auto& patch : entry.second) {
        const std::string name = patch.first.as<std::string>();
        for (const YAML::Node& item : old) {
          if (item.IsMap() && item["name"] && item["name"].as<std::string>() == name) {
            restated_keys(patch.second, item, at + "." + name, restated);
          }
        }
      }
    } else if (same_value(entry.second, old)) {
      restated.push_back(at);
    }
  }
}

// What keeps `path` from being an overlay that holds only what it changes:
// no `base:`, or keys that restate the base's values.
std::vector<std::string> overlay_problems(const std::string& path) {
  const YAML::Node raw = YAML::LoadFile(path);  // the file itself, not its base chain
  if (!raw.IsMap() || !raw["base"] || !raw["base"].IsScalar()) {
    return {path + ": no `base:` (a full copy); make it an overlay on the file it changes"};
  }
  const std::string base = raw["base"].as<std::string>();
  const YAML::Node base_node = common::load_yaml_file(base);
  std::vector<std::string> restated;
  restated_keys(raw, base_node, "", restated);
  std::vector<std::string> problems;
  for (const std::string& key : restated) problems.push_back(path + ": " + key + " restates " + base + "'s value");
  // A stage list with the base's stage names, in its order, restates those
  // stages: a patch by name (`stages: {stage2: {...}}`) holds only the change.
  if (raw["stages"] && raw["stages"].IsSequence() && base_node["stages"] && base_node["stages"].IsSequence()) {
    const auto names = [](const YAML::Node& list) {
      std::vector<std::string> out;
      for (const YAML::Node& item : list) out.push_back(item.IsMap() && item["name"] ? item["name"].as<std::string>() : "");
      return out;
    };
    if (names(raw["stages"]) == names(base_node["stages"])) {
      problems.push_back(path + ": stages restates " + base +
                         "'s stage list; patch the stages by name (stages: {<name>: {<changed keys>}})");
    }
  }
  return problems;
}

TEST(ExperimentConfigs, EveryConfigLoadsWithItsReader) {
  const std::vector<std::string> files = yaml_files_under(kConfigRoot);
  std::set<Kind> kinds;
  int experiments = 0;
  for (const std::string& path : files) {
    try {
      kinds.insert(load_config(path).kind);
    } catch (const std::exception& e) {
      ADD_FAILURE() << path << ": " << e.what();
    }
    if (fs::path(path).parent_path() == fs::path(kExperiments)) ++experiments;
  }
  // Every reader ran at least once, on the experiments too.
  for (Kind kind : {Kind::kTrainer, Kind::kPpo, Kind::kStaged, Kind::kScenario, Kind::kBaselines,
                    Kind::kCluster, Kind::kGateway, Kind::kLabEmulator}) {
    EXPECT_EQ(kinds.count(kind), 1u) << "no " << to_string(kind) << " config found under " << kConfigRoot;
  }
  EXPECT_GE(experiments, 40) << "experiment configs found under " << kExperiments;
}

TEST(ExperimentConfigs, NoTwoRunsShareAFolderAndNoneStartsFromAnotherRun) {
  std::vector<RunFolder> folders;
  std::vector<StartCheckpoint> starts;
  for (const std::string& path : yaml_files_under(kConfigRoot)) {
    LoadedConfig loaded;
    try {
      loaded = load_config(path);
    } catch (const std::exception&) {
      continue;  // EveryConfigLoadsWithItsReader names it
    }
    folders.insert(folders.end(), loaded.folders.begin(), loaded.folders.end());
    starts.insert(starts.end(), loaded.starts.begin(), loaded.starts.end());
  }
  EXPECT_GE(folders.size(), 40u);
  const std::vector<std::string> shared = shared_folders(folders);
  EXPECT_TRUE(shared.empty()) << "give each config its own output_dir (runs/experiments/<file stem>):\n"
                              << ::testing::PrintToString(shared);
  for (const StartCheckpoint& start : starts) {
    EXPECT_FALSE(in_runs_folder(start.checkpoint))
        << start.owner << ": init_checkpoint " << start.checkpoint
        << " is another run's output; give the start with --init-checkpoint on the command line";
  }
}

TEST(ExperimentConfigs, EveryExperimentIsAnOverlayHoldingOnlyWhatItChanges) {
  int overlays = 0;
  for (const std::string& path : yaml_files_under(kExperiments)) {
    try {
      const std::vector<std::string> problems = overlay_problems(path);
      EXPECT_TRUE(problems.empty()) << ::testing::PrintToString(problems);
      overlays += problems.empty() ? 1 : 0;
    } catch (const std::exception& e) {
      ADD_FAILURE() << path << ": " << e.what();
    }
  }
  EXPECT_GE(overlays, 40);
}

// The checks above, on scratch configs that break each rule: they can fail.
class BrokenConfigs : public ::testing::Test {
 protected:
  std::string write(const std::string& name, const std::string& text) {
    const std::string path = dir_.file(name);
    std::ofstream(path) << text;
    return path;
  }
  static std::string reference_text() {
    return process::testing::read_file(std::string(kConfigRoot) + "/reference_10.yaml");
  }

  process::testing::ScratchDir dir_{"mact_experiment_configs_test"};
};

TEST_F(BrokenConfigs, AFullCopyIsNoOverlay) {
  const std::string copy = write("copy.yaml", reference_text() + "output_dir: " + dir_.file("copy") + "\n");
  ASSERT_NO_THROW(load_config(copy));  // a valid trainer config, only not an overlay
  const std::vector<std::string> problems = overlay_problems(copy);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find("no `base:`"), std::string::npos) << problems[0];

  // With a base, restating the base's values is still a copy: each key named.
  const std::string restating = write("restating.yaml", "base: deploy/configs/reference_10.yaml\n" + reference_text());
  const std::vector<std::string> restated = overlay_problems(restating);
  EXPECT_GE(restated.size(), 20u) << ::testing::PrintToString(restated);
  const auto names = [&](const std::string& key) {
    return std::any_of(restated.begin(), restated.end(),
                       [&](const std::string& p) { return p.find(": " + key + " restates") != std::string::npos; });
  };
  EXPECT_TRUE(names("sac.batch_size"));
  EXPECT_TRUE(names("energy_model.hidden_sizes"));
  EXPECT_TRUE(names("output_dir"));

  // An overlay of what it changes passes.
  const std::string overlay = write("overlay.yaml", "base: deploy/configs/reference_10.yaml\nenv_steps: 123\n"
                                                    "output_dir: " + dir_.file("overlay") + "\nsac:\n  tau: 0.01\n");
  EXPECT_TRUE(overlay_problems(overlay).empty()) << ::testing::PrintToString(overlay_problems(overlay));
}

// A staged overlay that restates its base's stage list (the pre-patch way)
// is found, and so is a stage patch that restates a stage's value.
TEST_F(BrokenConfigs, ARestatedStageListAndARestatingPatchAreFound) {
  const std::string base = "base: deploy/configs/train_10.yaml\noutput_dir: " + dir_.file("staged") + "\n";
  std::string list = base + "stages:\n";
  const YAML::Node stages = common::load_yaml_file("deploy/configs/train_10.yaml")["stages"];
  ASSERT_GE(stages.size(), 2u);
  for (const YAML::Node& stage : stages) list += "  - {name: " + stage["name"].as<std::string>() + ", env_steps: 10}\n";
  const std::vector<std::string> listed = overlay_problems(write("list.yaml", list));
  ASSERT_EQ(listed.size(), 1u) << ::testing::PrintToString(listed);
  EXPECT_NE(listed[0].find("stages restates"), std::string::npos) << listed[0];

  const std::string second = stages[1]["name"].as<std::string>();
  const double tolerance = stages[1]["beta_solver"]["tolerance"].as<double>();
  std::ostringstream patch;
  patch << base << "stages:\n  " << second << ":\n    env_steps: 10\n    beta_solver: {tolerance: " << tolerance
        << "}\n";
  const std::string patch_path = write("patch.yaml", patch.str());
  ASSERT_NO_THROW(load_config(patch_path));
  const std::vector<std::string> restated = overlay_problems(patch_path);
  ASSERT_EQ(restated.size(), 1u) << ::testing::PrintToString(restated);
  EXPECT_NE(restated[0].find("stages." + second + ".beta_solver.tolerance restates"), std::string::npos)
      << restated[0];
  // The patch of what it changes passes.
  const std::string good = write("good.yaml", base + "stages:\n  " + second + ": {env_steps: 10}\n");
  EXPECT_TRUE(overlay_problems(good).empty()) << ::testing::PrintToString(overlay_problems(good));
}

TEST_F(BrokenConfigs, ASharedFolderAndAStartInRunsAreFound) {
  const std::string base = "base: deploy/configs/reference_10.yaml\n";
  const std::string shared_dir = dir_.file("shared");
  const std::string a = write("a.yaml", base + "output_dir: " + shared_dir + "\n");
  const std::string b = write("b.yaml", base + "output_dir: " + shared_dir + "/\n");
  // A staged config whose first stage folder is another config's output_dir.
  const std::string staged =
      write("staged.yaml", base + "output_dir: " + dir_.file("staged") + "\nstages:\n  - name: a\n  - name: b\n");
  const std::string c = write("c.yaml", base + "output_dir: " + dir_.file("staged") + "/0_a\n");
  const std::string d = write("d.yaml", base + "output_dir: " + dir_.file("d") + "\n");

  std::vector<RunFolder> folders;
  for (const std::string& path : {a, b, staged, c, d}) {
    const LoadedConfig loaded = load_config(path);
    folders.insert(folders.end(), loaded.folders.begin(), loaded.folders.end());
  }
  EXPECT_EQ(load_config(staged).kind, Kind::kStaged);
  EXPECT_EQ(folders.size(), 7u);  // a, b, staged + its 2 stages, c, d
  const std::vector<std::string> shared = shared_folders(folders);
  ASSERT_EQ(shared.size(), 2u) << ::testing::PrintToString(shared);
  EXPECT_NE(shared[0].find(a), std::string::npos);
  EXPECT_NE(shared[0].find(b), std::string::npos);
  EXPECT_NE(shared[1].find(c), std::string::npos);
  EXPECT_NE(shared[1].find("staged.yaml:stages[0] (a)"), std::string::npos) << shared[1];

  const std::string finetune = write("finetune.yaml", base + "output_dir: " + dir_.file("f") +
                                                          "\ninit_checkpoint: runs/long/10_mact_s1/checkpoint.bin\n");
  const LoadedConfig loaded = load_config(finetune);
  ASSERT_EQ(loaded.starts.size(), 1u);
  EXPECT_TRUE(in_runs_folder(loaded.starts[0].checkpoint));
  EXPECT_TRUE(in_runs_folder("./runs/../runs/x/checkpoint.bin"));
  EXPECT_FALSE(in_runs_folder(dir_.file("start.bin")));
  EXPECT_FALSE(in_runs_folder("docs/results/stage1/checkpoint.bin"));
}

}  // namespace
}  // namespace mact::learner
