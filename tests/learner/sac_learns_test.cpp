// SAC with parameter sharing learns the 2-agent arena task (no obstacles)
// inside the test suite: the in-process trainer end to end, evaluated on the
// fixed evaluation seeds with the deterministic policy.
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "common/policy/learned_policy.h"
#include "common/rollout/evaluation.h"
#include "common/util/config_error.h"
#include "learner/local_trainer.h"
#include "tests/common/process/process_test_util.h"

namespace mact::learner {
namespace {

TrainerConfig two_agent_config(Algorithm algorithm, const std::string& out) {
  TrainerConfig config;
  config.algorithm = algorithm;
  config.scenario.agents.num_agents = 2;
  config.scenario.arena.obstacles.clear();
  config.seed = 7;
  config.env_steps = 50'000;
  config.num_arenas = 8;
  config.warmup_env_steps = 2'000;
  config.learning_starts = 2'000;
  config.updates_per_env_step = 0.5;
  config.eval_every = 10'000;
  config.eval_episodes = 20;
  config.buffer_capacity = 200'000;
  config.sac.hidden_sizes = {128, 128};
  config.progress_seconds = 30;
  config.output_dir = out;
  return config;
}

TEST(SacLearnsTest, TwoAgentsNoObstaclesReachNinetyPercentSuccess) {
  const process::testing::ScratchDir dir("mact_sac_learns_test");  // unique per run
  TrainerConfig config = two_agent_config(Algorithm::kSac, dir.file("run"));
  LocalTrainer trainer(config);
  CurvePoint last;
  trainer.run([&](const CurvePoint& p) { last = p; });
  EXPECT_EQ(last.env_steps, config.env_steps);

  // Re-evaluate the final policy on more seeds than the curve used.
  common::GaussianMeanPolicy policy(trainer.sac().policy(), "sac");
  const auto seeds = common::evaluation_seeds(50);
  const common::EvaluationResult eval = common::evaluate(config.scenario, policy, seeds);
  EXPECT_GE(eval.summary.success_rate, 0.9) << "arrived share " << eval.summary.arrived_share
                                            << ", danger rate " << eval.summary.danger_rate;
  EXPECT_LT(eval.summary.danger_rate, 0.05);

  // A second stage (init_checkpoint) starts from exactly this learner: same
  // actor and target critics, the update count carried on, and the same
  // evaluation at its env step 0.
  TrainerConfig stage2 = config;
  stage2.init_checkpoint = config.output_dir + "/checkpoint.bin";
  stage2.output_dir = config.output_dir + "_stage2";
  stage2.env_steps = 1;
  stage2.warmup_env_steps = 0;
  LocalTrainer second(stage2);
  EXPECT_EQ(second.sac().update_count(), trainer.sac().update_count());
  EXPECT_EQ(second.sac().policy().network().parameters(), trainer.sac().policy().network().parameters());
  EXPECT_EQ(second.sac().target_critic(0).parameters(), trainer.sac().target_critic(0).parameters());
  CurvePoint first;
  second.run([&](const CurvePoint& p) {
    if (p.env_steps == 0) first = p;
  });
  EXPECT_EQ(first.success_rate, last.success_rate);
  EXPECT_EQ(first.eval_return, last.eval_return);

  // A missing checkpoint or one of another architecture is refused.
  TrainerConfig missing = stage2;
  missing.init_checkpoint = config.output_dir + "/no_such_checkpoint.bin";
  EXPECT_THROW(LocalTrainer{missing}, common::ConfigError);
  TrainerConfig wider = stage2;
  wider.sac.hidden_sizes = {64, 64};
  EXPECT_THROW(LocalTrainer{wider}, common::ConfigError);
}

TEST(TrainerConfigFile, MixupRewardGapIsOptionalAndChecked) {
  // The shipped configs: absent in the reference recipe, 0.5 in its experiment.
  const TrainerConfig reference = load_trainer_config("deploy/configs/reference_10.yaml");
  EXPECT_FALSE(reference.mixup.max_reward_gap);
  EXPECT_FALSE(reference.mixup.max_slot_jump);
  const TrainerConfig gap = load_trainer_config(
      "deploy/configs/experiments/finetune_10_stage2_tolerance_3e-6_reward_gap.yaml");
  ASSERT_TRUE(gap.mixup.max_reward_gap);
  EXPECT_EQ(*gap.mixup.max_reward_gap, 0.5f);
  EXPECT_EQ(gap.mixup.reward_gap_limit(), 0.5f);

  const process::testing::ScratchDir dir("mact_trainer_config_test");
  const std::string path = dir.file("negative_gap.yaml");
  std::ofstream(path) << "scenario: deploy/configs/scenario_5.yaml\nmixup:\n  max_reward_gap: -1\n";
  try {
    load_trainer_config(path);
    ADD_FAILURE() << "a negative max_reward_gap was accepted";
  } catch (const common::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("mixup.max_reward_gap"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mact::learner
