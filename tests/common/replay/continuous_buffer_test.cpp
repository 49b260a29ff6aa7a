#include "common/replay/continuous_buffer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <numeric>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "common/nn/serialization.h"
#include "common/util/config_error.h"

namespace mact::common {
namespace {

// Observations encode where they come from, so a sampled row can be traced:
// obs[0] = actor * 100 + agent, obs[1] = episode, obs[2] = step, obs[3] = 0.25 * step.
constexpr int kObsDim = 4;
constexpr int kActDim = 2;

std::vector<float> encode_obs(std::uint32_t actor, std::uint32_t agent, std::uint64_t episode,
                              std::uint32_t step) {
  return {static_cast<float>(actor * 100 + agent), static_cast<float>(episode),
          static_cast<float>(step), 0.25f * static_cast<float>(step)};
}

float reward_of(std::uint32_t step) { return 0.5f * static_cast<float>(step) - 1.0f; }

TransitionChunk make_chunk(std::uint32_t actor, std::uint32_t agent, std::uint64_t episode,
                           std::uint32_t first_step, int steps, bool terminal_last = false,
                           bool truncated = false) {
  TransitionChunk chunk;
  chunk.actor_id = actor;
  chunk.agent_id = agent;
  chunk.episode_id = episode;
  chunk.first_step = first_step;
  chunk.obs_dim = kObsDim;
  chunk.act_dim = kActDim;
  for (int k = 0; k < steps; ++k) {
    const std::uint32_t step = first_step + static_cast<std::uint32_t>(k);
    const auto obs = encode_obs(actor, agent, episode, step);
    chunk.obs.insert(chunk.obs.end(), obs.begin(), obs.end());
    // action[0] carries the step too, so action rows can be traced.
    chunk.actions.push_back(static_cast<float>(step) / 1000.0f);
    chunk.actions.push_back(-0.5f);
    chunk.rewards.push_back(reward_of(step));
    chunk.terminals.push_back(terminal_last && k + 1 == steps ? 1 : 0);
  }
  chunk.truncated = truncated;
  chunk.next_obs_last =
      encode_obs(actor, agent, episode, first_step + static_cast<std::uint32_t>(steps));
  return chunk;
}

ContinuousBufferConfig small_config(std::int64_t capacity) {
  ContinuousBufferConfig config;
  config.capacity = capacity;
  config.obs_dim = kObsDim;
  config.act_dim = kActDim;
  return config;
}

void add_steps(ContinuousTransitionBuffer& buffer, std::uint32_t actor, std::uint32_t agent,
               std::uint64_t episode, std::uint32_t first, std::uint32_t last_inclusive,
               bool end_episode) {
  for (std::uint32_t step = first; step <= last_inclusive; ++step) {
    const auto obs = encode_obs(actor, agent, episode, step);
    const auto next = encode_obs(actor, agent, episode, step + 1);
    const std::vector<float> action{static_cast<float>(step) / 1000.0f, -0.5f};
    ASSERT_EQ(buffer.add_step(actor, agent, episode, step, obs, action, reward_of(step), false,
                              next, end_episode && step == last_inclusive),
              ChunkStatus::kAccepted);
  }
}

// Checks every invariant a sampled transition row must satisfy.
void expect_consistent_transition(const TransitionBatch& b, int row) {
  ASSERT_EQ(b.next_obs(row, 0), b.obs(row, 0)) << "next_obs from another agent";
  ASSERT_EQ(b.next_obs(row, 1), b.obs(row, 1)) << "next_obs from another episode";
  ASSERT_EQ(b.next_obs(row, 2), b.obs(row, 2) + 1.0f) << "next_obs is not the next step";
  const auto step = static_cast<std::uint32_t>(b.obs(row, 2));
  ASSERT_EQ(b.obs(row, 3), 0.25f * static_cast<float>(step));
  ASSERT_EQ(b.action(row, 0), static_cast<float>(step) / 1000.0f) << "action of another step";
  ASSERT_EQ(b.reward[row], reward_of(step)) << "reward of another step";
}

void expect_valid_pairs(const TransitionBatch& t, const TransitionBatch& t1) {
  ASSERT_EQ(t.size(), t1.size());
  for (int row = 0; row < t.size(); ++row) {
    expect_consistent_transition(t, row);
    expect_consistent_transition(t1, row);
    for (int j = 0; j < kObsDim; ++j) {
      ASSERT_EQ(t.next_obs(row, j), t1.obs(row, j)) << "t.next_obs != t1.obs";
    }
    ASSERT_EQ(t.terminal[row], 0.0f) << "a terminal step starts a pair";
  }
}

// A hand-built buffer: two chunks of one segment, a gap (lost chunk), a
// terminal episode end, a truncated episode, an interleaved second agent, and
// a third agent fed step by step.
class HandBuiltBuffer : public ::testing::Test {
 protected:
  HandBuiltBuffer() : buffer_(small_config(1000)) {
    auto add = [&](const TransitionChunk& c) {
      ASSERT_EQ(buffer_.add_chunk(c), ChunkStatus::kAccepted);
    };
    add(make_chunk(1, 0, 5, 0, 10));          // steps 0..9
    add(make_chunk(1, 1, 5, 0, 8));           // other agent, interleaved
    add(make_chunk(1, 0, 5, 10, 10));         // 10..19 continues the segment
    add(make_chunk(1, 1, 5, 8, 8));           // 8..15 continues
    add(make_chunk(1, 0, 5, 25, 5, true));    // 20..24 lost: gap; 29 terminal
    add(make_chunk(1, 0, 6, 0, 5, false, true));  // new episode, truncated at 4
    add_steps(buffer_, 2, 0, 3, 0, 20, true);  // 21 steps one by one
  }
  ContinuousTransitionBuffer buffer_;
};

TEST_F(HandBuiltBuffer, CountsTransitionsPairsAndSegments) {
  // Transitions: 20 + 5 + 5 (actor 1 agent 0) + 16 (agent 1) + 21 (actor 2).
  EXPECT_EQ(buffer_.size(), 67);
  // Pairs: 19 over steps 0..19 (incl. the chunk boundary 9->10), 4 after the
  // gap, 4 in episode 6, 15 for agent 1, 20 for actor 2.
  EXPECT_EQ(buffer_.num_pairs(), 62);
  EXPECT_EQ(buffer_.num_segments(), 5);
  EXPECT_EQ(buffer_.counters().gaps, 1u);
  EXPECT_EQ(buffer_.counters().segments_started, 5u);
  EXPECT_EQ(buffer_.counters().dropped_total(), 0u);
  // Stored once: one record per transition plus one tail per segment.
  EXPECT_EQ(buffer_.bytes_used(),
            72 * ContinuousTransitionBuffer::bytes_per_slot(kObsDim, kActDim));
}

TEST_F(HandBuiltBuffer, SampledPairsNeverCrossEpisodeGapOrAgent) {
  common::Rng rng(7);
  TransitionBatch t;
  TransitionBatch t1;
  std::set<std::tuple<float, float, float>> starts;
  for (int round = 0; round < 100; ++round) {
    buffer_.sample_pairs(256, rng, t, t1);
    expect_valid_pairs(t, t1);
    if (HasFatalFailure()) return;
    for (int row = 0; row < t.size(); ++row) starts.insert({t.obs(row, 0), t.obs(row, 1), t.obs(row, 2)});
  }
  // Every pair start is reachable, and no other.
  EXPECT_EQ(static_cast<std::int64_t>(starts.size()), buffer_.num_pairs());
  EXPECT_EQ(starts.count({100.0f, 5.0f, 9.0f}), 1u) << "chunk-boundary pair 9->10 missing";
  EXPECT_EQ(starts.count({100.0f, 5.0f, 19.0f}), 0u) << "pair across the gap";
  EXPECT_EQ(starts.count({100.0f, 5.0f, 29.0f}), 0u) << "terminal step starts a pair";
  EXPECT_EQ(starts.count({100.0f, 6.0f, 4.0f}), 0u) << "pair past the episode end";
}

TEST_F(HandBuiltBuffer, SampledTransitionsAreConsistentAndTerminalOnlyAtEpisodeEnd) {
  common::Rng rng(8);
  TransitionBatch b;
  std::set<std::tuple<float, float, float>> seen;
  for (int round = 0; round < 100; ++round) {
    buffer_.sample(256, rng, b);
    for (int row = 0; row < b.size(); ++row) {
      expect_consistent_transition(b, row);
      if (HasFatalFailure()) return;
      const bool is_terminal_step = b.obs(row, 0) == 100.0f && b.obs(row, 1) == 5.0f &&
                                    b.obs(row, 2) == 29.0f;
      ASSERT_EQ(b.terminal[row], is_terminal_step ? 1.0f : 0.0f);
      seen.insert({b.obs(row, 0), b.obs(row, 1), b.obs(row, 2)});
    }
  }
  EXPECT_EQ(static_cast<std::int64_t>(seen.size()), buffer_.size());
}

TEST_F(HandBuiltBuffer, SampleWithSuccessorPairsOrRepeatsTheRow) {
  common::Rng rng(9);
  TransitionBatch t;
  TransitionBatch t1;
  int successors = 0;
  int repeats = 0;
  int terminals = 0;
  for (int round = 0; round < 50; ++round) {
    buffer_.sample_with_successor(256, rng, t, t1);
    for (int row = 0; row < t.size(); ++row) {
      expect_consistent_transition(t, row);
      expect_consistent_transition(t1, row);
      if (HasFatalFailure()) return;
      const bool same_row = t.obs.row(row) == t1.obs.row(row);
      if (same_row) {
        ++repeats;
        ASSERT_TRUE(t.action.row(row) == t1.action.row(row));
        ASSERT_EQ(t.reward[row], t1.reward[row]);
        ASSERT_EQ(t.terminal[row], t1.terminal[row]);
        // Only steps without a stored successor: the terminal step, the step
        // before the gap, the ends of the truncated/ended episodes.
        const float key = t.obs(row, 0);
        const float episode = t.obs(row, 1);
        const float step = t.obs(row, 2);
        const bool no_successor = (key == 100.0f && episode == 5.0f && (step == 19.0f || step == 29.0f)) ||
                                  (key == 100.0f && episode == 6.0f && step == 4.0f) ||
                                  (key == 101.0f && step == 15.0f) || (key == 200.0f && step == 20.0f);
        ASSERT_TRUE(no_successor) << "step " << step << " of " << key << " has a successor";
      } else {
        ++successors;
        for (int j = 0; j < kObsDim; ++j) ASSERT_EQ(t.next_obs(row, j), t1.obs(row, j));
        ASSERT_EQ(t.terminal[row], 0.0f);
      }
      if (t.terminal[row] == 1.0f) ++terminals;
    }
  }
  // 62 of 67 transitions have a successor; the terminal step is sampled too.
  EXPECT_NEAR(static_cast<double>(repeats) / (repeats + successors), 5.0 / 67.0, 0.02);
  EXPECT_GT(terminals, 0);
}

TEST(ContinuousBuffer, SamplingIsUniform) {
  // 10 one-step episodes: half the records are tails, which sample() rejects.
  ContinuousTransitionBuffer buffer(small_config(100));
  for (std::uint64_t episode = 0; episode < 10; ++episode) {
    ASSERT_EQ(buffer.add_chunk(make_chunk(0, 0, episode, 0, 1, true)), ChunkStatus::kAccepted);
  }
  ASSERT_EQ(buffer.size(), 10);
  EXPECT_EQ(buffer.num_pairs(), 0);
  common::Rng rng(3);
  TransitionBatch b;
  std::vector<int> counts(10, 0);
  for (int round = 0; round < 200; ++round) {
    buffer.sample(500, rng, b);
    for (int row = 0; row < b.size(); ++row) ++counts[static_cast<std::size_t>(b.obs(row, 1))];
  }
  for (int count : counts) EXPECT_NEAR(count, 10000, 500);  // ~5 sigma
}

TEST(ContinuousBuffer, PairSamplingIsUniform) {
  ContinuousTransitionBuffer buffer(small_config(100));
  ASSERT_EQ(buffer.add_chunk(make_chunk(0, 0, 0, 0, 6)), ChunkStatus::kAccepted);  // 5 pairs
  ASSERT_EQ(buffer.add_chunk(make_chunk(0, 1, 0, 0, 6)), ChunkStatus::kAccepted);  // 5 pairs
  ASSERT_EQ(buffer.num_pairs(), 10);
  common::Rng rng(4);
  TransitionBatch t;
  TransitionBatch t1;
  std::vector<int> counts(10, 0);
  for (int round = 0; round < 200; ++round) {
    buffer.sample_pairs(500, rng, t, t1);
    for (int row = 0; row < t.size(); ++row) {
      ++counts[static_cast<std::size_t>(t.obs(row, 0) * 5 + t.obs(row, 2))];
    }
  }
  for (int count : counts) EXPECT_NEAR(count, 10000, 500);
}

TEST(ContinuousBuffer, CapacityRespectedAndEvictionIsFifo) {
  ContinuousTransitionBuffer buffer(small_config(50));
  add_steps(buffer, 0, 0, 0, 0, 199, false);  // 200 records written as one segment + tail
  EXPECT_EQ(buffer.size(), 49);  // 50 records: 49 transitions and the tail
  EXPECT_EQ(buffer.num_pairs(), 48);
  EXPECT_EQ(buffer.num_segments(), 1);
  EXPECT_EQ(buffer.counters().records_evicted, 201u - 50u);
  EXPECT_EQ(buffer.bytes_used(), buffer.bytes_reserved());
  common::Rng rng(5);
  TransitionBatch b;
  float lowest = 1e9f;
  float highest = -1.0f;
  for (int round = 0; round < 50; ++round) {
    buffer.sample(256, rng, b);
    lowest = std::min(lowest, b.obs.col(2).minCoeff());
    highest = std::max(highest, b.obs.col(2).maxCoeff());
  }
  EXPECT_EQ(lowest, 151.0f) << "the oldest 151 steps must be evicted first";
  EXPECT_EQ(highest, 199.0f);
}

TEST(ContinuousBuffer, RandomStreamKeepsInvariantsUnderEviction) {
  // Interleaved agents, random chunk sizes, lost chunks, episode ends and a
  // ring small enough to evict constantly.
  ContinuousTransitionBuffer buffer(small_config(97));
  common::Rng rng(11);
  std::uniform_int_distribution<int> pick_agent(0, 5);
  std::uniform_int_distribution<int> pick_steps(1, 7);
  std::uniform_int_distribution<int> pick_event(0, 9);
  std::vector<std::uint64_t> episode(6, 0);
  std::vector<std::uint32_t> next_step(6, 0);
  TransitionBatch t;
  TransitionBatch t1;
  for (int iter = 0; iter < 3000; ++iter) {
    const int agent = pick_agent(rng);
    const auto a = static_cast<std::size_t>(agent);
    const int steps = pick_steps(rng);
    const int event = pick_event(rng);
    if (event == 0) next_step[a] += 3;  // a lost chunk
    const bool terminal = event == 1;
    const bool truncated = event == 2;
    ASSERT_EQ(buffer.add_chunk(make_chunk(agent / 3, agent % 3, episode[a], next_step[a], steps,
                                          terminal, truncated)),
              ChunkStatus::kAccepted);
    next_step[a] += static_cast<std::uint32_t>(steps);
    if (terminal || truncated) {
      ++episode[a];
      next_step[a] = 0;
    }
    ASSERT_LE(buffer.size(), 97);
    ASSERT_LE(buffer.size() + buffer.num_segments(), 97);
    if (buffer.num_pairs() > 0) {
      buffer.sample_pairs(16, rng, t, t1);
      expect_valid_pairs(t, t1);
      if (HasFatalFailure()) return;
    }
    buffer.sample(16, rng, t);
    for (int row = 0; row < t.size(); ++row) expect_consistent_transition(t, row);
    if (HasFatalFailure()) return;
  }
  EXPECT_GT(buffer.counters().records_evicted, 10000u);
  EXPECT_EQ(buffer.counters().dropped_total(), 0u);
}

TEST(ContinuousBuffer, ContinuationThatDoesNotMatchTheTailStartsANewSegment) {
  ContinuousTransitionBuffer buffer(small_config(100));
  ASSERT_EQ(buffer.add_chunk(make_chunk(0, 0, 0, 0, 5)), ChunkStatus::kAccepted);
  TransitionChunk next = make_chunk(0, 0, 0, 5, 5);
  next.obs[3] += 1.0f;  // obs of step 5 differs from the stored next_obs of step 4
  ASSERT_EQ(buffer.add_chunk(next), ChunkStatus::kAccepted);
  EXPECT_EQ(buffer.counters().continuity_breaks, 1u);
  EXPECT_EQ(buffer.num_segments(), 2);
  EXPECT_EQ(buffer.num_pairs(), 8);  // 4 + 4, no pair 4->5
  EXPECT_EQ(buffer.size(), 10);
}

TEST(ContinuousBuffer, BadChunksAreDroppedAndCounted) {
  ContinuousTransitionBuffer buffer(small_config(20));
  ASSERT_EQ(buffer.add_chunk(make_chunk(0, 0, 3, 0, 4)), ChunkStatus::kAccepted);
  const std::int64_t size_before = buffer.size();
  const std::int64_t pairs_before = buffer.num_pairs();

  TransitionChunk wrong_dims = make_chunk(0, 1, 0, 0, 3);
  wrong_dims.obs_dim = kObsDim + 1;
  EXPECT_EQ(buffer.add_chunk(wrong_dims), ChunkStatus::kBadDims);
  TransitionChunk wrong_act = make_chunk(0, 1, 0, 0, 3);
  wrong_act.act_dim = 1;
  EXPECT_EQ(buffer.add_chunk(wrong_act), ChunkStatus::kBadDims);

  TransitionChunk short_obs = make_chunk(0, 1, 0, 0, 3);
  short_obs.obs.pop_back();
  EXPECT_EQ(buffer.add_chunk(short_obs), ChunkStatus::kBadSize);
  TransitionChunk long_actions = make_chunk(0, 1, 0, 0, 3);
  long_actions.actions.push_back(0.0f);
  EXPECT_EQ(buffer.add_chunk(long_actions), ChunkStatus::kBadSize);
  TransitionChunk few_terminals = make_chunk(0, 1, 0, 0, 3);
  few_terminals.terminals.pop_back();
  EXPECT_EQ(buffer.add_chunk(few_terminals), ChunkStatus::kBadSize);
  TransitionChunk no_next = make_chunk(0, 1, 0, 0, 3);
  no_next.next_obs_last.clear();
  EXPECT_EQ(buffer.add_chunk(no_next), ChunkStatus::kBadSize);
  TransitionChunk empty = make_chunk(0, 1, 0, 0, 0);
  EXPECT_EQ(buffer.add_chunk(empty), ChunkStatus::kBadSize);
  TransitionChunk step_overflow = make_chunk(0, 1, 0, 0, 3);
  step_overflow.first_step = std::numeric_limits<std::uint32_t>::max() - 1;
  EXPECT_EQ(buffer.add_chunk(step_overflow), ChunkStatus::kBadSize);

  TransitionChunk nan_obs = make_chunk(0, 1, 0, 0, 3);
  nan_obs.obs[5] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(buffer.add_chunk(nan_obs), ChunkStatus::kNonFinite);
  TransitionChunk inf_reward = make_chunk(0, 1, 0, 0, 3);
  inf_reward.rewards[1] = std::numeric_limits<float>::infinity();
  EXPECT_EQ(buffer.add_chunk(inf_reward), ChunkStatus::kNonFinite);
  TransitionChunk nan_action = make_chunk(0, 1, 0, 0, 3);
  nan_action.actions[0] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(buffer.add_chunk(nan_action), ChunkStatus::kNonFinite);
  TransitionChunk nan_next = make_chunk(0, 1, 0, 0, 3);
  nan_next.next_obs_last[0] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(buffer.add_chunk(nan_next), ChunkStatus::kNonFinite);

  TransitionChunk mid_terminal = make_chunk(0, 1, 0, 0, 3);
  mid_terminal.terminals[1] = 1;
  EXPECT_EQ(buffer.add_chunk(mid_terminal), ChunkStatus::kBadTerminal);
  TransitionChunk bad_flag = make_chunk(0, 1, 0, 0, 3);
  bad_flag.terminals[2] = 2;
  EXPECT_EQ(buffer.add_chunk(bad_flag), ChunkStatus::kBadTerminal);

  EXPECT_EQ(buffer.add_chunk(make_chunk(0, 0, 2, 0, 3)), ChunkStatus::kOutOfOrder);  // old episode
  EXPECT_EQ(buffer.add_chunk(make_chunk(0, 0, 3, 2, 3)), ChunkStatus::kOutOfOrder);  // overlap
  EXPECT_EQ(buffer.add_chunk(make_chunk(0, 0, 3, 0, 4)), ChunkStatus::kOutOfOrder);  // replay
  EXPECT_EQ(buffer.add_chunk(make_chunk(0, 1, 0, 0, 20)), ChunkStatus::kTooLarge);

  const std::vector<float> obs3(3, 0.0f);
  const std::vector<float> obs(kObsDim, 0.0f);
  const std::vector<float> act(kActDim, 0.0f);
  EXPECT_EQ(buffer.add_step(0, 2, 0, 0, obs3, act, 0.0f, false, obs, false),
            ChunkStatus::kBadSize);

  EXPECT_EQ(buffer.size(), size_before) << "a dropped chunk changed the buffer";
  EXPECT_EQ(buffer.num_pairs(), pairs_before);
  const BufferCounters& c = buffer.counters();
  EXPECT_EQ(c.dropped[static_cast<std::size_t>(ChunkStatus::kBadDims)], 2u);
  EXPECT_EQ(c.dropped[static_cast<std::size_t>(ChunkStatus::kBadSize)], 7u);
  EXPECT_EQ(c.dropped[static_cast<std::size_t>(ChunkStatus::kNonFinite)], 4u);
  EXPECT_EQ(c.dropped[static_cast<std::size_t>(ChunkStatus::kBadTerminal)], 2u);
  EXPECT_EQ(c.dropped[static_cast<std::size_t>(ChunkStatus::kOutOfOrder)], 3u);
  EXPECT_EQ(c.dropped[static_cast<std::size_t>(ChunkStatus::kTooLarge)], 1u);
  EXPECT_EQ(c.dropped_total(), 19u);
  EXPECT_EQ(c.chunks_accepted, 1u);

  // The sequence still continues normally after the rejected chunks.
  EXPECT_EQ(buffer.add_chunk(make_chunk(0, 0, 3, 4, 2, true)), ChunkStatus::kAccepted);
  EXPECT_EQ(buffer.num_pairs(), pairs_before + 2);
  // ...and nothing follows its terminal step.
  EXPECT_EQ(buffer.add_chunk(make_chunk(0, 0, 3, 6, 2)), ChunkStatus::kOutOfOrder);
}

TEST(ContinuousBuffer, BytesPerStoredTransition) {
  ContinuousBufferConfig config;
  config.capacity = 4096;
  config.obs_dim = 54;
  config.act_dim = 2;
  ContinuousTransitionBuffer buffer(config);
  // 4*(54 + 2) + 4 reward + 4 link + 4 pair position + 4 pair index + 1 flags.
  EXPECT_EQ(ContinuousTransitionBuffer::bytes_per_slot(54, 2), 241u);
  TransitionChunk chunk;
  chunk.obs_dim = 54;
  chunk.act_dim = 2;
  chunk.obs.assign(50 * 54, 0.1f);
  chunk.actions.assign(50 * 2, 0.2f);
  chunk.rewards.assign(50, 0.3f);
  chunk.terminals.assign(50, 0);
  chunk.next_obs_last.assign(54, 0.1f);
  for (std::uint32_t first = 0; first < 1000; first += 50) {
    chunk.first_step = first;
    ASSERT_EQ(buffer.add_chunk(chunk), ChunkStatus::kAccepted);
  }
  ASSERT_EQ(buffer.size(), 1000);
  ASSERT_EQ(buffer.num_segments(), 1);
  // One segment of 1000 steps: 1001 records.
  EXPECT_NEAR(buffer.bytes_per_transition(), 241.0 * 1001.0 / 1000.0, 1e-9);
  const double payload = (54 + 2 + 2) * 4;  // obs, action, reward, terminal
  EXPECT_LT(buffer.bytes_per_transition(), payload + 16.0);
  EXPECT_LT(buffer.bytes_per_transition(), 0.6 * (2 * 54 + 2 + 2) * 4);  // vs obs + next_obs
  EXPECT_EQ(buffer.bytes_reserved(), 4096u * 241u);
}

TEST(ContinuousBuffer, ConfigIsValidated) {
  ContinuousBufferConfig config = small_config(1);
  EXPECT_THROW(ContinuousTransitionBuffer{config}, common::ConfigError);
  config = small_config(10);
  config.obs_dim = 0;
  EXPECT_THROW(ContinuousTransitionBuffer{config}, common::ConfigError);
  config = small_config(10);
  config.act_dim = -1;
  EXPECT_THROW(ContinuousTransitionBuffer{config}, common::ConfigError);
  config = small_config(10);
  config.max_sequences = 0;
  EXPECT_THROW(ContinuousTransitionBuffer{config}, common::ConfigError);
}

TEST(ContinuousBuffer, SequenceTableIsBounded) {
  ContinuousBufferConfig config = small_config(10);
  config.max_sequences = 2;
  ContinuousTransitionBuffer buffer(config);
  for (std::uint32_t agent = 0; agent < 6; ++agent) {
    ASSERT_EQ(buffer.add_chunk(make_chunk(0, agent, 0, 0, 1)), ChunkStatus::kAccepted);
  }
  // Records 10: agents 0..4 each wrote 2; agent 5 evicted agent 0's. Tracking
  // forgot sequences whose tails were evicted, or stopped tracking.
  EXPECT_LE(buffer.size(), 5);
  EXPECT_GT(buffer.counters().untracked_sequences, 0u);
}

// ---- checkpoints (write / read) --------------------------------------------

std::string serialize(const ContinuousTransitionBuffer& buffer) {
  std::ostringstream out(std::ios::binary);
  BinaryWriter writer(out);
  buffer.write(writer);
  return out.str();
}

void restore(ContinuousTransitionBuffer& buffer, const std::string& bytes) {
  std::istringstream in(bytes, std::ios::binary);
  BinaryReader reader(in, "buffer.ckpt");
  buffer.read(reader);
}

// The ConfigError message of restoring `bytes`, or "" if it succeeds.
std::string restore_error(ContinuousTransitionBuffer& buffer, const std::string& bytes) {
  try {
    restore(buffer, bytes);
  } catch (const ConfigError& error) {
    return error.what();
  }
  return "";
}

std::vector<std::uint64_t> counter_values(const BufferCounters& c) {
  std::vector<std::uint64_t> values{c.chunks_accepted, c.steps_accepted};
  values.insert(values.end(), c.dropped.begin(), c.dropped.end());
  values.insert(values.end(), {c.steps_dropped, c.segments_started, c.gaps, c.continuity_breaks,
                               c.records_evicted, c.untracked_sequences, c.new_incarnations});
  return values;
}

template <typename Matrix>
bool same_bits(const Matrix& a, const Matrix& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), static_cast<std::size_t>(a.size()) * sizeof(float)) == 0;
}

