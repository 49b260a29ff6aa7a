#include "common/rollout/rollout.h"

#include <gtest/gtest.h>

#include <map>
#include <set>
#include <tuple>

#include "common/replay/continuous_buffer.h"
#include "common/sim/scenario_config.h"
#include "common/util/config_error.h"

namespace mact::common {
namespace {

common::ScenarioConfig small_scenario() {
  common::ScenarioConfig s = common::load_scenario_config("deploy/configs/scenario_5.yaml");
  s.episode.max_steps = 60;  // several episodes per test
  s.episode.arrival_mode = common::ArrivalMode::kContinue;
  return s;
}

struct Key {
  std::uint32_t agent;
  std::uint64_t episode;
  auto operator<=>(const Key&) const = default;
};

// Chunks of every length reassemble into the same per-agent sequences, with
// unique agent ids over arenas, consecutive steps and an end only at the last step.
TEST(RolloutTest, ChunksAreConsecutiveStepsOfOneAgentInOneEpisode) {
  std::map<int, std::map<Key, std::vector<float>>> rewards_by_length;
  for (const int length : {1, 7, 50}) {
    RolloutConfig config;
    config.num_arenas = 3;
    config.chunk_length = length;
    config.actor_id = 4;
    config.incarnation = 9;
    config.seed = 11;
    Rollout rollout(small_scenario(), config);
    common::Rng rng(5);
    std::map<Key, std::uint32_t> next_step;
    std::map<Key, std::vector<float>>& rewards = rewards_by_length[length];
    std::set<Key> ended;
    int episodes = 0;
    for (int t = 0; t < 200; ++t) {
      rollout.act_random(rng);
      rollout.step(3);
      for (const common::TransitionChunk& c : rollout.ready_chunks()) {
        ASSERT_EQ(c.actor_id, 4u);
        ASSERT_EQ(c.incarnation, 9u);
        ASSERT_EQ(c.policy_version, 3u);
        ASSERT_LT(c.agent_id, 15u);
        ASSERT_LE(c.steps(), length);
        ASSERT_EQ(c.obs.size(), static_cast<std::size_t>(c.steps() * rollout.obs_dim()));
        ASSERT_EQ(c.next_obs_last.size(), static_cast<std::size_t>(rollout.obs_dim()));
        // The arena is the high half of the episode id; its agents are rows arena*5..arena*5+4.
        ASSERT_EQ(c.agent_id / 5, c.episode_id >> 32);
        const Key key{c.agent_id, c.episode_id};
        ASSERT_FALSE(ended.count(key)) << "a chunk after its episode ended";
        ASSERT_EQ(c.first_step, next_step[key]);
        next_step[key] = c.first_step + static_cast<std::uint32_t>(c.steps());
        rewards[key].insert(rewards[key].end(), c.rewards.begin(), c.rewards.end());
        for (int k = 0; k + 1 < c.steps(); ++k) ASSERT_EQ(c.terminals[static_cast<std::size_t>(k)], 0);
        if (c.truncated || c.terminals.back() == 1) ended.insert(key);
        else ASSERT_EQ(c.steps(), length) << "a chunk ends early only with its episode";
      }
      episodes += static_cast<int>(rollout.finished_episodes().size());
      rollout.clear_ready();
    }
    EXPECT_EQ(rollout.env_steps(), 600);
    EXPECT_GE(episodes, 9) << length;  // 60-step episodes in 3 arenas over 200 steps
    // Keep the finished episodes only: open chunks at the end differ by length.
    for (auto it = rewards.begin(); it != rewards.end();) it = ended.count(it->first) ? std::next(it) : rewards.erase(it);
    EXPECT_EQ(rewards.size(), 45u) << length;  // 15 agents x 3 finished episodes
  }
  // The step stream does not depend on the chunk length.
  EXPECT_TRUE(rewards_by_length[1] == rewards_by_length[7]);
  EXPECT_TRUE(rewards_by_length[1] == rewards_by_length[50]);
}

TEST(RolloutTest, ChunksFeedTheBufferWithoutDropsOrGaps) {
  RolloutConfig config;
  config.num_arenas = 2;
  config.chunk_length = 16;
  Rollout rollout(small_scenario(), config);
  common::ContinuousBufferConfig b;
  b.capacity = 100000;
  b.obs_dim = rollout.obs_dim();
  b.act_dim = 2;
  common::ContinuousTransitionBuffer buffer(b);
  common::Rng rng(1);
  for (int t = 0; t < 150; ++t) {
    rollout.act_random(rng);
    rollout.step(0);
    for (const common::TransitionChunk& c : rollout.ready_chunks()) {
      ASSERT_EQ(buffer.add_chunk(c), common::ChunkStatus::kAccepted);
    }
    rollout.clear_ready();
  }
  EXPECT_EQ(buffer.counters().dropped_total(), 0u);
  EXPECT_EQ(buffer.counters().gaps, 0u);
  EXPECT_EQ(buffer.counters().continuity_breaks, 0u);
  // Continue mode: every agent acts every step until the episode ends.
  EXPECT_EQ(static_cast<std::int64_t>(buffer.counters().steps_accepted) + 0,
            buffer.size());
  // One segment per (agent, episode) started: 10 agents x (2 full + 1 open episodes) = 30, of
  // which the open ones have no chunk yet only when their step count is below 16.
  EXPECT_EQ(buffer.counters().segments_started, 30u);
}

TEST(RolloutTest, ConfigIsValidated) {
  RolloutConfig config;
  config.chunk_length = 0;
  EXPECT_THROW(Rollout(small_scenario(), config), common::ConfigError);
  config.chunk_length = 10;
  config.num_arenas = 0;
  EXPECT_THROW(Rollout(small_scenario(), config), common::ConfigError);
}

}  // namespace
}  // namespace mact::common
