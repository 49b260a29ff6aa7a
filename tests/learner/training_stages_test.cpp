// Staged training configs (learner/training_stages.h): how `stages:` is read
// and checked, and that deploy/configs/experiments/recipe_10.yaml is the
// measured two-config recipe it replaces, key by key.
#include <cmath>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "tests/learner/yaml_scalars.h"

#include "common/util/config_error.h"
#include "common/util/yaml_fields.h"
#include "learner/training_stages.h"
#include "tests/common/process/process_test_util.h"

namespace mact::learner {
namespace {

using testing::same_scalar;  // tests/learner/yaml_scalars.h

// Appends to `differences` every place where the trees differ, skipping the
// top-level keys in `skip`.
void compare_trees(const YAML::Node& a, const YAML::Node& b, const std::string& where,
                   const std::vector<std::string>& skip, std::vector<std::string>& differences) {
  if (a.Type() != b.Type()) {
    differences.push_back(where + ": node types differ");
    return;
  }
  if (a.IsScalar()) {
    if (!same_scalar(a.Scalar(), b.Scalar())) differences.push_back(where + ": " + a.Scalar() + " vs " + b.Scalar());
  } else if (a.IsSequence()) {
    if (a.size() != b.size()) {
      differences.push_back(where + ": lists of different lengths");
      return;
    }
    for (std::size_t i = 0; i < a.size(); ++i) {
      compare_trees(a[i], b[i], where + "[" + std::to_string(i) + "]", {}, differences);
    }
  } else if (a.IsMap()) {
    auto skipped = [&](const std::string& key) { return std::find(skip.begin(), skip.end(), key) != skip.end(); };
    for (const auto& entry : a) {
      const std::string key = entry.first.as<std::string>();
      if (skipped(key)) continue;
      if (!b[key]) {
        differences.push_back(where + "." + key + ": only in the first");
        continue;
      }
      compare_trees(entry.second, b[key], where + "." + key, {}, differences);
    }
    for (const auto& entry : b) {
      const std::string key = entry.first.as<std::string>();
      if (!skipped(key) && !a[key]) differences.push_back(where + "." + key + ": only in the second");
    }
  }
}

// Where stage k of two staged configs differs, leaving out the paths that
// follow each config's own folder (output_dir, init_checkpoint).
std::vector<std::string> stage_differences(const StagedTrainingPlan& a, const StagedTrainingPlan& b, std::size_t k,
                                           bool skip_service = false) {
  std::vector<std::string> differences;
  std::vector<std::string> skip = {"output_dir", "init_checkpoint"};
  if (skip_service) skip.push_back("service");
  compare_trees(a.stages[k].effective, b.stages[k].effective, a.stages[k].name, skip, differences);
  return differences;
}

TEST(TrainingStagesTest, RecipeTenStagesAreTheTwoMeasuredConfigs) {
  const StagedTrainingPlan plan = load_training_stages("deploy/configs/experiments/recipe_10.yaml");
  ASSERT_EQ(plan.stages.size(), 2u);
  EXPECT_EQ(plan.stages[0].name, "stage1");
  EXPECT_EQ(plan.stages[1].name, "stage2");
  const char* old_files[] = {"deploy/configs/experiments/train_10_tolerance_2e-5_slot_guard.yaml",
                             "deploy/configs/experiments/finetune_10_stage2_tolerance_3e-6_slot_guard.yaml"};
  for (std::size_t k = 0; k < 2; ++k) {
    std::vector<std::string> differences;
    compare_trees(plan.stages[k].effective, common::load_yaml_file(old_files[k]), plan.stages[k].name,
                  {"output_dir", "init_checkpoint"}, differences);
    EXPECT_TRUE(differences.empty()) << old_files[k] << ": " << ::testing::PrintToString(differences);
  }
  // The comparison can fail: reference_10.yaml itself is not stage 1.
  std::vector<std::string> differences;
  compare_trees(plan.stages[0].effective, common::load_yaml_file("deploy/configs/reference_10.yaml"), "reference_10",
                {"output_dir", "init_checkpoint"}, differences);
  EXPECT_GE(differences.size(), 3u) << ::testing::PrintToString(differences);

  // The numbers that make the recipe, as read by the trainer.
  const TrainerConfig& first = plan.stages[0].config;
  const TrainerConfig& second = plan.stages[1].config;
  EXPECT_EQ(first.env_steps, 600'000);
  EXPECT_EQ(second.env_steps, 300'000);
  EXPECT_EQ(first.beta_solver.tolerance, 2.0e-5f);
  EXPECT_EQ(second.beta_solver.tolerance, 3.0e-6f);
  ASSERT_TRUE(second.mixup.max_slot_jump);
  EXPECT_EQ(*second.mixup.max_slot_jump, 0.25f);
  EXPECT_EQ(second.warmup_env_steps, 0);
  EXPECT_EQ(second.train_arrival_mode, common::ArrivalMode::kStop);
  EXPECT_EQ(first.output_dir, "runs/experiments/recipe_10/0_stage1");
  EXPECT_TRUE(first.init_checkpoint.empty());
  EXPECT_EQ(second.init_checkpoint, "runs/experiments/recipe_10/0_stage1/checkpoint.bin");
}

// Table 1 as one config per method (deploy/configs/table1/): each stage is the
// run behind the table - the old config file with the command line's
// overrides - key by key, except output_dir and init_checkpoint.
struct Table1Stage {
  std::string old_file;
  std::vector<std::pair<std::string, std::string>> command_line;  // e.g. -a sac, -n 600000
};

void expect_stages_are(const std::string& path, const std::vector<Table1Stage>& old_runs) {
  const StagedTrainingPlan plan = load_training_stages(path);
  ASSERT_EQ(plan.stages.size(), old_runs.size()) << path;
  for (std::size_t k = 0; k < old_runs.size(); ++k) {
    YAML::Node old = common::load_yaml_file(old_runs[k].old_file);
    for (const auto& [key, value] : old_runs[k].command_line) old[key] = value;
    std::vector<std::string> differences;
    compare_trees(plan.stages[k].effective, old, path + ":" + plan.stages[k].name,
                  {"output_dir", "init_checkpoint"}, differences);
    EXPECT_TRUE(differences.empty()) << old_runs[k].old_file << ": " << ::testing::PrintToString(differences);
    if (k > 0) {
      EXPECT_EQ(plan.stages[k].config.init_checkpoint, plan.stages[k - 1].dir + "/checkpoint.bin");
    }
  }
}

TEST(TrainingStagesTest, TableOneIsOneConfigPerMethod) {
  const std::string e = "deploy/configs/experiments/";
  const Table1Stage mact_first{e + "train_10_tolerance_2e-5.yaml", {}};
  expect_stages_are("deploy/configs/table1/mact_10.yaml",
                    {mact_first, {e + "finetune_10_stage2_tolerance_3e-6_slot_guard.yaml", {}}});
  expect_stages_are("deploy/configs/table1/mact_5.yaml",
                    {mact_first, {e + "finetune_5_stage2_tolerance_3e-6_slot_guard.yaml", {}}});
  // SAC: run_learning.sh's line (reference config, -a sac, 600k), then the
  // second stage with -a sac (300k on both scenarios).
  const Table1Stage sac_first{"deploy/configs/reference_10.yaml", {{"algorithm", "sac"}, {"env_steps", "600000"}}};
  expect_stages_are("deploy/configs/table1/sac_10.yaml",
                    {sac_first, {e + "finetune_10_stage2.yaml", {{"algorithm", "sac"}}}});
  expect_stages_are("deploy/configs/table1/sac_5.yaml",
                    {sac_first, {e + "finetune_5_stage2.yaml", {{"algorithm", "sac"}, {"env_steps", "300000"}}}});
  // The check can fail: MACT's stage 2 is not SAC's.
  YAML::Node sac_second = common::load_yaml_file(e + "finetune_10_stage2.yaml");
  std::vector<std::string> differences;
  compare_trees(load_training_stages("deploy/configs/table1/mact_10.yaml").stages[1].effective, sac_second, "mact",
                {"output_dir", "init_checkpoint"}, differences);
  EXPECT_GE(differences.size(), 2u) << ::testing::PrintToString(differences);
}

// Table 1's PPO rows as one config each (deploy/configs/table1/ppo_*.yaml):
// section 5's run_learning.sh line (train_ppo_10.yaml, -a ppo, -n 600000), then
// section 10's second stage with the entropy bonus from that checkpoint (the
// 5-agent one with -n 300000), read by the PPO reader.
TEST(TrainingStagesTest, TableOnePpoIsOneConfigPerScenario) {
  const std::string e = "deploy/configs/experiments/";
  const Table1Stage ppo_first{"deploy/configs/train_ppo_10.yaml", {{"algorithm", "ppo"}, {"env_steps", "600000"}}};
  expect_stages_are("deploy/configs/table1/ppo_10.yaml",
                    {ppo_first, {e + "finetune_ppo_10_stage2_entropy_0.01.yaml", {}}});
  expect_stages_are("deploy/configs/table1/ppo_5.yaml",
                    {ppo_first, {e + "finetune_ppo_5_stage2_entropy_0.01.yaml", {{"env_steps", "300000"}}}});

  for (const std::string n : {"10", "5"}) {
    const StagedTrainingPlan plan = load_training_stages("deploy/configs/table1/ppo_" + n + ".yaml");
    ASSERT_TRUE(plan.runs_ppo()) << n;
    ASSERT_EQ(plan.stages.size(), 2u) << n;
    ASSERT_TRUE(plan.stages[0].ppo && plan.stages[1].ppo) << n;
    const PpoTrainerConfig& first = *plan.stages[0].ppo;
    const PpoTrainerConfig& second = *plan.stages[1].ppo;
    EXPECT_EQ(first.env_steps, 600'000) << n;
    EXPECT_EQ(second.env_steps, 300'000) << n;
    EXPECT_EQ(first.scenario.agents.num_agents, 10) << n;
    EXPECT_EQ(second.scenario.agents.num_agents, n == "10" ? 10 : 5);
    EXPECT_EQ(second.scenario_path, "deploy/configs/experiments/scenario_" + n + "_stage2.yaml");
    EXPECT_EQ(first.train_arrival_mode, common::ArrivalMode::kContinue) << n;
    EXPECT_EQ(second.train_arrival_mode, common::ArrivalMode::kStop) << n;
    EXPECT_EQ(first.ppo.entropy_coef, 0.0f) << n;
    EXPECT_EQ(second.ppo.entropy_coef, 0.01f) << n;
    EXPECT_TRUE(first.init_checkpoint.empty()) << n;
    EXPECT_EQ(second.init_checkpoint, "runs/table1/" + n + "_ppo/0_stage1/checkpoint.bin");
    EXPECT_EQ(second.output_dir, "runs/table1/" + n + "_ppo/1_stage2");
    // The fields both trainers have, for code that reads any stage (mact_train's messages).
    EXPECT_EQ(plan.stages[1].config.env_steps, second.env_steps) << n;
    EXPECT_EQ(plan.stages[1].config.init_checkpoint, second.init_checkpoint) << n;
    EXPECT_EQ(plan.stages[1].config.output_dir, second.output_dir) << n;
  }
  // The check can fail: the second stage without the entropy bonus is not Table 1's.
  YAML::Node without_bonus = common::load_yaml_file(e + "finetune_ppo_10_stage2.yaml");
  std::vector<std::string> differences;
  compare_trees(load_training_stages("deploy/configs/table1/ppo_10.yaml").stages[1].effective, without_bonus,
                "ppo_10", {"output_dir", "init_checkpoint"}, differences);
  EXPECT_EQ(differences.size(), 1u) << ::testing::PrintToString(differences);
  EXPECT_FALSE(load_training_stages("deploy/configs/table1/sac_10.yaml").runs_ppo());
}

// train_5.yaml's first stage IS train_10.yaml's (on 10 agents): the same keys,
// so the same run for a seed (docs/RESULTS.md section 14 reuses it); likewise
// for the relative-tolerance experiments (section 14b).
TEST(TrainingStagesTest, FiveAgentRecipeSharesTheTenAgentFirstStage) {
  const std::string e = "deploy/configs/experiments/";
  const std::vector<std::pair<std::string, std::string>> pairs = {
      {"deploy/configs/train_10.yaml", "deploy/configs/train_5.yaml"},
      {e + "train_10_relative_tolerance_0.3.yaml", e + "train_5_relative_tolerance_0.3.yaml"}};
  for (const auto& [ten_file, five_file] : pairs) {
    const StagedTrainingPlan ten = load_training_stages(ten_file);
    const StagedTrainingPlan five = load_training_stages(five_file);
    const std::vector<std::string> first = stage_differences(five, ten, 0);
    EXPECT_TRUE(first.empty()) << five_file << ": " << ::testing::PrintToString(first);
    const std::vector<std::string> second = stage_differences(five, ten, 1);
    EXPECT_EQ(second.size(), 1u) << five_file << ": " << ::testing::PrintToString(second);  // the scenario
  }
}

// How the service hands the steps over: the keys the cluster's configs set.
struct HandOver {
  int chunk_length;
  int staging_high_water;
  int policy_every;
  double env_steps_per_policy;
  double rate_error_buffer;
  double update_count_period;
  double beta_period;
};

void expect_hand_over(const common::dds::ServiceConfig& service, const HandOver& expected, const std::string& what) {
  EXPECT_EQ(service.chunk_length, expected.chunk_length) << what;
  EXPECT_EQ(service.staging_high_water, expected.staging_high_water) << what;
  EXPECT_EQ(service.policy_every, expected.policy_every) << what;
  EXPECT_EQ(service.env_steps_per_policy, expected.env_steps_per_policy) << what;
  EXPECT_EQ(service.rate_error_buffer, expected.rate_error_buffer) << what;
  EXPECT_EQ(service.update_count_period, expected.update_count_period) << what;
  EXPECT_EQ(service.beta_period, expected.beta_period) << what;
}

// The cluster's recipe (train_10_cluster.yaml, what cluster_10.yaml's processes
// read) is train_10.yaml's learning recipe unchanged plus the service's
// hand-over: every step its own chunk, free-running actors behind a staging
// mark of 64 chunks, a rate band of 20 updates, the policy (every 50 updates,
// unpaced), the update count and beta at the service's defaults
// (docs/RESULTS.md sections 27, 37 and 38).
TEST(TrainingStagesTest, ClusterRecipeIsTheTenAgentRecipeWithAFreeRunningOneStepHandOver) {
  const StagedTrainingPlan ten = load_training_stages("deploy/configs/train_10.yaml");
  const StagedTrainingPlan cluster = load_training_stages("deploy/configs/train_10_cluster.yaml");
  ASSERT_EQ(cluster.stages.size(), 2u);
  const common::dds::ServiceConfig defaults;
  expect_hand_over(defaults, {50, 256, 50, 0.0, 500.0, 0.0, 1.0}, "the service's defaults");
  for (std::size_t k = 0; k < 2; ++k) {
    const std::vector<std::string> learning = stage_differences(cluster, ten, k, true);
    EXPECT_TRUE(learning.empty()) << ::testing::PrintToString(learning);
    const std::vector<std::string> all = stage_differences(cluster, ten, k);
    ASSERT_EQ(all.size(), 1u) << ::testing::PrintToString(all);
    EXPECT_NE(all[0].find("service"), std::string::npos) << all[0];
    EXPECT_EQ(cluster.stages[k].config.updates_per_env_step, 1.0);
    expect_hand_over(cluster.stages[k].config.service, {1, 64, 50, 0.0, 20.0, 0.0, 1.0}, cluster.stages[k].name);
    EXPECT_EQ(cluster.stages[k].config.service.stats_period, defaults.stats_period);
    expect_hand_over(ten.stages[k].config.service, {50, 256, 50, 0.0, 500.0, 0.0, 1.0}, "train_10.yaml");
  }
  EXPECT_EQ(cluster.stages[0].config.sac.actor_learning_rate, 3.0e-4f);
  EXPECT_EQ(cluster.stages[1].config.init_checkpoint, "runs/train_10_cluster/0_stage1/checkpoint.bin");
}

// The cluster's hand-over of sections 32-37 (an experiment now): the actors
// clocked as one process steps - a policy per step of both 2-arena actors (4
// updates, at one update per env step), one step of an actor's arenas per
// version, a rate band of 1 update, the update count and beta at 100-200 Hz -
// the rest of the recipe the same. And one actor of 4 arenas on it (section
// 35): 4 env steps per version, one key more.
TEST(TrainingStagesTest, ClockedClusterRecipeChangesOnlyTheClock) {
  const StagedTrainingPlan cluster = load_training_stages("deploy/configs/train_10_cluster.yaml");
  const StagedTrainingPlan clocked =
      load_training_stages("deploy/configs/experiments/train_10_cluster_clocked.yaml");
  const StagedTrainingPlan one_actor =
      load_training_stages("deploy/configs/experiments/train_10_cluster_one_actor.yaml");
  ASSERT_EQ(clocked.stages.size(), 2u);
  ASSERT_EQ(one_actor.stages.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    const std::vector<std::string> learning = stage_differences(clocked, cluster, k, true);
    EXPECT_TRUE(learning.empty()) << ::testing::PrintToString(learning);
    EXPECT_EQ(clocked.stages[k].config.updates_per_env_step, 1.0);
    expect_hand_over(clocked.stages[k].config.service, {1, 64, 4, 2.0, 1.0, 0.01, 0.005}, "clocked");
    const std::vector<std::string> one = stage_differences(one_actor, clocked, k);
    ASSERT_EQ(one.size(), 1u) << ::testing::PrintToString(one);
    expect_hand_over(one_actor.stages[k].config.service, {1, 64, 4, 4.0, 1.0, 0.01, 0.005}, "one actor");
  }
}

// The cluster's recipe until section 27 (an experiment now): the first
// stage's actor at 1e-4 on the service's default hand-over (RESULTS 22-26).
TEST(TrainingStagesTest, EarlierClusterRecipeIsTheTenAgentRecipeWithASlowerFirstStageActor) {
  const StagedTrainingPlan ten = load_training_stages("deploy/configs/train_10.yaml");
  const StagedTrainingPlan old =
      load_training_stages("deploy/configs/experiments/train_10_cluster_actor_1e-4.yaml");
  ASSERT_EQ(old.stages.size(), 2u);
  const std::vector<std::string> first = stage_differences(old, ten, 0, true);
  ASSERT_EQ(first.size(), 1u) << ::testing::PrintToString(first);
  EXPECT_NE(first[0].find("actor_learning_rate"), std::string::npos) << first[0];
  EXPECT_EQ(old.stages[0].config.sac.actor_learning_rate, 1.0e-4f);
  const std::vector<std::string> second = stage_differences(old, ten, 1, true);
  EXPECT_TRUE(second.empty()) << ::testing::PrintToString(second);
  // The service's defaults (it is based on train_10.yaml, not on train_10_cluster.yaml).
  const common::dds::ServiceConfig defaults;
  for (std::size_t k = 0; k < 2; ++k) {
    const common::dds::ServiceConfig& service = old.stages[k].config.service;
    EXPECT_EQ(service.chunk_length, defaults.chunk_length);
    EXPECT_EQ(service.staging_high_water, defaults.staging_high_water);
    EXPECT_EQ(service.rate_error_buffer, defaults.rate_error_buffer);
  }
}

// The default recipes (train_10.yaml, train_5.yaml): the numbers that make them.
TEST(TrainingStagesTest, DefaultRecipesAreTwoStagesWithABindingTolerance) {
  for (const std::string n : {"10", "5"}) {
    const StagedTrainingPlan plan = load_training_stages("deploy/configs/train_" + n + ".yaml");
    ASSERT_EQ(plan.stages.size(), 2u) << n;
    const TrainerConfig& first = plan.stages[0].config;
    const TrainerConfig& second = plan.stages[1].config;
    EXPECT_EQ(first.algorithm, Algorithm::kMact);
    EXPECT_EQ(first.env_steps + second.env_steps, 450'000) << n;
    EXPECT_EQ(first.scenario_path, "deploy/configs/scenario_10.yaml") << n;
    EXPECT_EQ(second.scenario_path, "deploy/configs/experiments/scenario_" + n + "_stage2.yaml");
    EXPECT_EQ(first.beta_solver.tolerance, 2.0e-5f);
    EXPECT_EQ(second.beta_solver.tolerance, 3.0e-6f);
    EXPECT_EQ(first.beta_solver.learning_rate, 50.0f);
    EXPECT_EQ(second.beta_solver.learning_rate, 300.0f);
    EXPECT_EQ(first.sac.actor_learning_rate, 3.0e-4f) << n;
    EXPECT_EQ(second.sac.actor_learning_rate, 5.0e-5f) << n;
    for (const TrainerConfig* c : {&first, &second}) {
      EXPECT_FALSE(c->beta_solver.relative()) << n;
      ASSERT_TRUE(c->mixup.max_slot_jump) << n;
      EXPECT_EQ(*c->mixup.max_slot_jump, 0.25f) << n;
      // policy.bin: the best on 50 validation episodes (learner/policy_selector.h)
      EXPECT_EQ(c->select_policy.validation_episodes, 50) << n;
      EXPECT_EQ(c->select_policy.danger_weight, 10.0) << n;
      EXPECT_EQ(c->select_policy.min_success, 0.5) << n;
      EXPECT_EQ(c->select_policy.score_tolerance, 0.05) << n;
    }
    EXPECT_EQ(second.train_arrival_mode, common::ArrivalMode::kStop);
    EXPECT_EQ(second.warmup_env_steps, 0);
    EXPECT_EQ(second.init_checkpoint, "runs/train_" + n + "/0_stage1/checkpoint.bin");
  }
}

class StagedConfigErrors : public ::testing::Test {
 protected:
  // Writes a staged config (train_5.yaml as base) with `stages_yaml` as its stages.
  std::string write(const std::string& stages_yaml) {
    const std::string path = dir_.file("staged_" + std::to_string(count_++) + ".yaml");
    std::ofstream(path) << "base: deploy/configs/reference_5.yaml\noutput_dir: " << dir_.file("out") << "\n"
                        << stages_yaml;
    return path;
  }
  // The message of the ConfigError that loading `stages_yaml` throws.
  std::string error_of(const std::string& stages_yaml) {
    try {
      load_training_stages(write(stages_yaml));
    } catch (const common::ConfigError& e) {
      return e.what();
    }
    ADD_FAILURE() << "accepted:\n" << stages_yaml;
    return "";
  }

  process::testing::ScratchDir dir_{"mact_training_stages_test"};
  int count_ = 0;
};

TEST_F(StagedConfigErrors, UnknownKeyInAStageNamesTheStageAndTheKey) {
  const std::string message = error_of(
      "stages:\n  - name: first\n  - name: second\n    mixup:\n      max_slot_jmp: 0.25\n");
  EXPECT_NE(message.find("stages[1] (second).mixup"), std::string::npos) << message;
  EXPECT_NE(message.find("max_slot_jmp"), std::string::npos) << message;
  const std::string top = error_of("stages:\n  - name: first\n    env_step: 10\n");
  EXPECT_NE(top.find("stages[0] (first)"), std::string::npos) << top;
  EXPECT_NE(top.find("env_step"), std::string::npos) << top;
  // A bad value is named the same way.
  const std::string value = error_of("stages:\n  - name: first\n  - name: second\n    env_steps: 0\n");
  EXPECT_NE(value.find("stages[1] (second): trainer.env_steps"), std::string::npos) << value;
}

TEST_F(StagedConfigErrors, StagesMustBeANonEmptyListOfNamedMappings) {
  EXPECT_NE(error_of("stages: []\n").find(".stages: must be a non-empty list"), std::string::npos);
  EXPECT_NE(error_of("stages: first\n").find(".stages: must be a non-empty list"), std::string::npos);
  EXPECT_NE(error_of("stages:\n  - first\n").find("stages[0]: must be a mapping"), std::string::npos);
  EXPECT_NE(error_of("stages:\n  - env_steps: 10\n").find("stages[0].name: required"), std::string::npos);
  EXPECT_NE(error_of("stages:\n  - name: stage-1\n").find("only letters, digits and '_'"), std::string::npos);
  const std::string duplicate = error_of("stages:\n  - name: a\n  - name: b\n  - name: a\n");
  EXPECT_NE(duplicate.find("stages[2].name = 'a': stages[0] has that name too"), std::string::npos) << duplicate;
}

TEST_F(StagedConfigErrors, OnlyTheFirstStageMaySetInitCheckpointAndNoneOutputDir) {
  const std::string later = error_of(
      "stages:\n  - name: a\n    init_checkpoint: x.bin\n  - name: b\n    init_checkpoint: y.bin\n");
  EXPECT_NE(later.find("stages[1] (b).init_checkpoint: only the first stage may set it"), std::string::npos)
      << later;
  EXPECT_NE(error_of("stages:\n  - name: a\n    output_dir: elsewhere\n").find("stages[0] (a).output_dir"),
            std::string::npos);

  const StagedTrainingPlan plan =
      load_training_stages(write("stages:\n  - name: a\n    init_checkpoint: x.bin\n  - name: b\n"));
  EXPECT_EQ(plan.stages[0].config.init_checkpoint, "x.bin");
  EXPECT_EQ(plan.stages[1].config.init_checkpoint, dir_.file("out") + "/0_a/checkpoint.bin");
  EXPECT_EQ(plan.stages[1].config.output_dir, dir_.file("out") + "/1_b");
  EXPECT_EQ(plan.stage_index("b"), 1);
  EXPECT_THROW(plan.stage_index("c"), common::ConfigError);
}

TEST_F(StagedConfigErrors, AStageStartsFromTheEarlierStagesBestStateOnlyWhenItChoosesOne) {
  const StagedTrainingPlan plan = load_training_stages(write(
      "select_policy: {validation_episodes: 5}\nstages:\n  - name: a\n  - name: b\n    start_from: best\n"
      "  - name: c\n    start_from: last\n"));
  EXPECT_EQ(plan.stages[1].config.init_checkpoint, dir_.file("out") + "/0_a/checkpoint_best.bin");
  EXPECT_EQ(plan.stages[2].config.init_checkpoint, dir_.file("out") + "/1_b/checkpoint.bin");
  EXPECT_FALSE(plan.stages[1].effective["start_from"]) << "not a trainer key: the stage's config.yaml re-loads";

  const std::string first = error_of("stages:\n  - name: a\n    start_from: best\n");
  EXPECT_NE(first.find("stages[0] (a).start_from: the first stage has no earlier stage"), std::string::npos)
      << first;
  const std::string word = error_of("select_policy: {validation_episodes: 5}\nstages:\n  - name: a\n"
                                    "  - name: b\n    start_from: newest\n");
  EXPECT_NE(word.find("stages[1] (b).start_from = 'newest': last or best"), std::string::npos) << word;
  const std::string off = error_of("stages:\n  - name: a\n  - name: b\n    start_from: best\n");
  EXPECT_NE(off.find("stage 0 (a) chooses no best state (it needs select_policy.validation_episodes > 0)"),
            std::string::npos)
      << off;
}

TEST_F(StagedConfigErrors, PpoStagesAreReadStrictlyAndNotMixedWithSacOnes) {
  // A PPO stage after a SAC/MACT one (reference_5.yaml's algorithm: mact), and the other way round.
  const std::string after_sac =
      error_of("stages:\n  - name: first\n  - name: second\n    algorithm: ppo\n");
  EXPECT_NE(after_sac.find("stages[1] (second).algorithm = 'ppo': stage 0 (first) runs mact"), std::string::npos)
      << after_sac;
  const std::string ppo_base = dir_.file("ppo_staged.yaml");
  auto ppo_error = [&](const std::string& stages_yaml) -> std::string {
    std::ofstream(ppo_base) << "base: deploy/configs/train_ppo_5.yaml\noutput_dir: " << dir_.file("ppo_out")
                            << "\n" << stages_yaml;
    try {
      load_training_stages(ppo_base);
    } catch (const common::ConfigError& e) {
      return e.what();
    }
    ADD_FAILURE() << "accepted:\n" << stages_yaml;
    return "";
  };
  const std::string after_ppo = ppo_error("stages:\n  - name: a\n  - name: b\n  - name: c\n    algorithm: sac\n");
  EXPECT_NE(after_ppo.find("stages[2] (c).algorithm = 'sac': stage 0 (a) runs ppo"), std::string::npos) << after_ppo;
  // The PPO reader's errors name the stage and the key, as the SAC reader's do.
  const std::string unknown = ppo_error("stages:\n  - name: a\n  - name: b\n    ppo:\n      clip_rang: 0.1\n");
  EXPECT_NE(unknown.find("stages[1] (b).ppo"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("clip_rang"), std::string::npos) << unknown;
  const std::string sac_key = ppo_error("stages:\n  - name: a\n    sac:\n      batch_size: 64\n");
  EXPECT_NE(sac_key.find("stages[0] (a): unknown key(s): sac"), std::string::npos) << sac_key;
  const std::string value = ppo_error("stages:\n  - name: a\n  - name: b\n    n_steps: 0\n");
  EXPECT_NE(value.find("stages[1] (b): trainer.n_steps"), std::string::npos) << value;

  // A good PPO file: every stage read by the PPO reader, later ones from the stage before.
  std::ofstream(ppo_base) << "base: deploy/configs/train_ppo_5.yaml\noutput_dir: " << dir_.file("ppo_out")
                          << "\nstages:\n  - name: a\n    env_steps: 4000\n  - name: b\n    ppo:\n"
                             "      entropy_coef: 0.02\n";
  const StagedTrainingPlan plan = load_training_stages(ppo_base);
  ASSERT_TRUE(plan.runs_ppo());
  ASSERT_TRUE(plan.stages[1].ppo);
  EXPECT_EQ(plan.stages[0].ppo->env_steps, 4000);
  EXPECT_EQ(plan.stages[1].ppo->env_steps, 300'000);
  EXPECT_EQ(plan.stages[1].ppo->ppo.entropy_coef, 0.02f);
  EXPECT_EQ(plan.stages[1].ppo->init_checkpoint, dir_.file("ppo_out") + "/0_a/checkpoint.bin");
  EXPECT_TRUE(config_file_has_stages(ppo_base));
  try {
    load_ppo_trainer_config(ppo_base);
    ADD_FAILURE() << "load_ppo_trainer_config read a staged config";
  } catch (const common::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(".stages: a staged config"), std::string::npos) << e.what();
  }
}

TEST_F(StagedConfigErrors, OverridesApplyToEveryStageAndAPlainReaderRefusesStages) {
  YAML::Node overrides;
  overrides["env_steps"] = 123;
  overrides["output_dir"] = dir_.file("elsewhere");
  overrides["init_checkpoint"] = "start.bin";
  const std::string path = write("stages:\n  - name: a\n    env_steps: 10\n    seed: 3\n  - name: b\n");
  const StagedTrainingPlan plan = load_training_stages(path, overrides);
  EXPECT_EQ(plan.output_dir, dir_.file("elsewhere"));
  EXPECT_EQ(plan.stages[0].config.env_steps, 123);
  EXPECT_EQ(plan.stages[1].config.env_steps, 123);
  EXPECT_EQ(plan.stages[0].config.seed, 3u);
  EXPECT_EQ(plan.stages[1].config.seed, 1u);  // a stage overlays the shared config, not the stage before
  EXPECT_EQ(plan.stages[0].config.init_checkpoint, "start.bin");
  EXPECT_EQ(plan.stages[1].config.init_checkpoint, dir_.file("elsewhere") + "/0_a/checkpoint.bin");

  EXPECT_TRUE(config_file_has_stages(path));
  EXPECT_FALSE(config_file_has_stages("deploy/configs/reference_10.yaml"));
  EXPECT_TRUE(config_file_has_stages("deploy/configs/train_10.yaml"));
  EXPECT_TRUE(config_file_has_stages("deploy/configs/train_5.yaml"));
  try {
    load_trainer_config(path);
    ADD_FAILURE() << "load_trainer_config read a staged config";
  } catch (const common::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(".stages: a staged config"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mact::learner
