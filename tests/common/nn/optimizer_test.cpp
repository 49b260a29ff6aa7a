#include "common/nn/optimizer.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/util/config_error.h"

namespace mact::common {
namespace {

TEST(AdamTest, StepsMatchHandComputedValues) {
  AdamConfig config;
  config.learning_rate = 0.1f;
  config.beta1 = 0.9f;
  config.beta2 = 0.999f;
  config.epsilon = 1e-8f;
  AdamState state(2);
  Eigen::VectorXf p(2);
  p << 1.0f, -2.0f;
  Eigen::VectorXf g(2);
  g << 0.5f, -4.0f;

  // Step 1: m = 0.1 g, v = 0.001 g^2; mhat = g, vhat = g^2 -> p -= lr * sign(g).
  adam_step(config, state, p, g);
  EXPECT_EQ(state.step, 1);
  EXPECT_NEAR(p[0], 1.0 - 0.1, 1e-6);
  EXPECT_NEAR(p[1], -2.0 + 0.1, 1e-6);
  EXPECT_NEAR(state.m[0], 0.05, 1e-6);
  EXPECT_NEAR(state.v[1], 0.016, 1e-5);  // float (1 - 0.999f)

  // Step 2 with g2: computed in double by hand.
  Eigen::VectorXf g2(2);
  g2 << -1.0f, 2.0f;
  adam_step(config, state, p, g2);
  for (int i = 0; i < 2; ++i) {
    const double m = 0.9 * (0.1 * g[i]) + 0.1 * g2[i];
    const double v = 0.999 * (0.001 * g[i] * g[i]) + 0.001 * g2[i] * g2[i];
    const double mhat = m / (1 - 0.81);
    const double vhat = v / (1 - 0.999 * 0.999);
    const double p1 = (i == 0 ? 0.9 : -1.9);
    EXPECT_NEAR(p[i], p1 - 0.1 * mhat / (std::sqrt(vhat) + 1e-8), 1e-6) << i;
  }
  EXPECT_EQ(state.step, 2);
}

TEST(AdamTest, ConfigValidationNamesTheField) {
  AdamConfig config;
  config.beta2 = 1.0f;
  try {
    config.validate("critic_adam");
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& error) {
    EXPECT_NE(std::string(error.what()).find("critic_adam.beta2"), std::string::npos);
  }
}

TEST(PolyakTest, MovesTargetByTau) {
  Eigen::VectorXf source(3), target(3);
  source << 1, 2, 3;
  target << 0, 0, 10;
  polyak_update(source, target, 0.25f);
  EXPECT_FLOAT_EQ(target[0], 0.25f);
  EXPECT_FLOAT_EQ(target[1], 0.5f);
  EXPECT_FLOAT_EQ(target[2], 0.75f * 10 + 0.25f * 3);
  polyak_update(source, target, 1.0f);
  EXPECT_TRUE(target.isApprox(source));
}

}  // namespace
}  // namespace mact::common