void expect_same_batch(const TransitionBatch& a, const TransitionBatch& b) {
  EXPECT_TRUE(same_bits(a.obs, b.obs));
  EXPECT_TRUE(same_bits(a.action, b.action));
  EXPECT_TRUE(same_bits(a.reward, b.reward));
  EXPECT_TRUE(same_bits(a.next_obs, b.next_obs));
  EXPECT_TRUE(same_bits(a.terminal, b.terminal));
}

// Same sizes, counters and bytes, and every sampler gives bit-identical
// batches (and consumes the same random numbers) from equal-seeded RNGs.
void expect_same_behaviour(const ContinuousTransitionBuffer& original,
                           const ContinuousTransitionBuffer& restored, std::uint64_t seed) {
  EXPECT_EQ(restored.size(), original.size());
  EXPECT_EQ(restored.num_pairs(), original.num_pairs());
  EXPECT_EQ(restored.num_segments(), original.num_segments());
  EXPECT_EQ(restored.bytes_used(), original.bytes_used());
  EXPECT_EQ(counter_values(restored.counters()), counter_values(original.counters()));
  EXPECT_TRUE(serialize(restored) == serialize(original)) << "states differ";
  if (original.size() == 0) return;
  common::Rng rng_a(seed);
  common::Rng rng_b(seed);
  TransitionBatch a;
  TransitionBatch b;
  TransitionBatch a1;
  TransitionBatch b1;
  original.sample(256, rng_a, a);
  restored.sample(256, rng_b, b);
  expect_same_batch(a, b);
  if (original.num_pairs() > 0) {
    original.sample_pairs(256, rng_a, a, a1);
    restored.sample_pairs(256, rng_b, b, b1);
    expect_same_batch(a, b);
    expect_same_batch(a1, b1);
  }
  original.sample_with_successor(256, rng_a, a, a1);
  restored.sample_with_successor(256, rng_b, b, b1);
  expect_same_batch(a, b);
  expect_same_batch(a1, b1);
  EXPECT_EQ(rng_a(), rng_b()) << "the samplers drew different amounts of randomness";
}

