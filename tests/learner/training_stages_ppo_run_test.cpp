// Two PPO training stages from one config on a tiny budget (2 agents, no
// obstacles, small networks, short rollouts): both stages run PpoTrainer, the
// second starts from the first's checkpoint.bin (its gradient-step count and
// its policy), the combined curve continues with a stage column without
// counting those gradient steps twice, each stage's config.yaml re-loads with
// the PPO reader, run(from_stage) reruns only the second stage
// bit-identically, and stop() ends the run inside a stage.
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "learner/ppo_trainer.h"
#include "learner/training_stages.h"
#include "tests/common/process/process_test_util.h"
#include "tests/learner/staged_run_util.h"

namespace mact::learner {
namespace {

using testing::file_text;
using testing::last_field;
using testing::lines_of;
using testing::without_wall_seconds;

class PpoStagesRun : public ::testing::Test {
 protected:
  void SetUp() override {
    scenario_ = dir_.file("scenario_2.yaml");
    testing::write_two_agent_scenario(scenario_);
    // One rollout = 64 steps x 2 arenas = 128 env steps, up to 256 samples:
    // at most 2 minibatches x 2 epochs = 4 gradient steps per rollout.
    config_ = dir_.file("staged_ppo.yaml");
    std::ofstream(config_) << "base: deploy/configs/train_ppo_5.yaml\n"
                              "scenario: " << scenario_ << "\n"
                              "output_dir: " << dir_.file("run") << "\n"
                              "seed: 3\nnum_arenas: 2\nn_steps: 64\neval_every: 512\neval_episodes: 2\n"
                              "progress_seconds: 100\n"
                              "ppo:\n  hidden_sizes: [32, 32]\n  value_hidden_sizes: [32, 32]\n"
                              "  epochs: 2\n  minibatch_size: 128\n"
                              "stages:\n"
                              "  - name: first\n    env_steps: 1024\n"
                              "  - name: second\n    env_steps: 512\n    train_arrival_mode: stop\n"
                              "    ppo:\n      entropy_coef: 0.01\n";
  }

