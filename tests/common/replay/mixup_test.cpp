#include "common/replay/mixup.h"

#include <cmath>
#include <cstring>
#include <limits>

#include <gtest/gtest.h>

#include "common/util/config_error.h"

namespace mact::common {
namespace {

TransitionBatch random_batch(int n, int obs_dim, int act_dim, common::Rng& rng) {
  std::uniform_real_distribution<float> u(-3.0f, 3.0f);
  std::bernoulli_distribution coin(0.3);
  TransitionBatch b;
  b.resize(n, obs_dim, act_dim);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < obs_dim; ++j) {
      b.obs(i, j) = u(rng);
      b.next_obs(i, j) = u(rng);
    }
    for (int j = 0; j < act_dim; ++j) b.action(i, j) = u(rng) / 3.0f;
    b.reward[i] = u(rng);
    b.terminal[i] = coin(rng) ? 1.0f : 0.0f;
  }
  return b;
}

void expect_on_segment(float out, float a, float b, float eps) {
  EXPECT_NEAR(out, eps * a + (1.0f - eps) * b, 1e-5f);
  EXPECT_GE(out, std::min(a, b) - 1e-5f);
  EXPECT_LE(out, std::max(a, b) + 1e-5f);
}

TEST(Mixup, EverySampleLiesOnItsSegmentWithOneEpsForAllFields) {
  common::Rng rng(1);
  const TransitionBatch t = random_batch(512, 5, 2, rng);
  const TransitionBatch t1 = random_batch(512, 5, 2, rng);
  TransitionBatch out;
  Eigen::VectorXf eps;
  mix(t, t1, 0.4f, rng, out, &eps);
  ASSERT_EQ(out.size(), 512);
  ASSERT_EQ(eps.size(), 512);
  int interior = 0;
  for (int i = 0; i < out.size(); ++i) {
    const float e = eps[i];
    ASSERT_GE(e, 0.0f);
    ASSERT_LE(e, 1.0f);
    if (e > 0.05f && e < 0.95f) ++interior;
    for (int j = 0; j < 5; ++j) {
      expect_on_segment(out.obs(i, j), t.obs(i, j), t1.obs(i, j), e);
      expect_on_segment(out.next_obs(i, j), t.next_obs(i, j), t1.next_obs(i, j), e);
    }
    for (int j = 0; j < 2; ++j) expect_on_segment(out.action(i, j), t.action(i, j), t1.action(i, j), e);
    expect_on_segment(out.reward[i], t.reward[i], t1.reward[i], e);
    expect_on_segment(out.terminal[i], t.terminal[i], t1.terminal[i], e);
    // The same eps, recovered from the reward alone, explains obs[0].
    const float dr = t.reward[i] - t1.reward[i];
    if (std::abs(dr) > 0.5f) {
      const float from_reward = (out.reward[i] - t1.reward[i]) / dr;
      EXPECT_NEAR(from_reward, e, 1e-4f);
      EXPECT_NEAR(out.obs(i, 0), from_reward * t.obs(i, 0) + (1 - from_reward) * t1.obs(i, 0),
                  1e-3f);
    }
  }
  EXPECT_GT(interior, 100) << "eps never strictly inside the segment";
}

class BetaMoments : public ::testing::TestWithParam<float> {};

TEST_P(BetaMoments, MeanAndVarianceMatchBetaBeta) {
  const float beta = GetParam();
  common::Rng rng(42);
  SymmetricBetaSampler sampler(beta);
  constexpr int kDraws = 200000;
  double sum = 0.0;
  double sum_sq = 0.0;
  for (int i = 0; i < kDraws; ++i) {
    const double e = sampler(rng);
    ASSERT_GE(e, 0.0);
    ASSERT_LE(e, 1.0);
    sum += e;
    sum_sq += e * e;
  }
  const double mean = sum / kDraws;
  const double var = sum_sq / kDraws - mean * mean;
  const double expected_var = 1.0 / (4.0 * (2.0 * beta + 1.0));
  // Standard error of the mean is sqrt(var / n) <= 1e-3.
  EXPECT_NEAR(mean, 0.5, 0.005);
  EXPECT_NEAR(var, expected_var, 0.02 * expected_var);
}

INSTANTIATE_TEST_SUITE_P(Betas, BetaMoments, ::testing::Values(0.2f, 0.5f, 1.0f));