// 216 fixed bytes, then per live record obs, action, reward, link and flags,
// 4 per pair start and 41 per tracked sequence (see write()).
std::size_t expected_stream_bytes(std::size_t live, std::size_t pairs, std::size_t sequences) {
  return 216 + live * (4 * (kObsDim + kActDim) + 9) + 4 * pairs + 41 * sequences;
}

// Offsets in a stream of a HandBuiltBuffer (72 records, 62 pairs, 3 sequences).
constexpr std::size_t kHandBuiltLive = 72;
constexpr std::size_t kStateBegin = 40;
constexpr std::size_t kCountersBegin = kStateBegin + 24;
constexpr std::size_t kRecordsBegin = 200;
constexpr std::size_t kNextBegin = kRecordsBegin + kHandBuiltLive * 4 * (kObsDim + kActDim + 1);
constexpr std::size_t kFlagsBegin = kNextBegin + kHandBuiltLive * 4;
constexpr std::size_t kPairsBegin = kFlagsBegin + kHandBuiltLive;
constexpr std::size_t kRecordsEnd = kPairsBegin + 62 * 4;
constexpr std::size_t kSequencesBegin = kRecordsEnd + 8;
constexpr std::size_t kSequencesEnd = kSequencesBegin + 3 * 41;

// Recomputes the FNV-1a checksum of [begin, end) stored at `end`, so that a
// hand-edited section passes the checksum and reaches the plausibility checks.
void reseal(std::string& bytes, std::size_t begin, std::size_t end) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (std::size_t i = begin; i < end; ++i) {
    hash ^= static_cast<unsigned char>(bytes[i]);
    hash *= 0x100000001b3ULL;
  }
  std::memcpy(bytes.data() + end, &hash, sizeof hash);
}

