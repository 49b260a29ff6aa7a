// PPO with parameter sharing learns the 2-agent arena task (no obstacles)
// inside the test suite: the in-process PPO trainer end to end, evaluated on
// the fixed evaluation seeds with the deterministic policy, through the
// policy.bin it wrote (the file mact_evaluate and the gateway load).
#include <gtest/gtest.h>

#include "common/nn/gaussian_policy.h"
#include "common/policy/learned_policy.h"
#include "common/rollout/evaluation.h"
#include "common/sim/arena.h"
#include "common/util/config_error.h"
#include "learner/ppo_trainer.h"
#include "tests/common/process/process_test_util.h"

namespace mact::learner {
namespace {

TEST(PpoLearnsTest, TwoAgentsNoObstaclesReachNinetyPercentSuccess) {
  PpoTrainerConfig config;
  config.scenario.agents.num_agents = 2;
  config.scenario.arena.obstacles.clear();
  config.seed = 7;
  config.env_steps = 30'000;
  config.num_arenas = 4;
  config.n_steps = 256;
  config.eval_every = 10'000;
  config.eval_episodes = 20;
  config.progress_seconds = 30;
  const process::testing::ScratchDir dir("mact_ppo_learns_test");  // unique per run
  config.output_dir = dir.file("run");
  PpoTrainer trainer(config);
  CurvePoint last;
  int points = 0;
  trainer.run([&](const CurvePoint& p) {
    last = p;
    ++points;
  });
  EXPECT_EQ(last.env_steps, config.env_steps);
  EXPECT_EQ(points, 4);  // 0, 10k, 20k, 30k
  EXPECT_EQ(last.updates, trainer.ppo().gradient_steps());

  // Re-evaluate the saved policy on more seeds than the curve used.
  const std::uint64_t hash = common::Arena(config.scenario).obs_spec().hash();
  const common::GaussianPolicy saved =
      common::GaussianPolicy::load(config.output_dir + "/policy.bin", hash);
  common::GaussianMeanPolicy policy(saved, "ppo");
  const auto seeds = common::evaluation_seeds(50);
  const common::EvaluationResult eval = common::evaluate(config.scenario, policy, seeds);
  std::printf("ppo 2 agents, %lld env steps: success %.3f, danger %.4f, extra steps %.1f\n",
              static_cast<long long>(config.env_steps), eval.summary.success_rate,
              eval.summary.danger_rate, eval.summary.extra_steps);
  EXPECT_GE(eval.summary.success_rate, 0.9) << "arrived share " << eval.summary.arrived_share
                                            << ", danger rate " << eval.summary.danger_rate;
  EXPECT_LT(eval.summary.danger_rate, 0.03);

  // A second stage (init_checkpoint) starts from exactly this learner.
  PpoTrainerConfig stage2 = config;
  stage2.init_checkpoint = config.output_dir + "/checkpoint.bin";
  stage2.output_dir = config.output_dir + "_stage2";
  PpoTrainer second(stage2);
  EXPECT_EQ(second.ppo().gradient_steps(), trainer.ppo().gradient_steps());
  EXPECT_EQ(second.ppo().policy().network().parameters(), trainer.ppo().policy().network().parameters());
  PpoTrainerConfig missing = stage2;
  missing.init_checkpoint = config.output_dir + "/no_such_checkpoint.bin";
  EXPECT_THROW(PpoTrainer{missing}, common::ConfigError);
}

}  // namespace
}  // namespace mact::learner
