// Two training stages from one config on a tiny budget (2 agents, no
// obstacles, small networks): both stages run, the second starts from the
// first's checkpoint, the combined curve continues with a stage column, each
// stage's config.yaml re-loads, Ctrl-C (stop()) ends the run inside a stage,
// and run(from_stage) reruns only the later stages, bit-identically.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/util/config_error.h"
#include "learner/training_stages.h"
#include "tests/common/process/process_test_util.h"
#include "tests/learner/staged_run_util.h"

namespace mact::learner {
namespace {

using testing::file_text;
using testing::last_field;
using testing::lines_of;
using testing::without_wall_seconds;

class TrainingStagesRun : public ::testing::Test {
 protected:
  void SetUp() override {
    scenario_ = dir_.file("scenario_2.yaml");
    testing::write_two_agent_scenario(scenario_);
    config_ = dir_.file("staged.yaml");
    std::ofstream(config_) << "base: deploy/configs/reference_5.yaml\n"
                              "scenario: " << scenario_ << "\n"
                              "output_dir: " << dir_.file("run") << "\n"
                              "seed: 5\nnum_arenas: 2\nwarmup_env_steps: 500\nlearning_starts: 500\n"
                              "updates_per_env_step: 0.25\neval_every: 1000\neval_episodes: 2\n"
                              "buffer_capacity: 20000\nprogress_seconds: 100\n"
                              "sac:\n  hidden_sizes: [32, 32]\n  batch_size: 64\n"
                              "energy_model:\n  hidden_sizes: [32, 32]\n"
                              "stages:\n"
                              "  - name: first\n    env_steps: 3000\n"
                              "  - name: second\n    env_steps: 2000\n    warmup_env_steps: 0\n"
                              "    train_arrival_mode: stop\n    sac:\n      actor_learning_rate: 1.0e-4\n";
  }