template <typename T>
void poke(std::string& bytes, std::size_t offset, T value) {
  std::memcpy(bytes.data() + offset, &value, sizeof value);
}

template <typename T>
T peek(const std::string& bytes, std::size_t offset) {
  T value;
  std::memcpy(&value, bytes.data() + offset, sizeof value);
  return value;
}

TEST_F(HandBuiltBuffer, RoundTripSamplesAndContinuesExactly) {
  const std::string bytes = serialize(buffer_);
  EXPECT_EQ(bytes.size(), expected_stream_bytes(72, 62, 3));
  EXPECT_EQ(bytes.size(), kSequencesEnd + 8);
  ContinuousTransitionBuffer restored(buffer_.config());
  restore(restored, bytes);
  expect_same_behaviour(buffer_, restored, 21);

  // Agent (1, 1) is open at step 16: its next chunk continues the segment
  // (3 pairs inside it and the one across the boundary 15 -> 16).
  const TransitionChunk next = make_chunk(1, 1, 5, 16, 4);
  ASSERT_EQ(buffer_.add_chunk(next), ChunkStatus::kAccepted);
  ASSERT_EQ(restored.add_chunk(next), ChunkStatus::kAccepted);
  EXPECT_EQ(restored.size(), 71);
  EXPECT_EQ(restored.num_pairs(), 66);
  EXPECT_EQ(restored.num_segments(), 5);
  EXPECT_EQ(restored.counters().segments_started, 5u);
  EXPECT_EQ(restored.counters().continuity_breaks, 0u);
  // Ended episodes stay ended, a new one starts a segment, a new agent too.
  for (const TransitionChunk& chunk :
       {make_chunk(1, 0, 6, 5, 3), make_chunk(2, 0, 3, 21, 2), make_chunk(1, 0, 7, 0, 6),
        make_chunk(1, 1, 5, 20, 5, true), make_chunk(3, 4, 0, 0, 3)}) {
    EXPECT_EQ(restored.add_chunk(chunk), buffer_.add_chunk(chunk));
  }
  add_steps(restored, 2, 0, 4, 0, 3, false);
  add_steps(buffer_, 2, 0, 4, 0, 3, false);
  EXPECT_EQ(restored.counters().dropped[static_cast<std::size_t>(ChunkStatus::kOutOfOrder)], 2u);
  expect_same_behaviour(buffer_, restored, 22);
}

