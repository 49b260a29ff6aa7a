#include "learner/sac.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <unistd.h>
#include <vector>

#include "common/util/config_error.h"
#include "tests/common/nn/malloc_counter.h"

#include "tests/learner/point_task.h"

namespace mact::learner {
namespace {

using common::RowMatrix;

common::TransitionBatch random_batch(int batch, int obs_dim, int act_dim, common::Rng& rng) {
  common::TransitionBatch b;
  b.resize(batch, obs_dim, act_dim);
  std::uniform_real_distribution<float> uniform(-1.0f, 1.0f);
  for (Eigen::Index i = 0; i < b.obs.size(); ++i) b.obs.data()[i] = uniform(rng);
  for (Eigen::Index i = 0; i < b.next_obs.size(); ++i) b.next_obs.data()[i] = uniform(rng);
  for (Eigen::Index i = 0; i < b.action.size(); ++i) b.action.data()[i] = uniform(rng);
  for (Eigen::Index i = 0; i < b.reward.size(); ++i) b.reward[i] = uniform(rng);
  b.terminal.setZero();
  return b;
}

SacConfig small_config() {
  SacConfig config;
  config.hidden_sizes = {32, 32};
  config.batch_size = 32;
  return config;
}

std::string temp_path(const std::string& name) {
  return ::testing::TempDir() + "mact_sac_" + std::to_string(::getpid()) + "_" + name;
}

TEST(SacConfigTest, ValidateNamesTheField) {
  SacConfig config;
  EXPECT_NO_THROW(config.validate());
  config.tau = 0.0f;
  try {
    config.validate();
    FAIL() << "expected ConfigError";
  } catch (const common::ConfigError& error) {
    EXPECT_NE(std::string(error.what()).find("sac.tau"), std::string::npos) << error.what();
  }
  config = SacConfig{};
  config.hidden_sizes = {256, 0};
  EXPECT_THROW(config.validate(), common::ConfigError);
  config = SacConfig{};
  config.target_entropy = std::nanf("");
  EXPECT_THROW(config.validate(), common::ConfigError);
  EXPECT_THROW(Sac(4, 2, config, 1), common::ConfigError);
}

using test_support::PointTask;

TEST(SacTest, LearnsToyPointReachingTask) {
  SacConfig config;
  config.hidden_sizes = {64, 64};
  config.batch_size = 64;
  config.gamma = 0.9f;
  config.actor_learning_rate = 1e-3f;
  config.critic_learning_rate = 1e-3f;
  config.alpha_learning_rate = 1e-3f;
  config.initial_alpha = 0.1f;
  Sac sac(2, 1, config, 7);
  const double before = PointTask::evaluate(sac.policy());

  common::Rng rng(8);
  std::uniform_real_distribution<float> uniform(-1.0f, 1.0f);
  std::vector<std::array<float, 5>> buffer;  // x, g, a, r, x'
  float x = uniform(rng), g = 0.8f * uniform(rng);
  int t = 0;
  RowMatrix obs(1, 2), action;
  auto step = [&](float a) {
    const float next = PointTask::move(x, a);
    buffer.push_back({x, g, a, std::abs(x - g) - std::abs(next - g), next});
    x = next;
    if (++t == 16) {
      t = 0;
      x = uniform(rng);
      g = 0.8f * uniform(rng);
    }
  };
  for (int i = 0; i < 500; ++i) step(uniform(rng));

  common::TransitionBatch batch;
  batch.resize(config.batch_size, 2, 1);
  batch.terminal.setZero();
  std::vector<double> entropies;
  constexpr int kUpdates = 1500;
  for (int u = 0; u < kUpdates; ++u) {
    obs << x, g;
    sac.policy().act_sample(obs, rng, action);
    step(action(0, 0));
    std::uniform_int_distribution<std::size_t> pick(0, buffer.size() - 1);
    for (int i = 0; i < config.batch_size; ++i) {
      const auto& tr = buffer[pick(rng)];
      batch.obs.row(i) << tr[0], tr[1];
      batch.action(i, 0) = tr[2];
      batch.reward[i] = tr[3];
      batch.next_obs.row(i) << tr[4], tr[1];
    }
    const SacStats stats = sac.update(batch);
    ASSERT_TRUE(std::isfinite(stats.critic_loss) && std::isfinite(stats.actor_loss)) << u;
  }
  const double after = PointTask::evaluate(sac.policy());
  std::printf("toy point task: mean final distance %.4f before, %.4f after %d updates\n", before,
              after, kUpdates);
  EXPECT_EQ(sac.update_count(), kUpdates);
  EXPECT_LT(after, 0.08);
  EXPECT_LT(after, 0.25 * before);
}

TEST(SacTest, TerminalTransitionsRegressOntoTheReward) {
  SacConfig config = small_config();
  config.critic_learning_rate = 3e-3f;
  Sac sac(3, 2, config, 3);
  common::Rng rng(4);
  common::TransitionBatch batch = random_batch(config.batch_size, 3, 2, rng);
  batch.reward.setConstant(2.5f);
  batch.terminal.setOnes();
  SacStats stats;
  for (int i = 0; i < 400; ++i) stats = sac.update(batch);
  // y = r exactly when d = 1, whatever the (changing) actor and alpha do.
  EXPECT_NEAR(stats.mean_q, 2.5f, 0.05f);
  EXPECT_LT(stats.critic_loss, 1e-2f);
}

TEST(SacTest, AlphaMovesTowardsTargetEntropy) {
  common::Rng rng(5);
  const common::TransitionBatch batch = random_batch(32, 4, 2, rng);
  for (const float target : {-2.0f, 5.0f}) {
    SacConfig config = small_config();
    config.target_entropy = target;
    Sac sac(4, 2, config, 11);
    EXPECT_FLOAT_EQ(sac.target_entropy(), target);
    const float log_alpha0 = sac.log_alpha();
    const SacStats first = sac.update(batch);
    // Adam's first step has magnitude lr: -lr * sign(dLoss/dlog_alpha).
    const float expected_direction = first.entropy > target ? -1.0f : 1.0f;
    EXPECT_NEAR(sac.log_alpha() - log_alpha0, expected_direction * config.alpha_learning_rate,
                1e-6f);
    for (int i = 0; i < 50; ++i) sac.update(batch);
    // The initial policy's entropy (std ~ 1 per dimension) is far above -2
    // and below the unreachable +5 (a tanh-squashed 2-D policy has < 2 log 2).
    if (target < 0) {
      EXPECT_GT(first.entropy, target);
      EXPECT_LT(sac.alpha(), 1.0f - 40 * config.alpha_learning_rate);
    } else {
      EXPECT_LT(first.entropy, target);
      EXPECT_GT(sac.alpha(), 1.0f + 40 * config.alpha_learning_rate);
    }
  }
  // Default target = -act_dim.
  EXPECT_FLOAT_EQ(Sac(4, 3, small_config(), 1).target_entropy(), -3.0f);
}

TEST(SacTest, TargetsMoveByTau) {
  SacConfig config = small_config();
  config.tau = 0.1f;
  Sac sac(4, 2, config, 12);
  EXPECT_EQ(sac.target_critic(0).parameters(), sac.critic(0).parameters());
  common::Rng rng(6);
  const common::TransitionBatch batch = random_batch(32, 4, 2, rng);
  for (int i = 0; i < 3; ++i) {
    const Eigen::VectorXf old_target_1 = sac.target_critic(0).parameters();
    const Eigen::VectorXf old_target_2 = sac.target_critic(1).parameters();
    sac.update(batch);
    const Eigen::VectorXf expected_1 = 0.9f * old_target_1 + 0.1f * sac.critic(0).parameters();
    const Eigen::VectorXf expected_2 = 0.9f * old_target_2 + 0.1f * sac.critic(1).parameters();
    EXPECT_LT((sac.target_critic(0).parameters() - expected_1).cwiseAbs().maxCoeff(), 1e-6f);
    EXPECT_LT((sac.target_critic(1).parameters() - expected_2).cwiseAbs().maxCoeff(), 1e-6f);
    EXPECT_GT((sac.target_critic(0).parameters() - old_target_1).norm(), 0.0f);
  }
}

TEST(SacTest, CheckpointRoundTripResumesExactly) {
  const SacConfig config = small_config();
  common::Rng rng(9);
  const common::TransitionBatch batch = random_batch(32, 4, 2, rng);
  Sac original(4, 2, config, 1);
  for (int i = 0; i < 5; ++i) original.update(batch);
  const std::string path = temp_path("checkpoint");
  original.save_checkpoint(path);

  Sac resumed(4, 2, config, 999);
  resumed.load_checkpoint(path);
  EXPECT_EQ(resumed.update_count(), 5);
  EXPECT_EQ(resumed.log_alpha(), original.log_alpha());
  for (int i = 0; i < 3; ++i) {
    const SacStats a = original.update(batch);
    const SacStats b = resumed.update(batch);
    EXPECT_EQ(a.critic_loss, b.critic_loss);
    EXPECT_EQ(a.actor_loss, b.actor_loss);
  }
  EXPECT_EQ(original.policy().network().parameters(), resumed.policy().network().parameters());
  EXPECT_EQ(original.target_critic(1).parameters(), resumed.target_critic(1).parameters());

  // Another architecture is refused, naming the file; the learner is unchanged.
  SacConfig wider = config;
  wider.hidden_sizes = {48, 32};
  Sac other(4, 2, wider, 2);
  const Eigen::VectorXf before = other.policy().network().parameters();
  try {
    other.load_checkpoint(path);
    FAIL() << "expected ConfigError";
  } catch (const common::ConfigError& error) {
    EXPECT_NE(std::string(error.what()).find(path), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("hidden_sizes"), std::string::npos) << error.what();
  }
  EXPECT_EQ(other.policy().network().parameters(), before);
  EXPECT_THROW(Sac(5, 2, config, 2).load_checkpoint(path), common::ConfigError);

  // A flipped byte in an optimiser moment is caught by the checksum.
  std::vector<char> bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  bytes[bytes.size() - 30] ^= 0x10;
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }
  EXPECT_THROW(resumed.load_checkpoint(path), common::ConfigError);
  std::remove(path.c_str());
}

// A checkpoint of a learner trained on another observation layout (same
// sizes, another obs-spec hash) is refused naming the file and the field, and
// the learner keeps its parameters and update count.
TEST(SacTest, CheckpointWithAnotherObservationSpecIsRefused) {
  SacConfig config = small_config();
  config.obs_spec_hash = 0x5EC0001u;
  common::Rng rng(13);
  const common::TransitionBatch batch = random_batch(32, 4, 2, rng);
  Sac trained(4, 2, config, 1);
  for (int i = 0; i < 2; ++i) trained.update(batch);
  const std::string path = temp_path("checkpoint_other_spec");
  trained.save_checkpoint(path);

  SacConfig other_spec = config;
  other_spec.obs_spec_hash = 0x5EC0002u;
  Sac learner(4, 2, other_spec, 2);
  const Eigen::VectorXf before = learner.policy().network().parameters();
  try {
    learner.load_checkpoint(path);
    ADD_FAILURE() << "a checkpoint with another obs-spec hash was accepted";
  } catch (const common::ConfigError& error) {
    EXPECT_NE(std::string(error.what()).find(path), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("obs_spec_hash"), std::string::npos) << error.what();
  }
  EXPECT_EQ(learner.policy().network().parameters(), before);
  EXPECT_EQ(learner.update_count(), 0);
  EXPECT_EQ(learner.policy().obs_spec_hash(), 0x5EC0002u);
  // The same file loads into a learner of the matching layout.
  Sac matching(4, 2, config, 3);
  matching.load_checkpoint(path);
  EXPECT_EQ(matching.update_count(), 2);
  std::remove(path.c_str());
}

TEST(SacTest, UpdateAllocatesNothingAfterConstruction) {
  SacConfig config;
  config.hidden_sizes = {256, 256};
  config.batch_size = 256;
  Sac sac(54, 2, config, 1);
  common::Rng rng(10);
  const common::TransitionBatch batch = random_batch(256, 54, 2, rng);
  long allocations = 0;
  {
    mact::testing::AllocationCounter counter;
    for (int i = 0; i < 3; ++i) sac.update(batch);
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0);
}

TEST(SacTest, TwoUpdateThreadsGiveBitIdenticalResults) {
  // The helper runs the second critic's half of each update; nothing it
  // writes is read by the caller's half before the handoff, so every
  // parameter, Adam moment, alpha and statistic equals the one-thread run's.
  SacConfig config;
  config.hidden_sizes = {64, 64};
  config.batch_size = 64;
  Sac one(7, 2, config, 21);
  Sac two(7, 2, config, 21);
  EXPECT_EQ(two.set_update_threads(2), "");
  EXPECT_EQ(one.update_threads(), 1);
  EXPECT_EQ(two.update_threads(), 2);
  common::Rng rng(22);
  for (int i = 0; i < 200; ++i) {
    common::TransitionBatch batch = random_batch(64, 7, 2, rng);
    for (Eigen::Index k = 0; k < batch.terminal.size(); k += 5) batch.terminal[k] = 1.0f;
    const SacStats a = one.update(batch);
    const SacStats b = two.update(batch);
    ASSERT_EQ(a.critic_loss, b.critic_loss) << "update " << i;
    ASSERT_EQ(a.actor_loss, b.actor_loss) << "update " << i;
    ASSERT_EQ(a.mean_q, b.mean_q) << "update " << i;
    ASSERT_EQ(a.entropy, b.entropy) << "update " << i;
  }
  EXPECT_EQ(one.helper_jobs(), (std::pair<std::uint64_t, std::uint64_t>{0, 0}));
  // Six handoffs per update (the critics' four phases, the actor's forward on
  // s, a layer of its weight gradient), each run by the helper or taken back
  // by the caller.
  EXPECT_EQ(two.helper_jobs().first + two.helper_jobs().second, 6u * 200u);
  EXPECT_EQ(one.log_alpha(), two.log_alpha());
  EXPECT_EQ(one.policy().network().parameters(), two.policy().network().parameters());
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(one.critic(k).parameters(), two.critic(k).parameters()) << "critic " << k;
    EXPECT_EQ(one.target_critic(k).parameters(), two.target_critic(k).parameters()) << "target " << k;
  }
  // The checkpoints (which hold the Adam states and the RNG) are byte-equal.
  const std::string path_one = temp_path("threads_1");
  const std::string path_two = temp_path("threads_2");
  one.save_checkpoint(path_one);
  two.save_checkpoint(path_two);
  std::ifstream in_one(path_one, std::ios::binary);
  std::ifstream in_two(path_two, std::ios::binary);
  const std::string bytes_one((std::istreambuf_iterator<char>(in_one)), std::istreambuf_iterator<char>());
  const std::string bytes_two((std::istreambuf_iterator<char>(in_two)), std::istreambuf_iterator<char>());
  EXPECT_GT(bytes_one.size(), 1000u);
  EXPECT_TRUE(bytes_one == bytes_two);
  std::remove(path_one.c_str());
  std::remove(path_two.c_str());
  // Back to one thread: the helper stops, updates go on.
  two.set_update_threads(1);
  EXPECT_EQ(two.update_threads(), 1);
  two.update(random_batch(64, 7, 2, rng));
  EXPECT_EQ(two.update_count(), 201);
}

TEST(SacTest, TwoUpdateThreadsAllocateNothingPerUpdate) {
  SacConfig config;
  config.hidden_sizes = {128, 128};
  config.batch_size = 256;
  Sac sac(55, 2, config, 1);
  sac.set_update_threads(2);
  common::Rng rng(10);
  const common::TransitionBatch batch = random_batch(256, 55, 2, rng);
  sac.update(batch);
  long allocations = 0;
  {
    mact::testing::AllocationCounter counter;
    for (int i = 0; i < 3; ++i) sac.update(batch);
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0);
}

TEST(SacTest, FlopCountFollowsTheFormula) {
  // 54 -> 256 -> 256 -> 4 actor, 56 -> 256 -> 256 -> 1 critics, batch 256.
  const double f_a = 54 * 256 + 256 * 256 + 256 * 4;
  const double f_c = 56 * 256 + 256 * 256 + 256 * 1;
  const double macs = 4 * f_a - 54 * 256 + 2 * (6 * f_c - 2 * 56 * 256 + 2 * 256);
  EXPECT_DOUBLE_EQ(Sac::gemm_flops_per_update(54, 2, {256, 256}, 256), 2.0 * 256 * macs);
}

}  // namespace
}  // namespace mact::learner
