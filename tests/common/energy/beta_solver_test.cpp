#include "common/energy/beta_solver.h"

#include <cmath>
#include <functional>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "common/util/config_error.h"

namespace mact::common {
namespace {

float solve(BetaSolver& solver, const std::function<float(float)>& energy_of_beta, int updates) {
  for (int i = 0; i < updates; ++i) solver.update(energy_of_beta(solver.beta()));
  return solver.beta();
}

BetaSolverConfig fast_config() {
  BetaSolverConfig config;
  config.learning_rate = 1.0f;
  config.max_log_step = 0.1f;
  return config;
}

// n transitions of a 3-dim observation and 2-dim action, uniform in [-3, 3],
// zero targets: pairs for the energy of a freshly initialised model.
common::TransitionBatch random_batch(int n, common::Rng& rng) {
  std::uniform_real_distribution<float> uniform(-3.0f, 3.0f);
  common::TransitionBatch b;
  b.resize(n, 3, 2);
  for (int k = 0; k < n; ++k) {
    for (int j = 0; j < 3; ++j) b.obs(k, j) = uniform(rng);
    for (int j = 0; j < 2; ++j) b.action(k, j) = uniform(rng);
  }
  b.next_obs.setZero();
  b.reward.setZero();
  b.terminal.setZero();
  return b;
}

TEST(BetaSolver, MovesUpBelowToleranceAndDownAbove) {
  BetaSolverConfig config;
  config.initial_beta = 0.5f;
  BetaSolver solver(config);
  const float start = solver.beta();
  EXPECT_FLOAT_EQ(start, 0.5f);
  const float up = solver.update(0.0f);  // energy < M = 0.1
  EXPECT_GT(up, start);
  EXPECT_EQ(up, solver.beta());
  BetaSolver down_solver(config);
  EXPECT_LT(down_solver.update(0.5f), start);  // energy > M
  BetaSolver still(config);
  EXPECT_FLOAT_EQ(still.update(config.tolerance), start);  // on the constraint
  // Step size is proportional to the violation below the clip.
  BetaSolver small(config);
  BetaSolver large(config);
  const float small_step = std::log(small.update(0.102f)) - std::log(start);
  const float large_step = std::log(large.update(0.104f)) - std::log(start);
  EXPECT_NEAR(large_step, 2.0f * small_step, 1e-6f);
}

TEST(BetaSolver, ClampsHold) {
  BetaSolverConfig config;
  config.initial_beta = 0.5f;
  BetaSolver solver(config);
  for (int i = 0; i < 5000; ++i) solver.update(0.0f);
  EXPECT_EQ(solver.beta(), 1.0f);
  EXPECT_EQ(solver.log_beta(), 0.0f);
  for (int i = 0; i < 20000; ++i) {
    solver.update(1e30f);
    ASSERT_GE(solver.beta(), config.beta_min);
    ASSERT_LE(solver.beta(), 1.0f);
  }
  EXPECT_FLOAT_EQ(solver.beta(), config.beta_min);
  // One update moves log(beta) by at most max_log_step.
  BetaSolver clipped(config);
  EXPECT_NEAR(std::log(clipped.update(1e30f)), std::log(0.5f) - config.max_log_step, 1e-6f);
  solver.set_beta(7.0f);
  EXPECT_EQ(solver.beta(), 1.0f);
  solver.set_beta(0.0f);
  EXPECT_FLOAT_EQ(solver.beta(), config.beta_min);
}

TEST(BetaSolver, IgnoresNonFiniteOrNegativeMeasurements) {
  BetaSolver solver(BetaSolverConfig{});
  const float before = solver.beta();
  solver.update(std::numeric_limits<float>::quiet_NaN());
  solver.update(std::numeric_limits<float>::infinity());
  solver.update(-1.0f);
  EXPECT_EQ(solver.beta(), before);
  EXPECT_EQ(solver.rejected_measurements(), 3);
  EXPECT_EQ(solver.updates(), 0);
}

TEST(BetaSolver, ConvergesToTheLargestFeasibleBetaOnALinearCurve) {
  // E(beta) = c * beta, M = 0.1: feasible iff beta <= M / c = 0.2.
  const float c = 0.5f;
  BetaSolver solver(fast_config());
  const float beta = solve(solver, [&](float b) { return c * b; }, 300);
  EXPECT_NEAR(beta, 0.2f, 0.002f);
  EXPECT_LE(c * beta, 0.1f + 1e-3f);
}

TEST(BetaSolver, DefaultStepConvergesToo) {
  const float c = 0.5f;
  BetaSolver solver(BetaSolverConfig{});
  const float beta = solve(solver, [&](float b) { return c * b; }, 20000);
  EXPECT_NEAR(beta, 0.2f, 0.005f);
}

TEST(BetaSolver, ConvergesOnAMonotoneNonlinearCurve) {
  // E(beta) = 0.4 beta^2: beta* = 0.5.
  BetaSolver solver(fast_config());
  const float beta = solve(solver, [](float b) { return 0.4f * b * b; }, 500);
  EXPECT_NEAR(beta, 0.5f, 0.005f);
  EXPECT_LE(0.4f * beta * beta, 0.1f + 1e-3f);
}

TEST(BetaSolver, StaysAtOneWhenEveryBetaIsFeasible) {
  BetaSolverConfig config = fast_config();
  config.initial_beta = 0.01f;
  BetaSolver solver(config);
  EXPECT_EQ(solve(solver, [](float b) { return 0.05f * b; }, 500), 1.0f);
}

TEST(BetaSolver, NoisyMeasurementsAverageToTheConstraint) {
  common::Rng rng(1);
  std::normal_distribution<float> noise(0.0f, 0.3f);
  const float c = 0.5f;
  BetaSolver solver(BetaSolverConfig{});
  double sum = 0.0;
  int count = 0;
  for (int i = 0; i < 40000; ++i) {
    const float measured = std::max(0.0f, c * solver.beta() * (1.0f + noise(rng)));
    solver.update(measured);
    if (i >= 20000) {
      sum += solver.beta();
      ++count;
    }
  }
  EXPECT_NEAR(sum / count, 0.2, 0.02);
}

TEST(BetaSolver, MeetsTheConstraintWithARealEnergyModel) {
  common::Rng rng(2);
  EnergyModelConfig model_config;
  model_config.hidden_sizes = {32, 32};
  EnergyModel model(model_config, 3, 2, rng);
  const common::TransitionBatch t = random_batch(256, rng);
  const common::TransitionBatch t1 = random_batch(256, rng);
  const float energy_at_one = estimate_energy(model, t, t1, 1.0f, rng);
  ASSERT_GT(energy_at_one, 1e-4f);

  BetaSolverConfig config;
  config.tolerance = energy_at_one / 4.0f;  // beta = 1 is infeasible
  config.learning_rate = 0.5f / config.tolerance;
  config.max_log_step = 0.05f;
  BetaSolver solver(config);
  for (int i = 0; i < 600; ++i) solver.update(estimate_energy(model, t, t1, solver.beta(), rng));
  EXPECT_LT(solver.beta(), 0.9f);
  EXPECT_GT(solver.beta(), config.beta_min);
  double mean_energy = 0.0;
  for (int i = 0; i < 20; ++i) mean_energy += estimate_energy(model, t, t1, solver.beta(), rng);
  mean_energy /= 20.0;
  EXPECT_NEAR(mean_energy, config.tolerance, 0.2 * config.tolerance);
}

// Relative tolerance: E(beta) = scale * beta^2 and E_1 = scale; M_eff = rho * E_1
// binds at beta* = sqrt(rho) whatever the energy's scale (the absolute M of
// the reference never binds below 0.1; here it would need tuning per scale).
TEST(BetaSolver, RelativeToleranceBindsOnEveryEnergyScale) {
  for (const float scale : {1e-6f, 3e-5f, 1.0f, 1e4f}) {
    BetaSolverConfig config;
    config.relative_tolerance = 0.25f;
    config.relative_learning_rate = 0.05f;
    config.max_log_step = 0.05f;
    BetaSolver solver(config);
    for (int i = 0; i < 2000; ++i) solver.update(scale * solver.beta() * solver.beta(), scale);
    EXPECT_NEAR(solver.beta(), 0.5f, 0.01f) << "scale " << scale;
    EXPECT_NEAR(solver.effective_tolerance(), 0.25f * scale, 1e-6f * scale) << "scale " << scale;
    EXPECT_EQ(solver.updates(), 2000);
  }
}

TEST(BetaSolver, RelativeStepIsTheViolationOverTheTolerance) {
  BetaSolverConfig config;
  config.initial_beta = 0.5f;
  config.relative_tolerance = 0.2f;
  config.relative_learning_rate = 1e-3f;
  // E = 2 M_eff: the violation (E - M) / M is 1, the step 1e-3 (below the clip).
  for (const float reference : {1e-5f, 10.0f}) {
    BetaSolver solver(config);
    const float beta = solver.update(2.0f * 0.2f * reference, reference);
    EXPECT_NEAR(std::log(beta), std::log(0.5f) - 1e-3f, 1e-6f) << reference;
  }
  // Default relative step: learning_rate * M of the hand-tuned absolute runs.
  EXPECT_FLOAT_EQ(BetaSolverConfig{}.relative_learning_rate, 1e-3f);
  // The absolute mode ignores the reference.
  BetaSolverConfig absolute;
  absolute.initial_beta = 0.5f;
  BetaSolver a(absolute);
  BetaSolver b(absolute);
  EXPECT_EQ(a.update(0.3f, 123.0f), b.update(0.3f));
  EXPECT_FLOAT_EQ(a.effective_tolerance(), absolute.tolerance);
}

TEST(BetaSolver, RelativeModeIgnoresAReferenceWithoutSignal) {
  BetaSolverConfig config;
  config.relative_tolerance = 0.3f;
  BetaSolver solver(config);
  const float before = solver.beta();
  solver.update(1e-5f, 0.0f);
  solver.update(1e-5f, -1.0f);
  solver.update(1e-5f, std::numeric_limits<float>::quiet_NaN());
  solver.update(std::numeric_limits<float>::infinity(), 1e-5f);
  EXPECT_EQ(solver.beta(), before);
  EXPECT_EQ(solver.rejected_measurements(), 4);
  EXPECT_EQ(solver.updates(), 0);
}

TEST(BetaSolver, RelativeToleranceMeetsTheConstraintWithARealEnergyModel) {
  common::Rng rng(3);
  EnergyModelConfig model_config;
  model_config.hidden_sizes = {32, 32};
  EnergyModel model(model_config, 3, 2, rng);
  const common::TransitionBatch t = random_batch(256, rng);
  const common::TransitionBatch t1 = random_batch(256, rng);
  BetaSolverConfig config;
  config.relative_tolerance = 0.3f;
  config.relative_learning_rate = 0.02f;
  config.max_log_step = 0.05f;
  BetaSolver solver(config);
  for (int i = 0; i < 1500; ++i) {
    const float e = estimate_energy(model, t, t1, solver.beta(), rng);
    solver.update(e, estimate_energy(model, t, t1, 1.0f, rng));
  }
  EXPECT_LT(solver.beta(), 0.9f);
  EXPECT_GT(solver.beta(), config.beta_min);
  double mean_energy = 0.0;
  double mean_reference = 0.0;
  for (int i = 0; i < 40; ++i) {
    mean_energy += estimate_energy(model, t, t1, solver.beta(), rng);
    mean_reference += estimate_energy(model, t, t1, 1.0f, rng);
  }
  EXPECT_NEAR(mean_energy / mean_reference, 0.3, 0.06);
}

TEST(BetaSolver, ConfigIsValidated) {
  BetaSolverConfig config;
  config.tolerance = 0.0f;
  EXPECT_THROW(BetaSolver{config}, common::ConfigError);
  config = BetaSolverConfig{};
  config.beta_min = 0.0f;
  EXPECT_THROW(BetaSolver{config}, common::ConfigError);
  config = BetaSolverConfig{};
  config.initial_beta = 1e-4f;  // below beta_min
  EXPECT_THROW(BetaSolver{config}, common::ConfigError);
  config = BetaSolverConfig{};
  config.initial_beta = 1.5f;
  EXPECT_THROW(BetaSolver{config}, common::ConfigError);
  config = BetaSolverConfig{};
  config.learning_rate = -1.0f;
  EXPECT_THROW(BetaSolver{config}, common::ConfigError);
  config = BetaSolverConfig{};
  config.max_log_step = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(BetaSolver{config}, common::ConfigError);
  for (const float rho : {1.0f, -0.1f, std::numeric_limits<float>::quiet_NaN()}) {
    config = BetaSolverConfig{};
    config.relative_tolerance = rho;
    try {
      BetaSolver solver{config};
      ADD_FAILURE() << "accepted relative_tolerance " << rho;
    } catch (const common::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("relative_tolerance"), std::string::npos) << e.what();
    }
  }
  config = BetaSolverConfig{};
  config.relative_tolerance = 0.3f;
  config.relative_learning_rate = 0.0f;
  EXPECT_THROW(BetaSolver{config}, common::ConfigError);
}

}  // namespace
}  // namespace mact::common