// Random interleaved chunks of six agents with lost chunks and episode ends.
class ChunkStream {
 public:
  explicit ChunkStream(std::uint64_t seed) : rng_(seed), episode_(6, 0), next_step_(6, 0) {}

  TransitionChunk next() {
    const int agent = std::uniform_int_distribution<int>(0, 5)(rng_);
    const auto a = static_cast<std::size_t>(agent);
    const int steps = std::uniform_int_distribution<int>(1, 7)(rng_);
    const int event = std::uniform_int_distribution<int>(0, 9)(rng_);
    if (event == 0) next_step_[a] += 3;  // a lost chunk
    TransitionChunk chunk = make_chunk(0, static_cast<std::uint32_t>(agent), episode_[a],
                                       next_step_[a], steps, event == 1, event == 2);
    next_step_[a] += static_cast<std::uint32_t>(steps);
    if (event == 1 || event == 2) {
      ++episode_[a];
      next_step_[a] = 0;
    }
    return chunk;
  }

 private:
  common::Rng rng_;
  std::vector<std::uint64_t> episode_;
  std::vector<std::uint32_t> next_step_;
};

TEST(ContinuousBuffer, RoundTripOfAWrappedBufferContinuesIdentically) {
  ContinuousTransitionBuffer original(small_config(97));
  ChunkStream stream(12);
  for (int i = 0; i < 1000; ++i) {
    ASSERT_EQ(original.add_chunk(stream.next()), ChunkStatus::kAccepted);
  }
  ASSERT_GT(original.counters().records_evicted, 1000u) << "the ring must have wrapped";
  const std::string bytes = serialize(original);
  EXPECT_EQ(bytes.size(),
            expected_stream_bytes(97, static_cast<std::size_t>(original.num_pairs()), 6));

  ContinuousTransitionBuffer restored(original.config());
  restore(restored, bytes);
  expect_same_behaviour(original, restored, 31);
  // Feeding both the same chunks keeps them identical through further
  // eviction; most chunks continue a segment begun before the checkpoint or after.
  const std::uint64_t segments_before = restored.counters().segments_started;
  for (int i = 0; i < 1000; ++i) {
    const TransitionChunk chunk = stream.next();
    ASSERT_EQ(restored.add_chunk(chunk), original.add_chunk(chunk));
    if (i < 5 || i % 100 == 0) {
      expect_same_behaviour(original, restored, 100 + static_cast<std::uint64_t>(i));
      if (HasFailure()) return;
    }
  }
  EXPECT_LT(restored.counters().segments_started - segments_before, 500u);
  expect_same_behaviour(original, restored, 32);
}

