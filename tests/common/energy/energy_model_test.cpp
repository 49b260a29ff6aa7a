#include "common/energy/energy_model.h"

#include <cmath>

#include <gtest/gtest.h>

#include "common/util/config_error.h"

namespace mact::common {
namespace {

constexpr int kObsDim = 3;
constexpr int kActDim = 2;

// A linear system s' = A s + B a, r = w.s + u.a, d = 0.
struct LinearSystem {
  // Dynamic-size Eigen types: GCC 12 with -march=native (AVX-512) reports
  // false maybe-uninitialized warnings on small fixed-size ones.
  Eigen::MatrixXf a{kObsDim, kObsDim};
  Eigen::MatrixXf b{kObsDim, kActDim};
  Eigen::VectorXf w{kObsDim};
  Eigen::VectorXf u{kActDim};
  float next_scale = 1.0f;  // multiplies s' (to exercise target normalisation)

  LinearSystem() {
    a << 0.9f, 0.1f, 0.0f, -0.2f, 0.8f, 0.1f, 0.0f, 0.3f, 0.7f;
    b << 0.5f, 0.0f, 0.1f, 0.4f, -0.3f, 0.2f;
    w << 1.0f, -0.5f, 0.25f;
    u << 0.3f, -0.6f;
  }

  void fill(int n, common::Rng& rng, common::TransitionBatch& batch) const {
    std::uniform_real_distribution<float> uniform(-1.0f, 1.0f);
    batch.resize(n, kObsDim, kActDim);
    for (int k = 0; k < n; ++k) {
      Eigen::VectorXf s(kObsDim);
      Eigen::VectorXf act(kActDim);
      for (int j = 0; j < kObsDim; ++j) s[j] = uniform(rng);
      for (int j = 0; j < kActDim; ++j) act[j] = uniform(rng);
      batch.obs.row(k) = s.transpose();
      batch.action.row(k) = act.transpose();
      batch.next_obs.row(k) = next_scale * (a * s + b * act).transpose();
      batch.reward[k] = w.dot(s) + u.dot(act);
      batch.terminal[k] = 0.0f;
    }
  }
};

common::TransitionBatch random_batch(int n, common::Rng& rng, float scale = 1.0f) {
  std::uniform_real_distribution<float> uniform(-scale, scale);
  common::TransitionBatch batch;
  batch.resize(n, kObsDim, kActDim);
  for (int k = 0; k < n; ++k) {
    for (int j = 0; j < kObsDim; ++j) {
      batch.obs(k, j) = uniform(rng);
      batch.next_obs(k, j) = uniform(rng);
    }
    for (int j = 0; j < kActDim; ++j) batch.action(k, j) = uniform(rng);
    batch.reward[k] = uniform(rng);
    batch.terminal[k] = 0.0f;
  }
  return batch;
}

EnergyModelConfig small_config(std::vector<int> hidden) {
  EnergyModelConfig config;
  config.hidden_sizes = std::move(hidden);
  config.learning_rate = 1e-3f;
  config.batch_size = 64;
  return config;
}

float held_out_mse(EnergyModel& model, const common::TransitionBatch& batch) {
  const RowMatrix& y = model.predict(batch.obs, batch.action);
  RowMatrix target(batch.size(), model.output_dim());
  target.leftCols(kObsDim) = batch.next_obs;
  target.col(kObsDim) = batch.reward;
  target.col(kObsDim + 1) = batch.terminal;
  return (y - target).squaredNorm() / static_cast<float>(target.size());
}

TEST(EnergyModel, MseTrainingFitsALinearSystem) {
  common::Rng rng(1);
  EnergyModel model(small_config({32, 32}), kObsDim, kActDim, rng);
  ASSERT_EQ(model.output_dim(), kObsDim + 2);
  const LinearSystem system;
  common::TransitionBatch held_out;
  system.fill(512, rng, held_out);
  const float before = held_out_mse(model, held_out);
  float first_loss = 0.0f;
  float last_loss = 0.0f;
  common::TransitionBatch batch;
  for (int step = 0; step < 2000; ++step) {
    system.fill(64, rng, batch);
    const float loss = model.train_step(batch);
    ASSERT_TRUE(std::isfinite(loss));
    if (step == 0) first_loss = loss;
    last_loss = loss;
  }
  const float after = held_out_mse(model, held_out);
  EXPECT_LT(last_loss, 0.05f * first_loss);
  EXPECT_LT(after, 0.05f * before);
  EXPECT_LT(after, 5e-3f);
}

TEST(EnergyModel, TrainCallsTheSamplerPerStep) {
  common::Rng rng(2);
  EnergyModelConfig config = small_config({16});
  config.train_steps_per_call = 3;
  config.batch_size = 10;
  EnergyModel model(config, kObsDim, kActDim, rng);
  const LinearSystem system;
  int calls = 0;
  const float loss = model.train([&](int n, common::TransitionBatch& b) {
    EXPECT_EQ(n, 10);
    ++calls;
    system.fill(n, rng, b);
  });
  EXPECT_EQ(calls, 3);
  EXPECT_TRUE(std::isfinite(loss));
  EXPECT_GT(loss, 0.0f);
  EXPECT_EQ(model.optimizer_state().step, 3);
}

TEST(EnergyModel, NormalizedTargetsTrackScaleAndStillFit) {
  common::Rng rng(3);
  EnergyModelConfig config = small_config({32, 32});
  config.normalize_targets = true;
  EnergyModel model(config, kObsDim, kActDim, rng);
  LinearSystem system;
  system.next_scale = 100.0f;
  common::TransitionBatch batch;
  float first_loss = 0.0f;
  float last_loss = 0.0f;
  for (int step = 0; step < 1500; ++step) {
    system.fill(64, rng, batch);
    const float loss = model.train_step(batch);
    if (step == 0) first_loss = loss;
    last_loss = loss;
  }
  // s'_0 = 100 * (0.9 s0 + 0.1 s1 + 0.5 a0) with s, a ~ U(-1, 1): std = 100 *
  // sqrt((0.81 + 0.01 + 0.25) / 3).
  const Eigen::VectorXd std_dev = model.target_std();
  EXPECT_NEAR(std_dev[0], 100.0 * std::sqrt(1.07 / 3.0), 2.0);
  EXPECT_NEAR(model.target_mean()[0], 0.0, 2.0);
  EXPECT_DOUBLE_EQ(std_dev[kObsDim + 1], EnergyModel::kMinTargetStd);  // d is always 0
  EXPECT_LT(last_loss, 0.05f * first_loss);
  EXPECT_LT(last_loss, 0.02f) << "loss in standardised units";
}

TEST(EnergyModel, EnergyIsZeroForALinearModel) {
  common::Rng rng(4);
  EnergyModel model(small_config({}), kObsDim, kActDim, rng);  // f is affine
  const common::TransitionBatch t = random_batch(256, rng, 3.0f);
  const common::TransitionBatch t1 = random_batch(256, rng, 3.0f);
  std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
  Eigen::VectorXf eps(256);
  for (int k = 0; k < 256; ++k) eps[k] = uniform(rng);
  Eigen::VectorXf energy;
  model.energy(t, t1, eps, energy);
  ASSERT_EQ(energy.size(), 256);
  EXPECT_LT(energy.maxCoeff(), 1e-9f);
  EXPECT_GE(energy.minCoeff(), 0.0f);
}

TEST(EnergyModel, EnergyIsZeroAtTheEndpointsAndPositiveInside) {
  common::Rng rng(5);
  EnergyModel model(small_config({64, 64}), kObsDim, kActDim, rng);
  const common::TransitionBatch t = random_batch(256, rng, 3.0f);
  const common::TransitionBatch t1 = random_batch(256, rng, 3.0f);
  EXPECT_LT(model.mean_energy(t, t1, Eigen::VectorXf::Ones(256)), 1e-12f);
  EXPECT_LT(model.mean_energy(t, t1, Eigen::VectorXf::Zero(256)), 1e-12f);
  Eigen::VectorXf energy;
  model.energy(t, t1, Eigen::VectorXf::Constant(256, 0.5f), energy);
  EXPECT_GT(energy.mean(), 1e-4f) << "a ReLU network is not linear between far-apart inputs";
  EXPECT_GT((energy.array() > 1e-6f).count(), 128);
}

TEST(EnergyModel, ExpectedEnergyGrowsWithBeta) {
  // Small beta puts eps near 0 or 1 (nearly real transitions): low energy.
  common::Rng rng(6);
  EnergyModel model(small_config({64, 64}), kObsDim, kActDim, rng);
  const common::TransitionBatch t = random_batch(512, rng, 3.0f);
  const common::TransitionBatch t1 = random_batch(512, rng, 3.0f);
  const float low = model.estimate_energy(t, t1, 0.01f, rng);
  const float mid = model.estimate_energy(t, t1, 0.2f, rng);
  const float high = model.estimate_energy(t, t1, 1.0f, rng);
  EXPECT_LT(low, 0.2f * high);
  EXPECT_LT(mid, high);
  EXPECT_LT(low, mid);
}

TEST(EnergyModel, ConfigIsValidated) {
  common::Rng rng(7);
  EnergyModelConfig config = small_config({32, 0});
  EXPECT_THROW(EnergyModel(config, kObsDim, kActDim, rng), common::ConfigError);
  config = small_config({32});
  config.learning_rate = 0.0f;
  EXPECT_THROW(EnergyModel(config, kObsDim, kActDim, rng), common::ConfigError);
  config = small_config({32});
  config.batch_size = 0;
  EXPECT_THROW(EnergyModel(config, kObsDim, kActDim, rng), common::ConfigError);
  config = small_config({32});
  config.train_steps_per_call = 0;
  EXPECT_THROW(EnergyModel(config, kObsDim, kActDim, rng), common::ConfigError);
  EXPECT_THROW(EnergyModel(small_config({8}), 0, kActDim, rng), common::ConfigError);
}

}  // namespace
}  // namespace mact::common
