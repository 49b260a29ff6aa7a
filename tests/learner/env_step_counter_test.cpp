// EnvStepCounter: env steps (arena steps) from accepted chunks, as the
// in-process trainer counts them, whatever number of robots are active.
#include "learner/env_step_counter.h"

#include <gtest/gtest.h>

#include <cstdint>

#include "common/rollout/rollout.h"
#include "common/sim/scenario_config.h"

namespace mact::learner {
namespace {

common::TransitionChunk chunk(std::uint32_t actor, std::uint32_t incarnation, std::uint32_t agent,
                              std::uint64_t episode, std::uint32_t first_step, int steps) {
  common::TransitionChunk c;
  c.actor_id = actor;
  c.incarnation = incarnation;
  c.agent_id = agent;
  c.episode_id = episode;
  c.first_step = first_step;
  c.rewards.assign(static_cast<std::size_t>(steps), 0.0f);
  return c;
}

TEST(EnvStepCounterTest, RobotsOfOneEpisodeShareItsSteps) {
  EnvStepCounter counter;
  // Three robots, chunks of 50: 0-49 and 50-99 for all; robot 2 arrives
  // (stop mode) at step 70, robot 1 at step 120, robot 0 goes on to 130.
  EXPECT_EQ(counter.add(chunk(1, 1, 0, 7, 0, 50)), 50);
  EXPECT_EQ(counter.add(chunk(1, 1, 1, 7, 0, 50)), 0);
  EXPECT_EQ(counter.add(chunk(1, 1, 2, 7, 0, 50)), 0);
  EXPECT_EQ(counter.add(chunk(1, 1, 2, 7, 50, 20)), 20);
  EXPECT_EQ(counter.add(chunk(1, 1, 1, 7, 50, 50)), 30);
  EXPECT_EQ(counter.add(chunk(1, 1, 0, 7, 50, 50)), 0);
  EXPECT_EQ(counter.add(chunk(1, 1, 1, 7, 100, 20)), 20);
  EXPECT_EQ(counter.add(chunk(1, 1, 0, 7, 100, 30)), 10);
  // A resent or older chunk adds nothing.
  EXPECT_EQ(counter.add(chunk(1, 1, 0, 7, 50, 50)), 0);
}

TEST(EnvStepCounterTest, ArenasActorsAndIncarnationsAreSeparateEpisodes) {
  EnvStepCounter counter;
  EXPECT_EQ(counter.add(chunk(1, 1, 0, 7, 0, 50)), 50);
  EXPECT_EQ(counter.add(chunk(1, 1, 10, (1ULL << 32) + 7, 0, 50)), 50);  // another arena
  EXPECT_EQ(counter.add(chunk(2, 1, 0, 7, 0, 50)), 50);                  // another actor
  EXPECT_EQ(counter.add(chunk(1, 2, 0, 7, 0, 50)), 50);                  // restarted actor
  EXPECT_EQ(counter.add(chunk(1, 1, 0, 8, 0, 40)), 40);                  // the next episode
  EXPECT_EQ(counter.episodes_tracked(), 5u);
}

TEST(EnvStepCounterTest, EpisodeFirstSeenMidwayCountsFromItsFirstChunk) {
  EnvStepCounter counter;  // a resumed learner: the episode's first 150 steps went before the checkpoint
  EXPECT_EQ(counter.add(chunk(1, 1, 3, 7, 150, 50)), 50);
  EXPECT_EQ(counter.add(chunk(1, 1, 4, 7, 150, 50)), 0);
}

TEST(EnvStepCounterTest, ForgetsOldestEpisodesBeyondItsBound) {
  EnvStepCounter counter(2);
  EXPECT_EQ(counter.add(chunk(1, 1, 0, 1, 0, 50)), 50);
  EXPECT_EQ(counter.add(chunk(1, 1, 0, 2, 0, 50)), 50);
  EXPECT_EQ(counter.add(chunk(1, 1, 0, 3, 0, 50)), 50);
  EXPECT_EQ(counter.episodes_tracked(), 2u);
  EXPECT_EQ(counter.add(chunk(1, 1, 1, 3, 0, 50)), 0);   // still tracked
  EXPECT_EQ(counter.add(chunk(1, 1, 1, 1, 0, 50)), 50);  // forgotten: counts its own steps
}

// The counter on a real rollout (2-10 robots per episode, stop mode) gives
// the rollout's own env-step count, which transitions / agents does not.
TEST(EnvStepCounterTest, MatchesTheRolloutsEnvStepsWithInactiveRobots) {
  common::ScenarioConfig scenario = common::load_scenario_config("deploy/configs/heldout_layouts.yaml");
  scenario.arena.random.min_agents = 2;
  scenario.arena.random.max_agents = 10;
  scenario.episode.arrival_mode = common::ArrivalMode::kStop;
  common::RolloutConfig config;
  config.num_arenas = 2;
  config.chunk_length = 50;
  config.seed = 3;
  common::Rollout rollout(scenario, config);
  common::Rng rng(5);
  EnvStepCounter counter;
  std::int64_t counted = 0;
  std::int64_t transitions = 0;
  std::int64_t finished_steps = 0;
  int finished = 0;
  for (int step = 0; step < 3000; ++step) {
    rollout.act_random(rng);
    rollout.step(0);
    for (const common::TransitionChunk& c : rollout.ready_chunks()) {
      counted += counter.add(c);
      transitions += c.steps();
    }
    for (const common::EpisodeResult& e : rollout.finished_episodes()) {
      finished_steps += e.metrics.steps;
      ++finished;
    }
    rollout.clear_ready();
  }
  ASSERT_GE(finished, 4);
  // Every step of a finished episode is counted; what is missing is in
  // chunks still open (at most one chunk length per arena).
  EXPECT_GE(counted, finished_steps);
  EXPECT_LE(counted, rollout.env_steps());
  EXPECT_LT(rollout.env_steps() - counted, config.num_arenas * config.chunk_length);
  // transitions / agents falls far short (6 of 10 robots on average).
  EXPECT_LT(transitions / scenario.agents.num_agents, counted * 8 / 10);
}

}  // namespace
}  // namespace mact::learner
