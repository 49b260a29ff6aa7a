#include "common/nn/gaussian_policy.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <unistd.h>

#include "common/util/config_error.h"

namespace mact::common {
namespace {

double gaussian_log_density(double x, double mean, double std) {
  const double z = (x - mean) / std;
  return -0.5 * z * z - std::log(std) - 0.5 * std::log(2.0 * M_PI);
}

TEST(SquashedGaussianTest, StableCorrectionEqualsDirectFormula) {
  for (const float u : {-3.0f, -1.0f, -0.1f, 0.0f, 0.4f, 2.5f}) {
    const double t = std::tanh(static_cast<double>(u));
    EXPECT_NEAR(log1m_tanh_squared(u), std::log(1.0 - t * t), 1e-5) << u;
  }
  // Where 1 - tanh^2 rounds to 0 in float, the stable form stays finite and
  // follows the asymptote log 4 - 2|u|.
  EXPECT_NEAR(log1m_tanh_squared(30.0f), std::log(4.0) - 60.0, 1e-3);
  EXPECT_NEAR(log1m_tanh_squared(-30.0f), std::log(4.0) - 60.0, 1e-3);
}

TEST(SquashedGaussianTest, LogProbMatchesChangeOfVariables) {
  const double mean = 0.3, log_std = -0.4, std = std::exp(log_std);
  for (const double a : {-0.9, -0.5, 0.0, 0.2, 0.7, 0.95}) {
    const double u = std::atanh(a);
    const double expected = gaussian_log_density(u, mean, std) - std::log(1.0 - a * a);
    EXPECT_NEAR(squashed_gaussian_log_prob(static_cast<float>(u), static_cast<float>(mean),
                                           static_cast<float>(log_std)),
                expected, 1e-4)
        << a;
  }
}

TEST(SquashedGaussianTest, DensityIntegratesToOneOverTheActionInterval) {
  for (const auto& [mean, log_std] : {std::pair{0.3f, -0.5f}, std::pair{-0.8f, -1.0f},
                                      std::pair{0.0f, 0.2f}}) {
    // Midpoint rule in a over (-1, 1); the density vanishes at both ends.
    constexpr int kSteps = 200000;
    double integral = 0.0;
    for (int i = 0; i < kSteps; ++i) {
      const double a = -1.0 + (i + 0.5) * 2.0 / kSteps;
      const float u = static_cast<float>(std::atanh(a));
      integral += std::exp(static_cast<double>(squashed_gaussian_log_prob(u, mean, log_std)));
    }
    integral *= 2.0 / kSteps;
    EXPECT_NEAR(integral, 1.0, 2e-3) << "mean " << mean << " log_std " << log_std;
  }
}

class GaussianPolicyTest : public ::testing::Test {
 protected:
  void SetUp() override {
    Rng rng(21);
    policy_ = GaussianPolicy(6, 2, {16, 16}, kHash, rng);
    obs_ = RowMatrix::Random(5, 6);
  }
  static constexpr std::uint64_t kHash = 0xfeedULL;
  GaussianPolicy policy_;
  RowMatrix obs_;
};

TEST_F(GaussianPolicyTest, DeterministicActionIsTanhOfMean) {
  RowMatrix actions;
  policy_.act_deterministic(obs_, actions);
  ASSERT_EQ(actions.rows(), 5);
  ASSERT_EQ(actions.cols(), 2);
  MlpWorkspace ws;
  policy_.network().forward(obs_, ws);
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 2; ++j) EXPECT_NEAR(actions(i, j), std::tanh(ws.output()(i, j)), 1e-6);
  }
  // Batch 1 gives the same as the row of the batch.
  RowMatrix one;
  policy_.act_deterministic(obs_.row(3), one);
  EXPECT_TRUE(one.isApprox(actions.row(3), 1e-6f));
}

TEST_F(GaussianPolicyTest, SamplesFollowMeanAndClampedStd) {
  // Force mean 0.2 and log_std -1 for dimension 0 and a huge log_std (clamped
  // to 2) for dimension 1 by zeroing the last layer's weights.
  Mlp& net = policy_.network();
  net.weight(2).setZero();
  net.bias(2) << 0.2f, 0.0f, -1.0f, 50.0f;
  RowMatrix one_obs = obs_.row(0);
  Rng rng(5);
  RowMatrix action;
  double sum_u = 0, sum_u2 = 0;
  double sum_u1_sq = 0;
  constexpr int kSamples = 20000;
  for (int i = 0; i < kSamples; ++i) {
    policy_.act_sample(one_obs, rng, action);
    ASSERT_LT(std::abs(action(0, 0)), 1.0f);
    const double u = std::atanh(static_cast<double>(action(0, 0)));
    sum_u += u;
    sum_u2 += u * u;
    const double a1 = std::clamp(static_cast<double>(action(0, 1)), -0.999999, 0.999999);
    sum_u1_sq += std::atanh(a1) * std::atanh(a1);
  }
  const double mean = sum_u / kSamples;
  const double std = std::sqrt(sum_u2 / kSamples - mean * mean);
  EXPECT_NEAR(mean, 0.2, 0.01);
  EXPECT_NEAR(std, std::exp(-1.0), 0.01);
  // Dimension 1 has std e^2 ~ 7.4 (clamped), not e^50: tanh saturates at
  // float precision for |u| > ~9, so the recovered spread is bounded, but
  // clearly large.
  EXPECT_GT(std::sqrt(sum_u1_sq / kSamples), 3.0);
}

TEST_F(GaussianPolicyTest, SaveLoadRoundTripAndHashMismatchRefused) {
  const std::string path = ::testing::TempDir() + "mact_policy_" + std::to_string(::getpid());
  policy_.save(path);
  const GaussianPolicy loaded = GaussianPolicy::load(path, kHash);
  EXPECT_EQ(loaded.obs_dim(), 6);
  EXPECT_EQ(loaded.act_dim(), 2);
  EXPECT_EQ(loaded.obs_spec_hash(), kHash);
  EXPECT_EQ(loaded.network().parameters(), policy_.network().parameters());
  RowMatrix a, b;
  policy_.act_deterministic(obs_, a);
  loaded.act_deterministic(obs_, b);
  EXPECT_EQ(a, b);
  try {
    GaussianPolicy::load(path, kHash ^ 1);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& error) {
    EXPECT_NE(std::string(error.what()).find(path), std::string::npos);
    EXPECT_NE(std::string(error.what()).find("obs_spec_hash"), std::string::npos);
  }
  // A generic network file is not a policy.
  save_mlp(path, policy_.network(), kHash, NetworkRole::kGeneric);
  EXPECT_THROW(GaussianPolicy::load(path, kHash), ConfigError);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace mact::common