TEST(ContinuousBuffer, ReadReplacesALargerState) {
  ContinuousTransitionBuffer source(small_config(1000));
  ASSERT_EQ(source.add_chunk(make_chunk(0, 0, 0, 0, 10)), ChunkStatus::kAccepted);
  ContinuousTransitionBuffer target(small_config(1000));
  add_steps(target, 9, 9, 0, 0, 499, false);  // 501 records, (9, 9) open at step 500
  restore(target, serialize(source));
  expect_same_behaviour(source, target, 41);
  // Records past the restored ones behave as never written; (9, 9) is unknown now.
  for (const TransitionChunk& chunk : {make_chunk(0, 0, 0, 10, 20), make_chunk(9, 9, 0, 500, 5)}) {
    ASSERT_EQ(target.add_chunk(chunk), ChunkStatus::kAccepted);
    ASSERT_EQ(source.add_chunk(chunk), ChunkStatus::kAccepted);
  }
  EXPECT_EQ(target.num_segments(), 2);
  EXPECT_EQ(target.num_pairs(), 29 + 4);
  expect_same_behaviour(source, target, 42);

  // An empty buffer's state empties it.
  const ContinuousTransitionBuffer empty(small_config(1000));
  EXPECT_EQ(serialize(empty).size(), expected_stream_bytes(0, 0, 0));
  restore(target, serialize(empty));
  EXPECT_EQ(target.size(), 0);
  EXPECT_EQ(target.num_pairs(), 0);
  expect_same_behaviour(empty, target, 43);
}

