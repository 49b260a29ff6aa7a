#include "common/rollout/evaluation.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "common/nn/gaussian_policy.h"
#include "common/policy/learned_policy.h"
#include "common/sim/observation.h"
#include "common/util/rng.h"

namespace mact::common {
namespace {

// Every number of two episodes, compared bit for bit.
void expect_identical(const common::EpisodeMetrics& a, const common::EpisodeMetrics& b,
                      const std::string& where) {
  SCOPED_TRACE(where);
  EXPECT_EQ(a.success, b.success);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.num_arrived, b.num_arrived);
  EXPECT_EQ(a.collisions, b.collisions);
  EXPECT_EQ(a.danger_rate, b.danger_rate);
  EXPECT_EQ(a.mean_return, b.mean_return);
  ASSERT_EQ(a.agents.size(), b.agents.size());
  for (std::size_t i = 0; i < a.agents.size(); ++i) {
    EXPECT_EQ(a.agents[i].path_length, b.agents[i].path_length) << "agent " << i;
    EXPECT_EQ(a.agents[i].final_goal_distance, b.agents[i].final_goal_distance) << "agent " << i;
    EXPECT_EQ(a.agents[i].episode_return, b.agents[i].episode_return) << "agent " << i;
  }
}

// The same learned policy and seeds give bit-identical episodes whatever
// max_parallel is (per-arena batching): the batched MLP product rounds a row
// with the rows around it, which once made one PPO episode 49 collisions in
// one run and 47 in another. This setting is sensitive to it: batched across
// arenas (the old evaluate()), 2 of these 7 episodes differed between
// max_parallel 1 and 7 (measured on the development machine, AVX-512).
TEST(EvaluationTest, PerArenaBatchingIsIndependentOfParallel) {
  common::ScenarioConfig scenario;
  scenario.agents.num_agents = 5;
  scenario.episode.max_steps = 300;
  const common::ObservationSpec spec = common::make_observation_spec(scenario);
  common::Rng rng(17);
  const common::GaussianPolicy network(spec.dim(), 2, {64, 64}, spec.hash(), rng);
  common::GaussianMeanPolicy policy(network, "random");
  const std::vector<std::uint64_t> seeds = evaluation_seeds(7);

  const EvaluationResult one = evaluate(scenario, policy, seeds, 1);
  ASSERT_EQ(one.episodes.size(), seeds.size());
  for (const int parallel : {2, 3, 7, 16}) {
    const EvaluationResult other = evaluate(scenario, policy, seeds, parallel);
    ASSERT_EQ(other.episodes.size(), seeds.size());
    for (std::size_t k = 0; k < seeds.size(); ++k) {
      expect_identical(one.episodes[k], other.episodes[k],
                       "parallel " + std::to_string(parallel) + ", episode " + std::to_string(k));
    }
    EXPECT_EQ(other.summary.danger_rate, one.summary.danger_rate);
    EXPECT_EQ(other.summary.mean_return, one.summary.mean_return);
  }
}

}  // namespace
}  // namespace mact::common