TEST(Mixup, TinyBetaGivesEndpointsNotNaN) {
  common::Rng rng(9);
  SymmetricBetaSampler sampler(1e-3f);
  int near_ends = 0;
  double sum = 0.0;
  for (int i = 0; i < 20000; ++i) {
    const float e = sampler(rng);
    ASSERT_TRUE(std::isfinite(e));
    ASSERT_GE(e, 0.0f);
    ASSERT_LE(e, 1.0f);
    if (e < 0.01f || e > 0.99f) ++near_ends;
    sum += e;
  }
  EXPECT_GT(near_ends, 19000);
  EXPECT_NEAR(sum / 20000.0, 0.5, 0.03);
}

TEST(Mixup, BetaZeroIsPlainSacBitIdentical) {
  common::Rng rng(2);
  const TransitionBatch t = random_batch(64, 7, 3, rng);
  const TransitionBatch t1 = random_batch(64, 7, 3, rng);
  for (float beta : {0.0f, -1.0f}) {
    common::Rng used(5);
    const common::Rng untouched = used;
    TransitionBatch out;
    Eigen::VectorXf eps;
    mix(t, t1, beta, used, out, &eps);
    ASSERT_EQ(out.size(), 64);
    EXPECT_EQ(std::memcmp(out.obs.data(), t.obs.data(), sizeof(float) * 64 * 7), 0);
    EXPECT_EQ(std::memcmp(out.next_obs.data(), t.next_obs.data(), sizeof(float) * 64 * 7), 0);
    EXPECT_EQ(std::memcmp(out.action.data(), t.action.data(), sizeof(float) * 64 * 3), 0);
    EXPECT_EQ(std::memcmp(out.reward.data(), t.reward.data(), sizeof(float) * 64), 0);
    EXPECT_EQ(std::memcmp(out.terminal.data(), t.terminal.data(), sizeof(float) * 64), 0);
    EXPECT_TRUE((eps.array() == 1.0f).all());
    EXPECT_TRUE(used == untouched) << "plain SAC must not consume randomness";
  }
}

TEST(Mixup, DisabledConfigPassesBetaZero) {
  MixupConfig config;
  EXPECT_EQ(config.mix_beta(0.7f), 0.7f);
  config.enabled = false;
  EXPECT_EQ(config.mix_beta(0.7f), 0.0f);
}

TEST(Mixup, ConfigIsValidated) {
  MixupConfig config;
  EXPECT_NO_THROW(config.validate());
  config.initial_beta = 0.0f;
  EXPECT_THROW(config.validate(), common::ConfigError);
  config.initial_beta = 1.5f;
  EXPECT_THROW(config.validate(), common::ConfigError);
  config.initial_beta = std::nanf("");
  EXPECT_THROW(config.validate(), common::ConfigError);
  config.initial_beta = 1.0f;
  EXPECT_EQ(config.reward_gap_limit(), std::numeric_limits<float>::infinity());
  config.max_reward_gap = 0.5f;
  EXPECT_NO_THROW(config.validate());
  EXPECT_EQ(config.reward_gap_limit(), 0.5f);
  config.max_reward_gap = -0.1f;
  EXPECT_THROW(config.validate(), common::ConfigError);
  config.max_reward_gap = std::numeric_limits<float>::infinity();
  EXPECT_THROW(config.validate(), common::ConfigError);
  config.max_reward_gap.reset();
  config.max_slot_jump = 0.25f;
  EXPECT_NO_THROW(config.validate());
  config.max_slot_jump = 0.0f;
  EXPECT_THROW(config.validate(), common::ConfigError);
}