TEST(ContinuousBuffer, UnwrappedBufferWritesOnlyWhatItHolds) {
  ContinuousTransitionBuffer buffer(small_config(100'000));
  ASSERT_EQ(buffer.add_chunk(make_chunk(0, 0, 0, 0, 10)), ChunkStatus::kAccepted);
  ASSERT_EQ(buffer.add_chunk(make_chunk(0, 1, 0, 0, 5, true)), ChunkStatus::kAccepted);
  // 11 + 6 records, 9 + 4 pairs, 2 sequences; not 100'000 records.
  EXPECT_EQ(serialize(buffer).size(), expected_stream_bytes(17, 13, 2));
  EXPECT_EQ(serialize(buffer).size(), 911u);
}

TEST(ContinuousBuffer, WriteIsDeterministicWhateverTheSequenceTableOrder) {
  // 300 sequences created in a shuffled order: the restored copy inserts them
  // by key, so its hash table iterates in another order than the original's.
  std::vector<std::uint32_t> agents(300);
  std::iota(agents.begin(), agents.end(), 0u);
  common::Rng rng(5);
  std::shuffle(agents.begin(), agents.end(), rng);
  ContinuousTransitionBuffer original(small_config(5000));
  ContinuousTransitionBuffer twin(small_config(5000));
  for (const std::uint32_t agent : agents) {
    ASSERT_EQ(original.add_chunk(make_chunk(agent % 7, agent, 0, 0, 3)), ChunkStatus::kAccepted);
    ASSERT_EQ(twin.add_chunk(make_chunk(agent % 7, agent, 0, 0, 3)), ChunkStatus::kAccepted);
  }
  const std::string bytes = serialize(original);
  EXPECT_TRUE(serialize(original) == bytes) << "two writes of one buffer differ";
  EXPECT_TRUE(serialize(twin) == bytes) << "equal buffers wrote different bytes";
  ContinuousTransitionBuffer restored(small_config(5000));
  restore(restored, bytes);
  EXPECT_TRUE(serialize(restored) == bytes) << "the restored copy wrote different bytes";
  EXPECT_EQ(bytes.size(), expected_stream_bytes(1200, 600, 300));
}

TEST_F(HandBuiltBuffer, TruncatedStreamIsRefusedAndLeavesTheBufferUnchanged) {
  const std::string bytes = serialize(buffer_);
  ContinuousTransitionBuffer target(buffer_.config());
  add_steps(target, 7, 0, 0, 0, 29, false);
  const std::string before = serialize(target);
  for (std::size_t length = 0; length < bytes.size(); ++length) {
    const std::string error = restore_error(target, bytes.substr(0, length));
    ASSERT_NE(error.find("truncated"), std::string::npos) << "length " << length << ": " << error;
    ASSERT_TRUE(serialize(target) == before) << "a refused stream changed the buffer";
  }
  EXPECT_EQ(target.size(), 30);
}

TEST_F(HandBuiltBuffer, FlippedByteIsRefusedAndLeavesTheBufferUnchanged) {
  const std::string bytes = serialize(buffer_);
  ContinuousTransitionBuffer target(buffer_.config());
  add_steps(target, 7, 0, 0, 0, 29, false);
  const std::string before = serialize(target);
  for (std::size_t at = 0; at < bytes.size(); ++at) {
    std::string corrupted = bytes;
    corrupted[at] = static_cast<char>(corrupted[at] ^ 0xff);
    const std::string error = restore_error(target, corrupted);
    ASSERT_FALSE(error.empty()) << "byte " << at << " flipped but accepted";
    // Past the magic and the version, every section is checked by its checksum first.
    if (at >= 12) {
      ASSERT_NE(error.find("checksum"), std::string::npos) << at << ": " << error;
    }
    ASSERT_TRUE(serialize(target) == before) << "a refused stream changed the buffer";
  }
  std::string network = bytes;
  std::memcpy(network.data(), "MACTMLP", 8);
  EXPECT_EQ(restore_error(target, network),
            "buffer.ckpt: magic: not a continuous replay buffer checkpoint");
}

TEST(ContinuousBuffer, ConfigMismatchIsRefusedNamingTheField) {
  ContinuousTransitionBuffer source(small_config(1000));
  ASSERT_EQ(source.add_chunk(make_chunk(0, 0, 0, 0, 10)), ChunkStatus::kAccepted);
  const std::string bytes = serialize(source);
  ContinuousBufferConfig other_capacity = small_config(999);
  ContinuousBufferConfig other_obs = small_config(1000);
  other_obs.obs_dim = kObsDim + 1;
  ContinuousBufferConfig other_act = small_config(1000);
  other_act.act_dim = kActDim + 1;
  ContinuousBufferConfig other_sequences = small_config(1000);
  other_sequences.max_sequences = 100;
  const std::vector<std::pair<ContinuousBufferConfig, std::string>> cases{
      {other_capacity, "buffer.ckpt: capacity: 1000, this buffer has 999"},
      {other_obs, "buffer.ckpt: obs_dim: 4, this buffer has 5"},
      {other_act, "buffer.ckpt: act_dim: 2, this buffer has 3"},
      {other_sequences, "buffer.ckpt: max_sequences: 65536, this buffer has 100"}};
  for (const auto& [config, message] : cases) {
    ContinuousTransitionBuffer target(config);
    const std::string before = serialize(target);
    EXPECT_EQ(restore_error(target, bytes), message);
    EXPECT_TRUE(serialize(target) == before);
    EXPECT_EQ(target.size(), 0);
  }
}

TEST_F(HandBuiltBuffer, ImplausibleContentWithAValidChecksumIsRefused) {
  const std::string bytes = serialize(buffer_);
  ASSERT_EQ(bytes.size(), kSequencesEnd + 8);
  ContinuousTransitionBuffer target(buffer_.config());
  {
    // Resealing an unchanged stream changes nothing: the edits below are what fails.
    std::string same = bytes;
    reseal(same, kRecordsBegin, kRecordsEnd);
    reseal(same, kSequencesBegin, kSequencesEnd);
    ASSERT_TRUE(same == bytes);
  }
  // Records 0..9 are steps 0..9 of (1, 0) and record 10 its tail; find a terminal step.
  std::size_t terminal_slot = kHandBuiltLive;
  for (std::size_t slot = 0; slot < kHandBuiltLive; ++slot) {
    if (peek<std::uint8_t>(bytes, kFlagsBegin + slot) == 3) terminal_slot = slot;
  }
  ASSERT_LT(terminal_slot, kHandBuiltLive);
  ASSERT_EQ(peek<std::uint32_t>(bytes, kNextBegin + 4), 2u);
  ASSERT_EQ(peek<std::uint8_t>(bytes, kFlagsBegin + 29), 0) << "record 29 is not a tail";
  ASSERT_EQ(peek<std::uint8_t>(bytes, kFlagsBegin + 30), 1);
  ASSERT_EQ(peek<std::uint64_t>(bytes, kSequencesBegin + 25), 49u) << "tail of (1, 0)";
  ASSERT_EQ(peek<std::uint64_t>(bytes, kSequencesBegin + 33), 48u) << "last step of (1, 0)";

  struct Edit {
    std::string expected;  // in the error message
    std::size_t section_begin;
    std::size_t section_end;
    std::function<void(std::string&)> apply;
  };
  const std::vector<Edit> edits{
      {"counters: records_evicted", kStateBegin, kRecordsBegin - 8,
       [](std::string& b) { poke<std::uint64_t>(b, kCountersBegin + 13 * 8, 5); }},
      {"obs: contains non-finite", kRecordsBegin, kRecordsEnd,
       [](std::string& b) { poke(b, kRecordsBegin, std::numeric_limits<float>::quiet_NaN()); }},
      {"next: slot 0 links to slot 1000", kRecordsBegin, kRecordsEnd,
       [](std::string& b) { poke<std::uint32_t>(b, kNextBegin, 1000); }},
      {"next: slot 1 links back to slot 0", kRecordsBegin, kRecordsEnd,
       [](std::string& b) { poke<std::uint32_t>(b, kNextBegin + 4, 0); }},
      {"flags: slot 0: invalid value 2", kRecordsBegin, kRecordsEnd,
       [](std::string& b) { poke<std::uint8_t>(b, kFlagsBegin, 2); }},
      // Record 29 (the tail of (1, 0) before its gap) linked into record 30 as a
      // transition: the pairs 28 -> 29 and 29 -> 30 exist but are not indexed.
      {"pair_starts: 62 entries, but 64 stored pairs", kRecordsBegin, kRecordsEnd,
       [](std::string& b) {
         poke<std::uint8_t>(b, kFlagsBegin + 29, 1);
         poke<std::uint32_t>(b, kNextBegin + 29 * 4, 30);
       }},
      {"listed twice", kRecordsBegin, kRecordsEnd,
       [](std::string& b) { poke(b, kPairsBegin + 4, peek<std::uint32_t>(b, kPairsBegin)); }},
      {"pair_starts: slot " + std::to_string(terminal_slot) + " is not a non-terminal",
       kRecordsBegin, kRecordsEnd,
       [&](std::string& b) { poke(b, kPairsBegin, static_cast<std::uint32_t>(terminal_slot)); }},
      {"pair_starts: entry 0: slot 72 is not a stored record", kRecordsBegin, kRecordsEnd,
       [](std::string& b) { poke<std::uint32_t>(b, kPairsBegin, 72); }},
      {"sequences.key: not strictly increasing", kSequencesBegin, kSequencesEnd,
       [](std::string& b) {
         poke(b, kSequencesBegin + 41, peek<std::uint64_t>(b, kSequencesBegin));
       }},
      {"sequences.open: invalid value 7", kSequencesBegin, kSequencesEnd,
       [](std::string& b) { poke<std::uint8_t>(b, kSequencesBegin + 24, 7); }},
      {"sequences.tail_serial: 1000000 not written yet", kSequencesBegin, kSequencesEnd,
       [](std::string& b) { poke<std::uint64_t>(b, kSequencesBegin + 25, 1'000'000); }},
      // (1, 0): last step at record 48, tail 49; record 50 is a step of actor 2.
      {"sequences.tail_serial: 50 is a transition, not a tail", kSequencesBegin, kSequencesEnd,
       [](std::string& b) { poke<std::uint64_t>(b, kSequencesBegin + 25, 50); }},
      {"sequences.last_serial: 0 is not the transition into its tail", kSequencesBegin,
       kSequencesEnd,
       [](std::string& b) { poke<std::uint64_t>(b, kSequencesBegin + 33, 0); }},
  };
  for (const Edit& edit : edits) {
    std::string edited = bytes;
    edit.apply(edited);
    reseal(edited, edit.section_begin, edit.section_end);
    const std::string error = restore_error(target, edited);
    EXPECT_NE(error.find(edit.expected), std::string::npos)
        << "expected '" << edit.expected << "', got '" << error << "'";
    EXPECT_EQ(target.size(), 0) << "a refused stream changed the buffer";
  }
}

}  // namespace
}  // namespace mact::common
