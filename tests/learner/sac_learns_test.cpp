// SAC with parameter sharing learns the 2-agent arena task (no obstacles)
// inside the test suite: the in-process trainer end to end, evaluated on the
// fixed evaluation seeds with the deterministic policy.
#include <gtest/gtest.h>

#include "actor/evaluation.h"
#include "common/policy/learned_policy.h"
#include "learner/local_trainer.h"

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
  TrainerConfig config = two_agent_config(Algorithm::kSac, testing::TempDir() + "/mact_sac_learns");
  LocalTrainer trainer(config);
  CurvePoint last;
  trainer.run([&](const CurvePoint& p) { last = p; });
  EXPECT_EQ(last.env_steps, config.env_steps);

  // Re-evaluate the final policy on more seeds than the curve used.
  common::GaussianMeanPolicy policy(trainer.sac().policy(), "sac");
  const auto seeds = actor::evaluation_seeds(50);
  const actor::EvaluationResult eval = actor::evaluate(config.scenario, policy, seeds);
  EXPECT_GE(eval.summary.success_rate, 0.9) << "arrived share " << eval.summary.arrived_share
                                            << ", danger rate " << eval.summary.danger_rate;
  EXPECT_LT(eval.summary.danger_rate, 0.05);
}

}  // namespace
}  // namespace mact::learner
