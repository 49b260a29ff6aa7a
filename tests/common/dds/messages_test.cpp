#include "common/dds/messages.h"

#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <vector>
#include <limits>

namespace mact::common::dds {
namespace {

TransitionChunk chunk(int steps, int obs_dim) {
  TransitionChunk c;
  c.actor_id = 3;
  c.incarnation = 8;
  c.agent_id = 12;
  c.episode_id = (2ULL << 32) + 5;
  c.first_step = 100;
  c.obs_dim = obs_dim;
  c.act_dim = 2;
  c.policy_version = 77;
  for (int k = 0; k < steps * obs_dim; ++k) c.obs.push_back(0.25f * static_cast<float>(k));
  for (int k = 0; k < steps * 2; ++k) c.actions.push_back(-0.5f);
  for (int k = 0; k < steps; ++k) c.rewards.push_back(static_cast<float>(k));
  c.terminals.assign(static_cast<std::size_t>(steps), 0);
  c.terminals.back() = 1;
  c.next_obs_last.assign(static_cast<std::size_t>(obs_dim), 9.0f);
  return c;
}

TEST(MessagesTest, ChunkRoundTripsEveryField) {
  const TransitionChunk sent = chunk(4, 5);
  mact::msg::TransitionChunk msg;
  to_msg(sent, msg);
  TransitionChunk got;
  ASSERT_EQ(from_msg(msg, got), DecodeStatus::kOk);
  EXPECT_EQ(got.actor_id, 3u);
  EXPECT_EQ(got.incarnation, 8u);
  EXPECT_EQ(got.agent_id, 12u);
  EXPECT_EQ(got.episode_id, sent.episode_id);
  EXPECT_EQ(got.first_step, 100u);
  EXPECT_EQ(got.obs_dim, 5);
  EXPECT_EQ(got.act_dim, 2);
  EXPECT_EQ(got.policy_version, 77u);
  EXPECT_EQ(got.obs, sent.obs);
  EXPECT_EQ(got.actions, sent.actions);
  EXPECT_EQ(got.rewards, sent.rewards);
  EXPECT_EQ(got.terminals, sent.terminals);
  EXPECT_EQ(got.next_obs_last, sent.next_obs_last);
}

// Hostile sizes never reach the core (and never make us allocate by a claimed dim).
TEST(MessagesTest, RefusesBadDimsAndInconsistentSizes) {
  mact::msg::TransitionChunk msg;
  to_msg(chunk(4, 5), msg);
  TransitionChunk got;
  auto with = [&](auto edit) {
    mact::msg::TransitionChunk m = msg;
    edit(m);
    return from_msg(m, got);
  };
  EXPECT_EQ(with([](auto& m) { m.obs_dim(0); }), DecodeStatus::kBadDims);
  EXPECT_EQ(with([](auto& m) { m.obs_dim(4'000'000'000u); }), DecodeStatus::kBadDims);
  EXPECT_EQ(with([](auto& m) { m.act_dim(65); }), DecodeStatus::kBadDims);
  EXPECT_EQ(with([](auto& m) { m.obs_dim(6); }), DecodeStatus::kBadSize);
  EXPECT_EQ(with([](auto& m) { m.actions().pop_back(); }), DecodeStatus::kBadSize);
  EXPECT_EQ(with([](auto& m) { m.terminals().push_back(0); }), DecodeStatus::kBadSize);
  EXPECT_EQ(with([](auto& m) { m.last_next_observation().clear(); }), DecodeStatus::kBadSize);
  EXPECT_EQ(with([](auto& m) {
              m.rewards().clear();
              m.observations().clear();
              m.actions().clear();
              m.terminals().clear();
            }),
            DecodeStatus::kBadSize);
}

// A batch sample: good chunks pass in order, a bad one is counted by reason
// and dropped alone, an empty or oversized batch is refused whole.
TEST(MessagesTest, BatchDecodesEachChunkAndCountsTheRefusedOnes) {
  mact::msg::TransitionBatch batch;
  for (int k = 0; k < 4; ++k) {
    TransitionChunk c = chunk(3, 5);
    c.agent_id = static_cast<std::uint32_t>(k);
    to_msg(c, batch.chunks().emplace_back());
  }
  batch.chunks()[1].obs_dim(0);                  // bad dims
  batch.chunks()[2].rewards().push_back(1.0f);   // bad size
  std::deque<TransitionChunk> staging(1);        // appended after what is there
  const BatchDecode d = from_msg(batch, staging);
  EXPECT_EQ(d.accepted, 2u);
  EXPECT_EQ(d.bad_dims, 1u);
  EXPECT_EQ(d.bad_size, 1u);
  ASSERT_EQ(staging.size(), 3u);
  EXPECT_EQ(staging[1].agent_id, 0u);
  EXPECT_EQ(staging[2].agent_id, 3u);
  EXPECT_EQ(staging[2].obs, chunk(3, 5).obs);

  std::vector<TransitionChunk> out;
  const BatchDecode empty = from_msg(mact::msg::TransitionBatch{}, out);
  EXPECT_EQ(empty.accepted + empty.bad_dims, 0u);
  EXPECT_EQ(empty.bad_size, 1u);
  mact::msg::TransitionBatch huge;
  huge.chunks().resize(kMaxWireBatchChunks + 1, batch.chunks()[0]);
  const BatchDecode too_many = from_msg(huge, out);
  EXPECT_EQ(too_many.accepted, 0u);
  EXPECT_EQ(too_many.bad_size, kMaxWireBatchChunks + 1);
  EXPECT_TRUE(out.empty());
  huge.chunks().resize(kMaxWireBatchChunks);
  EXPECT_EQ(from_msg(huge, out).accepted, kMaxWireBatchChunks);
  EXPECT_EQ(out.size(), kMaxWireBatchChunks);
}

TEST(MessagesTest, PolicyRoundTripsAndRefusesMismatches) {
  Rng rng(4);
  const GaussianPolicy policy(6, 2, {8, 8}, 0xabcdef, rng);
  mact::msg::Policy msg;
  to_msg(policy, 9, 1234, msg);
  EXPECT_EQ(msg.version(), 9u);
  EXPECT_EQ(msg.training_step(), 1234u);
  std::string why;
  const std::optional<GaussianPolicy> got = from_msg(msg, 0xabcdef, why);
  ASSERT_TRUE(got) << why;
  EXPECT_EQ(got->network().layer_sizes(), policy.network().layer_sizes());
  EXPECT_TRUE(got->network().parameters() == policy.network().parameters());

  EXPECT_FALSE(from_msg(msg, 0x123, why));
  EXPECT_NE(why.find("hash"), std::string::npos) << why;
  mact::msg::Policy bad = msg;
  bad.parameters().pop_back();
  EXPECT_FALSE(from_msg(bad, 0xabcdef, why));
  EXPECT_NE(why.find("parameters"), std::string::npos) << why;
  bad = msg;
  bad.parameters()[3] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(from_msg(bad, 0xabcdef, why));
  bad = msg;
  bad.layer_sizes({6, 100000, 4});
  EXPECT_FALSE(from_msg(bad, 0xabcdef, why));
  bad = msg;
  bad.layer_sizes({6, 8, 8, 3});
  EXPECT_FALSE(from_msg(bad, 0xabcdef, why));
}

}  // namespace
}  // namespace mact::common::dds