  process::testing::ScratchDir dir_{"mact_training_stages_run_test"};
  std::string scenario_;
  std::string config_;
};

TEST_F(TrainingStagesRun, TwoStagesRunOneAfterTheOtherAndResumeFromTheSecond) {
  const StagedTrainingPlan plan = load_training_stages(config_);
  StagedTrainer trainer(plan);
  std::vector<CurvePoint> points[2];
  const StagedRunResult result =
      trainer.run({}, [&](int stage, const CurvePoint& p) { points[stage].push_back(p); });
  ASSERT_TRUE(result.completed);
  EXPECT_EQ(result.last_stage, 1);
  ASSERT_EQ(points[0].size(), 4u);  // env steps 0, 1000, 2000, 3000
  ASSERT_EQ(points[1].size(), 3u);  // 0, 1000, 2000
  EXPECT_EQ(points[0].back().env_steps, 3000);
  EXPECT_EQ(points[1].back().env_steps, 2000);
  EXPECT_GT(points[0].back().updates, 0);

  // Stage 2 starts from stage 1's final learner: its evaluation before any
  // step is stage 1's last (same policy, same evaluation scenario), and its
  // checkpoint holds the updates of both stages.
  EXPECT_EQ(points[1].front().eval_return, points[0].back().eval_return);
  EXPECT_EQ(points[1].front().danger_rate, points[0].back().danger_rate);
  EXPECT_EQ(points[1].front().alpha, points[0].back().alpha);
  const std::string run_dir = dir_.file("run");
  {
    TrainerConfig reload = load_trainer_config(run_dir + "/1_second/config.yaml");
    reload.init_checkpoint = run_dir + "/1_second/checkpoint.bin";
    reload.output_dir = dir_.file("unused");
    LocalTrainer loaded(reload);
    EXPECT_EQ(loaded.sac().update_count(), points[0].back().updates + points[1].back().updates);
  }

  // Each stage's config.yaml is its exact effective config and re-loads as such.
  for (const TrainingStage& stage : plan.stages) {
    const TrainerConfig reloaded = load_trainer_config(stage.dir + "/config.yaml");
    EXPECT_EQ(reloaded.env_steps, stage.config.env_steps);
    EXPECT_EQ(reloaded.output_dir, stage.dir);
    EXPECT_EQ(reloaded.init_checkpoint, stage.config.init_checkpoint);
    EXPECT_EQ(reloaded.train_arrival_mode, stage.config.train_arrival_mode);
    EXPECT_EQ(reloaded.sac.actor_learning_rate, stage.config.sac.actor_learning_rate);
    EXPECT_EQ(reloaded.scenario.agents.num_agents, 2);
  }
  EXPECT_EQ(plan.stages[1].config.init_checkpoint, run_dir + "/0_first/checkpoint.bin");
  EXPECT_EQ(plan.stages[1].config.sac.actor_learning_rate, 1.0e-4f);
  EXPECT_EQ(plan.stages[0].config.sac.actor_learning_rate, 3.0e-4f);

  // The combined curve: the rows of both stages, counted from the run's start.
  const std::vector<CurvePoint> combined = read_curve(run_dir + "/curve.csv");
  const std::vector<std::string> lines = lines_of(run_dir + "/curve.csv");
  ASSERT_EQ(combined.size(), 7u);
  ASSERT_EQ(lines.size(), 8u);
  EXPECT_EQ(last_field(lines[0]), "stage");
  const std::int64_t expected_steps[] = {0, 1000, 2000, 3000, 3000, 4000, 5000};
  for (std::size_t i = 0; i < combined.size(); ++i) {
    EXPECT_EQ(combined[i].env_steps, expected_steps[i]) << "row " << i;
    EXPECT_EQ(last_field(lines[i + 1]), i < 4 ? "first" : "second") << "row " << i;
    if (i > 0) {
      EXPECT_GE(combined[i].wall_seconds, combined[i - 1].wall_seconds) << "row " << i;
      EXPECT_GE(combined[i].updates, combined[i - 1].updates) << "row " << i;
    }
  }
  EXPECT_EQ(combined.back().updates, points[0].back().updates + points[1].back().updates);
  // curve.csv holds 6 significant digits.
  EXPECT_NEAR(combined.back().eval_return, points[1].back().eval_return,
              1e-5 * std::abs(points[1].back().eval_return));
  // The last stage's files are also in the run's folder.
  EXPECT_EQ(file_text(run_dir + "/policy.bin"), file_text(run_dir + "/1_second/policy.bin"));
  EXPECT_EQ(file_text(run_dir + "/checkpoint.bin"), file_text(run_dir + "/1_second/checkpoint.bin"));
  EXPECT_FALSE(file_text(run_dir + "/policy.bin").empty());

  // --from-stage second: only the second stage runs again, from the first's
  // checkpoint on disk; the first stage's files stay as they are and the
  // combined curve is the same (seeded, one thread) but for the clock.
  const std::string first_curve = file_text(run_dir + "/0_first/curve.csv");
  const std::string second_policy = file_text(run_dir + "/1_second/policy.bin");
  StagedTrainer again(plan);
  std::vector<int> stages_seen;
  const StagedRunResult rerun = again.run("second", [&](int stage, const CurvePoint&) {
    stages_seen.push_back(stage);
  });
  EXPECT_TRUE(rerun.completed);
  EXPECT_EQ(stages_seen, std::vector<int>(3, 1));
  EXPECT_EQ(file_text(run_dir + "/0_first/curve.csv"), first_curve);
  EXPECT_EQ(file_text(run_dir + "/1_second/policy.bin"), second_policy);
  EXPECT_EQ(without_wall_seconds(lines_of(run_dir + "/curve.csv")), without_wall_seconds(lines));
}

TEST_F(TrainingStagesRun, StopEndsTheRunningStageAndStartsNoLaterOne) {
  const StagedTrainingPlan plan = load_training_stages(config_);
  StagedTrainer trainer(plan);
  const StagedRunResult result = trainer.run({}, [&](int, const CurvePoint& p) {
    if (p.env_steps >= 1000) trainer.stop();  // as SIGINT does, during stage 1
  });
  EXPECT_FALSE(result.completed);
  EXPECT_EQ(result.last_stage, 0);
  EXPECT_GE(result.last_stage_env_steps, 1000);
  EXPECT_LT(result.last_stage_env_steps, 3000);
  const std::string run_dir = dir_.file("run");
  // The stopped stage wrote its files; the next one did not start; the run's
  // folder has no final policy.
  EXPECT_TRUE(std::filesystem::exists(run_dir + "/0_first/checkpoint.bin"));
  EXPECT_TRUE(std::filesystem::exists(run_dir + "/0_first/policy.bin"));
  EXPECT_FALSE(std::filesystem::exists(run_dir + "/1_second"));
  EXPECT_FALSE(std::filesystem::exists(run_dir + "/policy.bin"));
  const std::vector<CurvePoint> combined = read_curve(run_dir + "/curve.csv");
  ASSERT_FALSE(combined.empty());
  EXPECT_EQ(combined.back().env_steps, result.last_stage_env_steps);

  // Resuming at a stage whose predecessor never ran names the missing file.
  const std::string three = dir_.file("three.yaml");
  std::ofstream(three) << "base: " << config_ << "\noutput_dir: " << dir_.file("three")
                       << "\nstages:\n  - name: a\n  - name: b\n  - name: c\n";
  StagedTrainer never(load_training_stages(three));
  try {
    never.run("c");
    ADD_FAILURE() << "ran stage c without stage b's files";
  } catch (const common::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("0_a/curve.csv"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mact::learner