  process::testing::ScratchDir dir_{"mact_training_stages_ppo_run_test"};
  std::string scenario_;
  std::string config_;
};

TEST_F(PpoStagesRun, TwoStagesRunOneAfterTheOtherAndResumeFromTheSecond) {
  const StagedTrainingPlan plan = load_training_stages(config_);
  ASSERT_TRUE(plan.runs_ppo());
  StagedTrainer trainer(plan);
  std::vector<CurvePoint> points[2];
  const StagedRunResult result =
      trainer.run({}, [&](int stage, const CurvePoint& p) { points[stage].push_back(p); });
  ASSERT_TRUE(result.completed);
  EXPECT_EQ(result.last_stage, 1);
  ASSERT_EQ(points[0].size(), 3u);  // env steps 0, 512, 1024
  ASSERT_EQ(points[1].size(), 2u);  // 0, 512
  EXPECT_EQ(points[0].back().env_steps, 1024);
  EXPECT_EQ(points[1].back().env_steps, 512);
  // 8 rollouts of at most 4 gradient steps (fewer when rows are invalid).
  EXPECT_GT(points[0].back().updates, 0);
  EXPECT_LE(points[0].back().updates, 8 * 4);
  EXPECT_EQ(points[0].back().alpha, 0.0);      // curve.csv's alpha is PPO's entropy_coef
  EXPECT_FLOAT_EQ(static_cast<float>(points[1].back().alpha), 0.01f);

  // Stage 2 starts from stage 1's final learner: PPO's curve counts gradient
  // steps on from the checkpoint's, and its evaluation before any step is
  // stage 1's last (same policy, same evaluation scenario).
  EXPECT_EQ(points[1].front().updates, points[0].back().updates);
  EXPECT_GT(points[1].back().updates, points[0].back().updates);
  EXPECT_LE(points[1].back().updates, points[0].back().updates + 4 * 4);
  EXPECT_EQ(points[1].front().eval_return, points[0].back().eval_return);
  EXPECT_EQ(points[1].front().danger_rate, points[0].back().danger_rate);
  const std::string run_dir = dir_.file("run");
  {
    PpoTrainerConfig reload = load_ppo_trainer_config(run_dir + "/1_second/config.yaml");
    reload.init_checkpoint = run_dir + "/1_second/checkpoint.bin";
    reload.output_dir = dir_.file("unused");
    const PpoTrainer loaded(reload);
    EXPECT_EQ(loaded.ppo().gradient_steps(), points[1].back().updates);
  }

  // Each stage's config.yaml is its exact effective config and re-loads with the PPO reader.
  for (const TrainingStage& stage : plan.stages) {
    ASSERT_TRUE(stage.ppo);
    const std::string path = stage.dir + "/config.yaml";
    EXPECT_TRUE(config_file_selects_ppo(path)) << path;
    const PpoTrainerConfig reloaded = load_ppo_trainer_config(path);
    EXPECT_EQ(reloaded.env_steps, stage.ppo->env_steps);
    EXPECT_EQ(reloaded.output_dir, stage.dir);
    EXPECT_EQ(reloaded.init_checkpoint, stage.ppo->init_checkpoint);
    EXPECT_EQ(reloaded.train_arrival_mode, stage.ppo->train_arrival_mode);
    EXPECT_EQ(reloaded.ppo.entropy_coef, stage.ppo->ppo.entropy_coef);
    EXPECT_EQ(reloaded.scenario.agents.num_agents, 2);
  }
  EXPECT_EQ(plan.stages[1].ppo->init_checkpoint, run_dir + "/0_first/checkpoint.bin");
  EXPECT_EQ(plan.stages[1].ppo->train_arrival_mode, common::ArrivalMode::kStop);

  // The combined curve: both stages' rows counted from the run's start; the
  // second stage's updates already are.
  const std::vector<CurvePoint> combined = read_curve(run_dir + "/curve.csv");
  const std::vector<std::string> lines = lines_of(run_dir + "/curve.csv");
  ASSERT_EQ(combined.size(), 5u);
  ASSERT_EQ(lines.size(), 6u);
  EXPECT_EQ(last_field(lines[0]), "stage");
  const std::int64_t expected_steps[] = {0, 512, 1024, 1024, 1536};
  for (std::size_t i = 0; i < combined.size(); ++i) {
    EXPECT_EQ(combined[i].env_steps, expected_steps[i]) << "row " << i;
    EXPECT_EQ(last_field(lines[i + 1]), i < 3 ? "first" : "second") << "row " << i;
    if (i > 0) {
      EXPECT_GE(combined[i].wall_seconds, combined[i - 1].wall_seconds) << "row " << i;
    }
  }
  EXPECT_EQ(combined[3].updates, combined[2].updates);
  EXPECT_EQ(combined.back().updates, points[1].back().updates);
  EXPECT_EQ(file_text(run_dir + "/policy.bin"), file_text(run_dir + "/1_second/policy.bin"));
  EXPECT_EQ(file_text(run_dir + "/checkpoint.bin"), file_text(run_dir + "/1_second/checkpoint.bin"));
  EXPECT_FALSE(file_text(run_dir + "/policy.bin").empty());

  // --from-stage second: only the second stage runs again, from the first's
  // checkpoint on disk (seeded, one thread: the same files), and the combined
  // curve rebuilt from the first stage's is the same but for the clock.
  const std::string first_curve = file_text(run_dir + "/0_first/curve.csv");
  const std::string second_checkpoint = file_text(run_dir + "/1_second/checkpoint.bin");
  StagedTrainer again(plan);
  std::vector<int> stages_seen;
  const StagedRunResult rerun = again.run("second", [&](int stage, const CurvePoint&) {
    stages_seen.push_back(stage);
  });
  EXPECT_TRUE(rerun.completed);
  EXPECT_EQ(stages_seen, std::vector<int>(2, 1));
  EXPECT_EQ(file_text(run_dir + "/0_first/curve.csv"), first_curve);
  EXPECT_EQ(file_text(run_dir + "/1_second/checkpoint.bin"), second_checkpoint);
  EXPECT_EQ(without_wall_seconds(lines_of(run_dir + "/curve.csv")), without_wall_seconds(lines));
}

TEST_F(PpoStagesRun, StopEndsTheRunningStageAndStartsNoLaterOne) {
  StagedTrainer trainer(load_training_stages(config_));
  const StagedRunResult result = trainer.run({}, [&](int, const CurvePoint& p) {
    if (p.env_steps >= 512) trainer.stop();  // as SIGINT does, during stage 1
  });
  EXPECT_FALSE(result.completed);
  EXPECT_EQ(result.last_stage, 0);
  EXPECT_GE(result.last_stage_env_steps, 512);
  EXPECT_LT(result.last_stage_env_steps, 1024);
  const std::string run_dir = dir_.file("run");
  EXPECT_TRUE(std::filesystem::exists(run_dir + "/0_first/checkpoint.bin"));
  EXPECT_FALSE(std::filesystem::exists(run_dir + "/1_second"));
  EXPECT_FALSE(std::filesystem::exists(run_dir + "/policy.bin"));
  const std::vector<CurvePoint> combined = read_curve(run_dir + "/curve.csv");
  ASSERT_FALSE(combined.empty());
  EXPECT_EQ(combined.back().env_steps, result.last_stage_env_steps);
}

}  // namespace
}  // namespace mact::learner
