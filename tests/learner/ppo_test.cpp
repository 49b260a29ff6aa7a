#include "learner/ppo.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <numeric>
#include <random>
#include <string>
#include <unistd.h>
#include <vector>

#include "common/nn/gaussian_policy.h"
#include "common/util/config_error.h"
#include "learner/ppo_trainer.h"
#include "tests/common/nn/malloc_counter.h"

#include "tests/learner/point_task.h"

namespace mact::learner {
namespace {

using common::RowMatrix;

std::string temp_path(const std::string& name) {
  return ::testing::TempDir() + "mact_ppo_" + std::to_string(::getpid()) + "_" + name;
}

void expect_config_error(const std::function<void()>& fn, const std::string& needle) {
  try {
    fn();
    ADD_FAILURE() << "expected ConfigError naming " << needle;
  } catch (const common::ConfigError& error) {
    EXPECT_NE(std::string(error.what()).find(needle), std::string::npos) << error.what();
  }
}

// One sequence, gamma 0.9, lambda 0.8:
//   t  r  V    flags               next value       delta                   A
//   0  1  0.5                      V1 = 1.0         1 + 0.9 - 0.5 = 1.4     1.4 + 0.72 * 1.0 = 2.12
//   1  2  1.0  terminal            0                2 - 1.0 = 1.0           1.0
//   2  3  1.5                      V3 = 2.0         3 + 1.8 - 1.5 = 3.3     3.3 + 0.72 * 11 = 11.22
//   3  4  2.0  truncated (boot 10) 10               4 + 9 - 2.0 = 11.0      11.0
//   4  5  2.5  segment end (boot 7) 7               5 + 6.3 - 2.5 = 8.8     8.8
TEST(PpoGaeTest, HandComputedWithTerminalAndTruncation) {
  const std::vector<float> reward{1, 2, 3, 4, 5};
  const std::vector<float> value{0.5f, 1.0f, 1.5f, 2.0f, 2.5f};
  const std::vector<std::uint8_t> terminal{0, 1, 0, 0, 0};
  const std::vector<std::uint8_t> truncated{0, 0, 0, 1, 0};
  // Unused entries hold 1000: a bootstrap read where it must not be shows up.
  const std::vector<float> bootstrap{1000, 1000, 1000, 10, 7};
  std::vector<float> advantage(5), ret(5);
  compute_gae(5, 1, reward, value, terminal, truncated, bootstrap, 0.9f, 0.8f, advantage, ret);
  const std::vector<float> expected{2.12f, 1.0f, 11.22f, 11.0f, 8.8f};
  for (int t = 0; t < 5; ++t) {
    const auto u = static_cast<std::size_t>(t);
    EXPECT_NEAR(advantage[u], expected[u], 1e-5f) << "t = " << t;
    EXPECT_NEAR(ret[u], expected[u] + value[u], 1e-5f) << "t = " << t;
  }

  // The same sequence interleaved with a second one (step-major): each is
  // its own GAE sequence.
  const std::vector<float> reward2{-1, 0.5f, 0, 2, 1};
  const std::vector<float> value2{0.1f, 0.2f, 0.3f, 0.4f, 0.5f};
  const std::vector<std::uint8_t> none(5, 0);
  const std::vector<float> bootstrap2{1000, 1000, 1000, 1000, -3};
  std::vector<float> advantage2(5), ret2(5);
  compute_gae(5, 1, reward2, value2, none, none, bootstrap2, 0.9f, 0.8f, advantage2, ret2);
  std::vector<float> r(10), v(10), b(10), adv(10), rt(10);
  std::vector<std::uint8_t> term(10), trunc(10);
  for (std::size_t t = 0; t < 5; ++t) {
    r[2 * t] = reward[t], r[2 * t + 1] = reward2[t];
    v[2 * t] = value[t], v[2 * t + 1] = value2[t];
    b[2 * t] = bootstrap[t], b[2 * t + 1] = bootstrap2[t];
    term[2 * t] = terminal[t], term[2 * t + 1] = 0;
    trunc[2 * t] = truncated[t], trunc[2 * t + 1] = 0;
  }
  compute_gae(5, 2, r, v, term, trunc, b, 0.9f, 0.8f, adv, rt);
  for (std::size_t t = 0; t < 5; ++t) {
    EXPECT_FLOAT_EQ(adv[2 * t], advantage[t]) << t;
    EXPECT_FLOAT_EQ(adv[2 * t + 1], advantage2[t]) << t;
  }
  // Sequence 2 without cuts: A_0 = sum_k (gamma lambda)^k delta_k.
  double a0 = 0.0, discount = 1.0;
  for (std::size_t t = 0; t < 5; ++t) {
    const double next = t == 4 ? -3.0 : value2[t + 1];
    a0 += discount * (reward2[t] + 0.9 * next - value2[t]);
    discount *= 0.72;
  }
  EXPECT_NEAR(advantage2[0], a0, 1e-5);
}

TEST(PpoSurrogateTest, GradientIsZeroOutsideTheClipRangeForTheAdvantageSign) {
  const float eps = 0.2f;
  const float old_lp = -1.3f;
  // Positive advantage, ratio above 1 + eps: clipped, no gradient.
  SurrogateTerm t = clipped_surrogate(old_lp + std::log(1.5f), old_lp, 2.0f, eps);
  EXPECT_TRUE(t.clipped);
  EXPECT_EQ(t.gradient, 0.0f);
  EXPECT_NEAR(t.value, 1.2f * 2.0f, 1e-5f);
  // Negative advantage, ratio below 1 - eps: clipped, no gradient.
  t = clipped_surrogate(old_lp + std::log(0.5f), old_lp, -2.0f, eps);
  EXPECT_EQ(t.gradient, 0.0f);
  EXPECT_NEAR(t.value, 0.8f * -2.0f, 1e-5f);
  // The other sides keep the gradient (the unclipped term is the minimum).
  t = clipped_surrogate(old_lp + std::log(0.5f), old_lp, 2.0f, eps);
  EXPECT_NEAR(t.gradient, 0.5f * 2.0f, 1e-5f);
  t = clipped_surrogate(old_lp + std::log(1.5f), old_lp, -2.0f, eps);
  EXPECT_NEAR(t.gradient, 1.5f * -2.0f, 1e-5f);

  // Finite differences (in double around the float function) inside the range
  // and on the unclipped sides.
  for (const double ratio : {0.5, 0.85, 1.0, 1.1, 1.5}) {
    for (const float advantage : {-1.7f, 0.6f}) {
      const bool zero = (advantage > 0 && ratio > 1.2) || (advantage < 0 && ratio < 0.8);
      const float lp = old_lp + static_cast<float>(std::log(ratio));
      const float h = 1e-3f;
      const double fd = (static_cast<double>(clipped_surrogate(lp + h, old_lp, advantage, eps).value) -
                         clipped_surrogate(lp - h, old_lp, advantage, eps).value) /
                        (2.0 * h);
      const float g = clipped_surrogate(lp, old_lp, advantage, eps).gradient;
      if (zero) {
        EXPECT_EQ(g, 0.0f) << ratio << " " << advantage;
        EXPECT_NEAR(fd, 0.0, 1e-4) << ratio << " " << advantage;
      } else {
        EXPECT_NEAR(g, fd, 2e-3 * std::abs(fd) + 1e-4) << ratio << " " << advantage;
        EXPECT_NE(g, 0.0f);
      }
    }
  }
}

TEST(PpoGradientClipTest, ClipsToTheMaximumNormOnly) {
  Eigen::VectorXf g(2);
  g << 3.0f, 4.0f;
  EXPECT_FLOAT_EQ(clip_gradient_norm(g, 0.5f), 5.0f);
  EXPECT_NEAR(g.norm(), 0.5f, 1e-5f);
  EXPECT_NEAR(g[0] / g[1], 0.75f, 1e-6f);  // direction kept
  Eigen::VectorXf small(3);
  small << 0.1f, -0.2f, 0.05f;
  const Eigen::VectorXf before = small;
  EXPECT_NEAR(clip_gradient_norm(small, 0.5f), before.norm(), 1e-7f);
  EXPECT_EQ(small, before);
}

// A rollout filled with random data for gradient checks.
PpoRollout random_rollout(Ppo& ppo, int steps, int sequences, common::Rng& rng) {
  PpoRollout rollout(steps, sequences, ppo.obs_dim(), ppo.act_dim());
  std::uniform_real_distribution<float> uniform(-1.0f, 1.0f);
  for (Eigen::Index i = 0; i < rollout.obs.size(); ++i) rollout.obs.data()[i] = uniform(rng);
  RowMatrix actions;
  ppo.act(rollout.obs, rollout.pre_tanh, actions, rollout.log_prob, rollout.value);
  for (Eigen::Index i = 0; i < rollout.log_prob.size(); ++i) {
    rollout.log_prob[i] += 0.3f * uniform(rng);  // spread ratios around 1, some clipped
    rollout.advantage[i] = uniform(rng);
    rollout.ret[i] = rollout.value[i] + uniform(rng);
    rollout.reward[i] = uniform(rng);
  }
  std::fill(rollout.valid.begin(), rollout.valid.end(), 1);
  rollout.steps_filled = steps;
  return rollout;
}

double objective(Ppo& ppo, const PpoRollout& rollout, std::span<const std::int32_t> rows) {
  const PpoLoss loss = ppo.compute_gradients(rollout, rows);
  const PpoConfig& c = ppo.config();
  return loss.surrogate - c.entropy_coef * loss.entropy + c.value_coef * loss.value;
}

TEST(PpoTest, LossGradientsMatchFiniteDifferences) {
  PpoConfig config;
  config.hidden_sizes = {8};
  config.value_hidden_sizes = {8};
  config.minibatch_size = 16;
  config.entropy_coef = 0.05f;
  config.value_clip_range = 0.1f;
  config.log_std_init = -0.5f;
  Ppo ppo(3, 2, config, 21);
  common::Rng rng(22);
  PpoRollout rollout = random_rollout(ppo, 4, 4, rng);
  std::vector<std::int32_t> rows(16);
  std::iota(rows.begin(), rows.end(), 0);
  // Move the policy off the rollout's so that the ratios and values differ.
  for (int k = 0; k < 3; ++k) {
    ppo.compute_gradients(rollout, rows);
    ppo.policy_parameters() -= 0.5f * ppo.policy_gradient();
    ppo.value_parameters() -= 0.5f * ppo.value_gradient();
  }
  const PpoLoss loss = ppo.compute_gradients(rollout, rows);
  EXPECT_GT(loss.clipped, 0);
  EXPECT_LT(loss.clipped, 16);
  const Eigen::VectorXf grad_policy = ppo.policy_gradient();
  const Eigen::VectorXf grad_value = ppo.value_gradient();

  const common::Mlp& net = ppo.policy().network();
  const int last = net.num_layers() - 1;
  const auto log_std_weight = [&](Eigen::Index p) {
    const Eigen::Index off = p - net.weight_offset(last);
    return off >= 0 && off < 8 * 4 && off % 4 >= 2;
  };
  int checked = 0, mismatched = 0;
  auto check = [&](Eigen::VectorXf& params, const Eigen::VectorXf& grad, Eigen::Index p) {
    const float saved = params[p];
    const float h = 2e-3f;
    params[p] = saved + h;
    const double up = objective(ppo, rollout, rows);
    params[p] = saved - h;
    const double down = objective(ppo, rollout, rows);
    params[p] = saved;
    const double fd = (up - down) / (2.0 * h);
    ++checked;
    // A kink of the clip or the max inside [p-h, p+h] breaks the difference:
    // allow one, except on the log_std biases (entropy and d logN/d log_std).
    if (std::abs(fd - grad[p]) > 3e-3 + 0.03 * std::abs(fd)) {
      ++mismatched;
      const Eigen::Index log_std_bias = net.weight_offset(last) + 8 * 4 + 2;
      EXPECT_FALSE(&params == &ppo.policy_parameters() && p >= log_std_bias)
          << "log_std bias " << p - log_std_bias;
      std::printf("param %ld: analytic %.6f, fd %.6f\n", static_cast<long>(p), grad[p], fd);
    }
  };
  for (Eigen::Index p = 0; p < ppo.policy_parameters().size(); ++p) {
    if (log_std_weight(p)) {
      EXPECT_EQ(grad_policy[p], 0.0f) << "log_std weights must stay untrained";
      continue;
    }
    check(ppo.policy_parameters(), grad_policy, p);
  }
  for (Eigen::Index p = 0; p < ppo.value_parameters().size(); ++p) {
    check(ppo.value_parameters(), grad_value, p);
  }
  EXPECT_EQ(checked, (3 * 8 + 8) + (8 * 4 + 4) - 8 * 2 + (3 * 8 + 8) + (8 + 1));
  EXPECT_LE(mismatched, 1) << "of " << checked;
  // The log_std biases carry the entropy bonus: d(-c H)/d log_std_j = -c.
  EXPECT_NE(grad_policy[net.weight_offset(last) + 8 * 4 + 2], 0.0f);
}

TEST(PpoTest, LogStdIsStateIndependentAndPolicyFileLoads) {
  PpoConfig config;
  config.hidden_sizes = {16, 16};
  config.value_hidden_sizes = {16};
  config.minibatch_size = 32;
  config.log_std_init = -0.7f;
  config.obs_spec_hash = 0xABCDu;
  Ppo ppo(5, 2, config, 3);
  EXPECT_NEAR(ppo.log_std()[0], -0.7f, 1e-7f);
  common::Rng rng(4);
  PpoRollout rollout = random_rollout(ppo, 8, 8, rng);
  ppo.update(rollout);
  EXPECT_GT(ppo.gradient_steps(), 0);
  // The head's log_std half is the same for every observation.
  common::PolicyWorkspace ws;
  ppo.policy().network().forward(rollout.obs, ws.mlp);
  const RowMatrix& head = ws.mlp.output();
  for (Eigen::Index i = 1; i < head.rows(); ++i) {
    EXPECT_FLOAT_EQ(head(i, 2), head(0, 2));
    EXPECT_FLOAT_EQ(head(i, 3), head(0, 3));
  }
  EXPECT_NE(ppo.log_std()[0], -0.7f);  // but it was trained

  const std::string path = temp_path("policy.bin");
  ppo.policy().save(path);
  const common::GaussianPolicy loaded = common::GaussianPolicy::load(path, 0xABCDu);
  RowMatrix a, b;
  ppo.policy().act_deterministic(rollout.obs, a);
  loaded.act_deterministic(rollout.obs, b);
  EXPECT_EQ(a, b);
  EXPECT_THROW(common::GaussianPolicy::load(path, 0x1234u), common::ConfigError);
  std::remove(path.c_str());
}

TEST(PpoTest, CheckpointRoundTripAndRefusal) {
  PpoConfig config;
  config.hidden_sizes = {16};
  config.value_hidden_sizes = {16};
  config.minibatch_size = 32;
  Ppo ppo(4, 2, config, 5);
  common::Rng rng(6);
  PpoRollout rollout = random_rollout(ppo, 8, 8, rng);
  ppo.update(rollout);
  PpoRollout r1 = random_rollout(ppo, 8, 8, rng);  // (draws from ppo's RNG)
  PpoRollout r2 = r1;
  const std::string path = temp_path("checkpoint.bin");
  ppo.save_checkpoint(path);
  Ppo restored(4, 2, config, 99);
  restored.load_checkpoint(path);
  EXPECT_EQ(restored.policy_parameters(), ppo.policy_parameters());
  EXPECT_EQ(restored.value_parameters(), ppo.value_parameters());
  EXPECT_EQ(restored.gradient_steps(), ppo.gradient_steps());
  // Same RNG and optimiser state: the next update is identical.
  ppo.update(r1);
  restored.update(r2);
  EXPECT_EQ(restored.policy_parameters(), ppo.policy_parameters());

  PpoConfig other = config;
  other.value_hidden_sizes = {32};
  Ppo mismatched(4, 2, other, 5);
  expect_config_error([&] { mismatched.load_checkpoint(path); }, "value_hidden_sizes");
  std::remove(path.c_str());
}

// A PPO checkpoint of another observation layout (same sizes, another
// obs-spec hash) is refused naming the file and the field; the learner is unchanged.
TEST(PpoTest, CheckpointWithAnotherObservationSpecIsRefused) {
  PpoConfig config;
  config.hidden_sizes = {16};
  config.value_hidden_sizes = {16};
  config.minibatch_size = 32;
  config.obs_spec_hash = 0x5EC0001u;
  const std::string path = temp_path("checkpoint_other_spec.bin");
  Ppo(4, 2, config, 5).save_checkpoint(path);
  PpoConfig other_spec = config;
  other_spec.obs_spec_hash = 0x5EC0002u;
  Ppo learner(4, 2, other_spec, 6);
  const Eigen::VectorXf before = learner.policy_parameters();
  expect_config_error([&] { learner.load_checkpoint(path); }, path);
  expect_config_error([&] { learner.load_checkpoint(path); }, "obs_spec_hash");
  EXPECT_EQ(learner.policy_parameters(), before);
  EXPECT_NO_THROW(Ppo(4, 2, config, 7).load_checkpoint(path));
  std::remove(path.c_str());
}

TEST(PpoTest, UpdateAllocatesNothingAfterTheFirst) {
  PpoConfig config;
  config.hidden_sizes = {32, 32};
  config.value_hidden_sizes = {32, 32};
  config.minibatch_size = 64;
  config.epochs = 2;
  Ppo ppo(6, 2, config, 7);
  common::Rng rng(8);
  PpoRollout rollout = random_rollout(ppo, 16, 8, rng);
  ppo.update(rollout);
  long allocations = 0;
  {
    testing::AllocationCounter counter;
    ppo.update(rollout);
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0);
}

TEST(PpoConfigTest, ErrorsNameTheField) {
  EXPECT_NO_THROW(PpoConfig{}.validate());
  PpoConfig config;
  config.clip_range = 1.5f;
  expect_config_error([&] { config.validate(); }, "ppo.clip_range");
  config = PpoConfig{};
  config.minibatch_size = 1;
  expect_config_error([&] { config.validate(); }, "ppo.minibatch_size");
  config = PpoConfig{};
  config.value_hidden_sizes = {64, 0};
  expect_config_error([&] { config.validate(); }, "ppo.value_hidden_sizes[1]");
  config = PpoConfig{};
  config.gae_lambda = std::nanf("");
  expect_config_error([&] { config.validate(); }, "ppo.gae_lambda");
  config = PpoConfig{};
  config.max_grad_norm = 0.0f;
  expect_config_error([&] { Ppo(4, 2, config, 1); }, "ppo.max_grad_norm");

  auto write = [](const std::string& name, const std::string& text) {
    const std::string path = temp_path(name);
    std::ofstream(path) << text;
    return path;
  };
  const std::string base = "scenario: deploy/configs/scenario_5.yaml\n";
  const std::string good = write("good.yaml", "algorithm: ppo\n" + base + "ppo:\n  epochs: 4\n");
  const PpoTrainerConfig loaded = load_ppo_trainer_config(good);
  EXPECT_EQ(loaded.ppo.epochs, 4);
  EXPECT_EQ(loaded.scenario.agents.num_agents, 5);
  EXPECT_TRUE(config_file_selects_ppo(good));
  EXPECT_FALSE(config_file_selects_ppo("deploy/configs/reference_5.yaml"));
  const std::string typo = write("typo.yaml", base + "ppo:\n  clip_rang: 0.1\n");
  expect_config_error([&] { load_ppo_trainer_config(typo); }, "clip_rang");
  const std::string bad = write("bad.yaml", base + "ppo:\n  clip_range: -0.1\n");
  expect_config_error([&] { load_ppo_trainer_config(bad); }, "ppo.clip_range = -0.1");
  const std::string sac = write("sac.yaml", "algorithm: sac\n" + base);
  expect_config_error([&] { load_ppo_trainer_config(sac); }, "algorithm = 'sac'");
  const std::string steps = write("steps.yaml", base + "n_steps: 2\nnum_arenas: 1\n");
  expect_config_error([&] { load_ppo_trainer_config(steps); }, "trainer.n_steps = 2");
  const std::string type = write("type.yaml", base + "env_steps: lots\n");
  expect_config_error([&] { load_ppo_trainer_config(type); }, "env_steps = 'lots'");
  for (const char* name : {"good.yaml", "typo.yaml", "bad.yaml", "sac.yaml", "steps.yaml", "type.yaml"}) {
    std::remove(temp_path(name).c_str());
  }
}

using test_support::PointTask;

TEST(PpoTest, LearnsToyPointReachingTask) {
  PpoConfig config;
  config.hidden_sizes = {64, 64};
  config.value_hidden_sizes = {64, 64};
  config.gamma = 0.9f;
  config.learning_rate = 1e-3f;
  config.minibatch_size = 256;
  config.epochs = 10;
  Ppo ppo(2, 1, config, 7);
  const double before = PointTask::evaluate(ppo.policy());

  constexpr int kEnvs = 32, kSteps = 32, kRollouts = 40, kEpisodeLength = 16;
  common::Rng rng(8);
  std::uniform_real_distribution<float> uniform(-1.0f, 1.0f);
  std::vector<float> x(kEnvs), g(kEnvs);
  std::vector<int> t_env(kEnvs);
  for (int e = 0; e < kEnvs; ++e) {
    x[static_cast<std::size_t>(e)] = uniform(rng);
    g[static_cast<std::size_t>(e)] = 0.8f * uniform(rng);
    t_env[static_cast<std::size_t>(e)] = e % kEpisodeLength;  // staggered episode ends
  }
  PpoRollout rollout(kSteps, kEnvs, 2, 1);
  RowMatrix obs(kEnvs, 2), next_obs(kEnvs, 2), pre_tanh, action;
  Eigen::VectorXf next_value(kEnvs);
  PpoStats stats;
  for (int k = 0; k < kRollouts; ++k) {
    rollout.clear();
    for (int t = 0; t < kSteps; ++t) {
      for (int e = 0; e < kEnvs; ++e) obs.row(e) << x[static_cast<std::size_t>(e)], g[static_cast<std::size_t>(e)];
      const Eigen::Index first = rollout.row(t, 0);
      rollout.obs.middleRows(first, kEnvs) = obs;
      ppo.act(obs, pre_tanh, action, rollout.log_prob.segment(first, kEnvs),
              rollout.value.segment(first, kEnvs));
      rollout.pre_tanh.middleRows(first, kEnvs) = pre_tanh;
      for (int e = 0; e < kEnvs; ++e) {
        const auto u = static_cast<std::size_t>(e);
        const auto row = static_cast<std::size_t>(first + e);
        const float nx = PointTask::move(x[u], action(e, 0));
        rollout.reward[static_cast<Eigen::Index>(row)] = std::abs(x[u] - g[u]) - std::abs(nx - g[u]);
        rollout.valid[row] = 1;
        rollout.terminal[row] = 0;
        rollout.truncated[row] = ++t_env[u] == kEpisodeLength ? 1 : 0;
        next_obs.row(e) << nx, g[u];
        x[u] = nx;
      }
      ppo.values(next_obs, next_value);
      rollout.bootstrap_value.segment(first, kEnvs) = next_value;
      for (int e = 0; e < kEnvs; ++e) {
        const auto u = static_cast<std::size_t>(e);
        if (t_env[u] < kEpisodeLength) continue;
        t_env[u] = 0;
        x[u] = uniform(rng);
        g[u] = 0.8f * uniform(rng);
      }
      rollout.steps_filled = t + 1;
    }
    stats = ppo.update(rollout);
    ASSERT_TRUE(std::isfinite(stats.policy_loss) && std::isfinite(stats.value_loss)) << k;
  }
  const double after = PointTask::evaluate(ppo.policy());
  std::printf("toy point task: mean final distance %.4f before, %.4f after %d rollouts "
              "(%ld gradient steps, std %.3f, explained variance %.2f)\n",
              before, after, kRollouts, static_cast<long>(ppo.gradient_steps()), stats.std,
              stats.explained_variance);
  EXPECT_EQ(ppo.gradient_steps(), kRollouts * config.epochs * (kSteps * kEnvs / 256));
  EXPECT_LT(after, 0.08);
  EXPECT_LT(after, 0.25 * before);
}

}  // namespace
}  // namespace mact::learner
