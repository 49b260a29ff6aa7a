// A staged training config on the cluster: one cluster per stage (argv, logs,
// configs), the combined curve, the progress line's stage.
#include "deploy/tools/cluster_stages.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/util/config_error.h"
#include "learner/learning_curve.h"
#include "tests/common/process/process_test_util.h"

namespace mact::launch {
namespace {

using process::testing::read_file;
using process::testing::ScratchDir;
using Args = std::vector<std::string>;

const std::string kSource = MACT_SOURCE_DIR;
const std::string kFakeConfigs = kSource + "/tests/deploy/fake_configs";

learner::CurvePoint point(std::int64_t env_steps, double wall_seconds, std::int64_t updates, double success) {
  learner::CurvePoint p;
  p.env_steps = env_steps;
  p.wall_seconds = wall_seconds;
  p.updates = updates;
  p.success_rate = success;
  return p;
}

class ClusterStagesTest : public ::testing::Test {
 protected:
  std::string out() const { return dir_.file("run"); }

  // Two stages (a: 3000 env steps; b: 2000, learning_starts 700).
  std::string write_staged(const std::string& name) {
    const std::string path = dir_.file(name);
    std::ofstream(path) << "scenario: " << kSource << "/deploy/configs/scenario_5.yaml\n"
                        << "output_dir: " << dir_.file("not_used") << "\n"
                        << "stages:\n"
                        << "  - name: a\n    env_steps: 3000\n"
                        << "  - name: b\n    env_steps: 2000\n    learning_starts: 700\n";
    return path;
  }

  ClusterConfig cluster(const std::string& learner, const std::string& discriminator,
                        const std::string& actor) {
    ClusterConfig c;
    c.bin_dir = "bin";
    c.output_dir = out();
    c.domain = 7;
    c.learner.config = learner;
    c.discriminator.config = discriminator;
    c.actor.config = actor;
    c.actor_count = 2;
    c.validate();
    return c;
  }