TEST(Mixup, PairsAcrossARewardJumpAreNotMixed) {
  // Rewards in [-3, 3]: with a gap limit of 2 some rows jump and some do not.
  common::Rng rng(4);
  const TransitionBatch t = random_batch(400, 5, 2, rng);
  const TransitionBatch t1 = random_batch(400, 5, 2, rng);
  common::Rng plain_rng(11);
  common::Rng gap_rng(11);
  TransitionBatch plain;
  TransitionBatch guarded;
  Eigen::VectorXf plain_eps;
  Eigen::VectorXf guarded_eps;
  mix(t, t1, 0.5f, plain_rng, plain, &plain_eps);
  MixGuard guard;
  guard.max_reward_gap = 2.0f;
  int unmixed = -1;
  mix(t, t1, 0.5f, gap_rng, guarded, &guarded_eps, guard, &unmixed);
  int jumps = 0;
  for (int i = 0; i < t.size(); ++i) {
    if (std::abs(t.reward[i] - t1.reward[i]) > 2.0f) {
      ++jumps;
      EXPECT_EQ(guarded_eps[i], 1.0f);
      EXPECT_TRUE(guarded.obs.row(i) == t.obs.row(i));
      EXPECT_TRUE(guarded.next_obs.row(i) == t.next_obs.row(i));
      EXPECT_TRUE(guarded.action.row(i) == t.action.row(i));
      EXPECT_EQ(guarded.reward[i], t.reward[i]);
      EXPECT_EQ(guarded.terminal[i], t.terminal[i]);
    } else {
      // Same rng stream: a row without a jump is mixed exactly as without the limit.
      EXPECT_EQ(guarded_eps[i], plain_eps[i]);
      EXPECT_TRUE(guarded.obs.row(i) == plain.obs.row(i));
      EXPECT_EQ(guarded.reward[i], plain.reward[i]);
    }
  }
  // |U - U'| > 2 for U, U' ~ U(-3, 3) has probability (6 - 2)^2 / 6^2 = 4/9:
  // ~178 of 400 rows (standard deviation ~10).
  EXPECT_GT(jumps, 140);
  EXPECT_LT(jumps, 220);
  EXPECT_EQ(unmixed, jumps);
  EXPECT_TRUE(gap_rng == plain_rng) << "the limit must not change how much randomness is used";
}

TEST(Mixup, PairsWhoseObservationJumpsAreNotMixed) {
  // Feature 1 limited to 0.5 (in obs and next_obs), the others free.
  common::Rng rng(6);
  TransitionBatch t = random_batch(4, 3, 1, rng);
  TransitionBatch t1 = random_batch(4, 3, 1, rng);
  t.reward.setZero();
  t1.reward.setZero();
  t.obs.col(1).setZero();
  t.next_obs.col(1).setZero();
  t1.obs.col(1) << 0.4f, 0.6f, 0.0f, -0.4f;       // row 1 jumps in obs
  t1.next_obs.col(1) << 0.0f, 0.0f, -0.7f, 0.4f;  // row 2 jumps in next_obs
  t1.obs.col(0).setConstant(100.0f);              // unlimited feature: never a jump
  MixGuard guard;
  guard.max_obs_jump = Eigen::VectorXf::Constant(3, std::numeric_limits<float>::infinity());
  guard.max_obs_jump[1] = 0.5f;
  TransitionBatch out;
  Eigen::VectorXf eps;
  int unmixed = 0;
  common::Rng mix_rng(8);
  mix(t, t1, 1.0f, mix_rng, out, &eps, guard, &unmixed);
  EXPECT_EQ(unmixed, 2);
  EXPECT_EQ(eps[1], 1.0f);
  EXPECT_EQ(eps[2], 1.0f);
  EXPECT_TRUE(out.obs.row(1) == t.obs.row(1));
  EXPECT_TRUE(out.next_obs.row(2) == t.next_obs.row(2));
  for (int row : {0, 3}) {
    EXPECT_LT(eps[row], 1.0f) << "row " << row << " has no jump and must be mixed";
    EXPECT_NEAR(out.obs(row, 0), eps[row] * t.obs(row, 0) + (1 - eps[row]) * 100.0f, 1e-3f);
  }
  // A guard of the wrong width is a programming error.
  guard.max_obs_jump.resize(2);
  EXPECT_DEATH(mix(t, t1, 1.0f, mix_rng, out, &eps, guard), "max_obs_jump");
}

TEST(Mixup, SeededMixIsReproducible) {
  common::Rng rng(3);
  const TransitionBatch t = random_batch(32, 4, 2, rng);
  const TransitionBatch t1 = random_batch(32, 4, 2, rng);
  common::Rng a(77);
  common::Rng b(77);
  TransitionBatch out_a;
  TransitionBatch out_b;
  mix(t, t1, 0.8f, a, out_a);
  mix(t, t1, 0.8f, b, out_b);
  EXPECT_TRUE(out_a.obs == out_b.obs);
  EXPECT_TRUE(out_a.reward == out_b.reward);
}

}  // namespace
}  // namespace mact::common
