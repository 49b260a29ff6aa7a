#include "learner/learner_core.h"

#include <gtest/gtest.h>

#include "common/sim/arena.h"
#include "common/sim/scenario_config.h"

namespace mact::learner {
namespace {

common::TransitionChunk make_chunk(int obs_dim, std::uint32_t agent, std::uint64_t episode, std::uint32_t first,
                                   int steps, std::uint64_t version, std::uint32_t incarnation = 1) {
  common::TransitionChunk c;
  c.actor_id = 1;
  c.incarnation = incarnation;
  c.agent_id = agent;
  c.episode_id = episode;
  c.first_step = first;
  c.obs_dim = obs_dim;
  c.act_dim = 2;
  c.policy_version = version;
  for (int k = 0; k < steps; ++k) {
    for (int j = 0; j < obs_dim; ++j) c.obs.push_back(0.01f * static_cast<float>(first + k) + 0.001f * j);
    c.actions.push_back(0.5f);
    c.actions.push_back(-0.5f);
    c.rewards.push_back(0.1f);
    c.terminals.push_back(0);
  }
  for (int j = 0; j < obs_dim; ++j) c.next_obs_last.push_back(0.01f * static_cast<float>(first + steps) + 0.001f * j);
  return c;
}

class LearnerCoreTest : public ::testing::Test {
 protected:
  LearnerCoreTest() : arena_(common::load_scenario_config("deploy/configs/scenario_5.yaml")) {}
  LearnerCore make(std::optional<std::uint64_t> max_lag) {
    LearnerCoreConfig c;
    c.buffer.capacity = 10000;
    c.sac.hidden_sizes = {16, 16};
    c.sac.batch_size = 8;
    c.max_policy_lag = max_lag;
    return LearnerCore(c, arena_.obs_spec(), arena_.obs_dim(), 2, 3);
  }
  common::Arena arena_;
};

TEST_F(LearnerCoreTest, DropsStaleAndUnknownVersionsAndMeasuresLag) {
  LearnerCore core = make(5);
  const int d = arena_.obs_dim();
  EXPECT_EQ(core.ingest(make_chunk(d, 0, 1, 0, 10, 1)), IngestStatus::kBadVersion);  // none published yet
  for (int v = 0; v < 10; ++v) core.next_policy_version();
  EXPECT_EQ(core.ingest(make_chunk(d, 0, 1, 0, 10, 4)), IngestStatus::kStale);  // lag 6 > 5
  EXPECT_EQ(core.ingest(make_chunk(d, 0, 1, 0, 10, 5)), IngestStatus::kAccepted);  // lag 5
  EXPECT_EQ(core.ingest(make_chunk(d, 0, 1, 10, 10, 10)), IngestStatus::kAccepted);  // lag 0
  EXPECT_EQ(core.ingest(make_chunk(d, 0, 1, 20, 10, 11)), IngestStatus::kBadVersion);
  EXPECT_EQ(core.counters().dropped_stale, 1u);
  EXPECT_EQ(core.counters().dropped_bad_version, 2u);
  EXPECT_EQ(core.buffer().size(), 20);
  EXPECT_DOUBLE_EQ(core.mean_policy_lag(), 2.5);
}

TEST_F(LearnerCoreTest, DuplicatesAndGapsAreCountedAndNeverMixedAcross) {
  LearnerCore core = make(std::nullopt);
  const int d = arena_.obs_dim();
  core.next_policy_version();
  common::ChunkStatus status;
  EXPECT_EQ(core.ingest(make_chunk(d, 0, 1, 0, 10, 1), &status), IngestStatus::kAccepted);
  EXPECT_EQ(core.ingest(make_chunk(d, 0, 1, 0, 10, 1), &status), IngestStatus::kBuffer);  // duplicate
  EXPECT_EQ(status, common::ChunkStatus::kOutOfOrder);
  EXPECT_EQ(core.ingest(make_chunk(d, 0, 1, 20, 10, 1)), IngestStatus::kAccepted);  // steps 10..19 lost
  EXPECT_EQ(core.buffer().counters().gaps, 1u);
  EXPECT_EQ(core.buffer().num_segments(), 2);
  EXPECT_EQ(core.buffer().num_pairs(), 18);  // 9 + 9: no pair across the gap
}

// An actor restarted with the same id: its episode ids start again, and are accepted.
TEST_F(LearnerCoreTest, ANewIncarnationIsANewSequenceAndAnOldOneIsRefused) {
  LearnerCore core = make(std::nullopt);
  const int d = arena_.obs_dim();
  core.next_policy_version();
  EXPECT_EQ(core.ingest(make_chunk(d, 0, 7, 0, 10, 1, 100)), IngestStatus::kAccepted);
  EXPECT_EQ(core.ingest(make_chunk(d, 0, 1, 0, 10, 1, 101)), IngestStatus::kAccepted);  // episode 1 < 7
  EXPECT_EQ(core.buffer().counters().new_incarnations, 1u);
  EXPECT_EQ(core.ingest(make_chunk(d, 0, 8, 0, 10, 1, 100)), IngestStatus::kBuffer);  // the old one is gone
  EXPECT_EQ(core.buffer().size(), 20);
  EXPECT_EQ(core.buffer().num_pairs(), 18);
}

TEST_F(LearnerCoreTest, UpdatesOnlyWithABatchAndBetaIsChecked) {
  LearnerCore core = make(std::nullopt);
  const int d = arena_.obs_dim();
  core.next_policy_version();
  EXPECT_FALSE(core.can_update());
  core.ingest(make_chunk(d, 0, 1, 0, 10, 1));
  ASSERT_TRUE(core.can_update());
  common::Rng rng(2);
  core.update(rng);
  EXPECT_EQ(core.updates(), 1);
  EXPECT_EQ(core.counters().mixed_rows, 8);  // MACT mixes at beta 1
  core.set_beta(0.25f);
  EXPECT_FLOAT_EQ(core.beta(), 0.25f);
  EXPECT_DEATH(core.set_beta(0.0f), "beta");
}

}  // namespace
}  // namespace mact::learner