  ScratchDir dir_{"mact_cluster_stages_test"};
};

TEST_F(ClusterStagesTest, OneClusterPerStageReadingItsEffectiveConfig) {
  const std::string staged = write_staged("staged.yaml");
  const std::string own = kFakeConfigs + "/discriminator.yaml";  // a role with its own (one-stage) file
  const ClusterConfig base = cluster(staged, own, staged);
  EXPECT_TRUE(cluster_has_stages(base));
  EXPECT_FALSE(cluster_has_stages(cluster(kFakeConfigs + "/learner.yaml", own, staged)));

  const StagedClusterPlan plan = plan_cluster_stages(base);
  ASSERT_EQ(plan.num_stages(), 2);
  EXPECT_EQ(plan.output_dir, out());
  EXPECT_EQ(plan.label(0), "stage 1/2 a");
  EXPECT_EQ(plan.label(1), "stage 2/2 b");
  const std::string dir_b = out() + "/1_b";
  EXPECT_EQ(plan.config_path(1), dir_b + "/config.yaml");
  EXPECT_EQ(plan.training.stages[1].dir, dir_b);
  EXPECT_EQ(plan.training.stages[0].config.env_steps, 3000);
  EXPECT_EQ(plan.training.stages[1].config.env_steps, 2000);
  EXPECT_EQ(plan.training.stages[1].config.learning_starts, 700);
  EXPECT_EQ(plan.training.stages[0].config.init_checkpoint, "");
  EXPECT_EQ(plan.training.stages[1].config.init_checkpoint, out() + "/0_a/checkpoint.bin");
  EXPECT_EQ(plan.training.stages[1].effective["output_dir"].as<std::string>(), dir_b);

  const std::vector<ChildPlan> children = plan_children(plan.clusters[1]);
  ASSERT_EQ(children.size(), 4u);
  EXPECT_EQ(children[0].spec.argv,
            (Args{"bin/learner/mact_learner", "-c", dir_b + "/config.yaml", "--domain", "7", "-o", dir_b}));
  EXPECT_EQ(children[1].spec.argv, (Args{"bin/discriminator/mact_discriminator", "-c", own, "--domain", "7"}));
  EXPECT_EQ(children[3].spec.argv, (Args{"bin/actor/mact_actor", "-c", dir_b + "/config.yaml", "--domain", "7",
                                         "--actor-id", "2"}));
  EXPECT_EQ(children[3].spec.log_path, dir_b + "/logs/actor_2.log");
}

TEST_F(ClusterStagesTest, ARoleWithAStagedFileOfItsOwnIsAnError) {
  const std::string staged = write_staged("staged.yaml");
  const std::string other = write_staged("other.yaml");
  ClusterConfig base = cluster(staged, kFakeConfigs + "/discriminator.yaml", other);
  base.source = "cluster.yaml";
  try {
    plan_cluster_stages(base);
    FAIL() << "expected a ConfigError";
  } catch (const common::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("cluster.yaml.actors.config = '" + other + "': a staged config of its own"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(ClusterStagesTest, CombinedCurveContinuesEnvStepsAndWallSecondsWithAStageColumn) {
  const std::string staged = write_staged("staged.yaml");
  const StagedClusterPlan plan = plan_cluster_stages(cluster(staged, staged, staged));
  for (const learner::TrainingStage& stage : plan.training.stages) std::filesystem::create_directories(stage.dir);
  {
    learner::CurveWriter a(plan.training.stages[0].dir + "/curve.csv");
    a.write(point(0, 1.5, 0, 0.0));
    a.write(point(3000, 40.25, 1200, 0.5));
    // Stage b's learner starts from stage a's checkpoint: its updates go on from 1200.
    learner::CurveWriter b(plan.training.stages[1].dir + "/curve.csv");
    b.write(point(0, 2.0, 1200, 0.5));
    b.write(point(2000, 30.0, 3100, 0.75));
  }
  write_combined_curve(plan, 1);
  const std::vector<learner::CurvePoint> combined = learner::read_curve(out() + "/curve.csv");
  ASSERT_EQ(combined.size(), 4u);
  const std::int64_t env_steps[] = {0, 3000, 3000, 5000};
  const double wall_seconds[] = {1.5, 40.25, 42.25, 70.25};
  const std::int64_t updates[] = {0, 1200, 1200, 3100};
  const double success[] = {0.0, 0.5, 0.5, 0.75};
  for (std::size_t i = 0; i < combined.size(); ++i) {
    EXPECT_EQ(combined[i].env_steps, env_steps[i]) << i;
    EXPECT_DOUBLE_EQ(combined[i].wall_seconds, wall_seconds[i]) << i;
    EXPECT_EQ(combined[i].updates, updates[i]) << i;
    EXPECT_DOUBLE_EQ(combined[i].success_rate, success[i]) << i;
  }
  const std::string text = read_file(out() + "/curve.csv");
  EXPECT_NE(text.find("train_episodes,stage\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\n3000,40.25,1200,0,0.5,0,0,0,0,0,0,0,0,0,0,a\n3000,42.25,1200,"), std::string::npos)
      << text;

  // Up to stage a only; a stage without a curve yet adds nothing.
  write_combined_curve(plan, 0);
  EXPECT_EQ(learner::read_curve(out() + "/curve.csv").size(), 2u);
  std::filesystem::remove(plan.training.stages[1].dir + "/curve.csv");
  write_combined_curve(plan, 1);
  EXPECT_EQ(learner::read_curve(out() + "/curve.csv").size(), 2u);
}

TEST(StageCurveTest, AppendStageCurveCountsUpdatesFromZeroOrFromTheCheckpoint) {
  ScratchDir dir("mact_stage_curve_test");
  learner::CurveWriter combined(dir.file("curve.csv"), false, true);
  const std::vector<learner::CurvePoint> stage = {point(0, 1.0, 0, 0.0), point(500, 9.5, 250, 0.25)};
  learner::StageCurveOffsets offsets;
  offsets = learner::append_stage_curve(combined, stage, "one", offsets);
  EXPECT_EQ(offsets.env_steps, 500);
  EXPECT_DOUBLE_EQ(offsets.wall_seconds, 9.5);
  EXPECT_EQ(offsets.updates, 250);
  offsets = learner::append_stage_curve(combined, stage, "two", offsets, learner::StageUpdateCount::kFromCheckpoint);
  EXPECT_EQ(offsets.env_steps, 1000);
  EXPECT_DOUBLE_EQ(offsets.wall_seconds, 19.0);
  EXPECT_EQ(offsets.updates, 250) << "a learner from a checkpoint counts on by itself";
  offsets = learner::append_stage_curve(combined, {}, "three", offsets);
  EXPECT_EQ(offsets.env_steps, 1000);
  const std::vector<learner::CurvePoint> rows = learner::read_curve(dir.file("curve.csv"));
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[1].updates, 250);
  EXPECT_EQ(rows[2].env_steps, 500);
  EXPECT_EQ(rows[2].updates, 250);   // stage two's own 0 + the first stage's 250
  EXPECT_EQ(rows[3].env_steps, 1000);
  EXPECT_EQ(rows[3].updates, 500);
  EXPECT_DOUBLE_EQ(rows[3].wall_seconds, 19.0);
}

TEST(ClusterProgressLineTest, NamesTheStageWhenThereIsOne) {
  ClusterStatus status;
  status.children = 4;
  status.running = 3;
  status.restarts = 1;
  status.elapsed = std::chrono::seconds(12);
  EXPECT_EQ(default_progress_line(status), "cluster: 3/4 running, 1 restarts, up 12 s");
  status.stage = "stage 2/2 stage2";
  EXPECT_EQ(default_progress_line(status), "stage 2/2 stage2 | cluster: 3/4 running, 1 restarts, up 12 s");
}

}  // namespace
}  // namespace mact::launch
