#pragma once
// Toy task shared by the SAC and PPO tests: a point x on [-1, 1] must reach a
// goal g; obs = (x, g), action a in [-1, 1] moves it by 0.25 a; reward =
// progress |x - g| - |x' - g|. Episodes of 16 steps end by truncation
// (terminal 0, bootstrap).

#include <algorithm>
#include <cmath>
#include <random>

#include "common/nn/gaussian_policy.h"
#include "common/util/rng.h"

namespace mact::learner::test_support {

struct PointTask {
  static constexpr float kStep = 0.25f;
  static float move(float x, float a) { return std::clamp(x + kStep * a, -1.0f, 1.0f); }

  // Mean final distance of the deterministic policy over fixed starts.
  static double evaluate(const common::GaussianPolicy& policy) {
    common::Rng rng(12345);
    std::uniform_real_distribution<float> uniform(-1.0f, 1.0f);
    double total = 0.0;
    constexpr int kEpisodes = 64;
    common::RowMatrix obs(kEpisodes, 2), action;
    for (int e = 0; e < kEpisodes; ++e) {
      obs(e, 0) = uniform(rng);
      obs(e, 1) = 0.8f * uniform(rng);
    }
    for (int t = 0; t < 12; ++t) {
      policy.act_deterministic(obs, action);
      for (int e = 0; e < kEpisodes; ++e) obs(e, 0) = move(obs(e, 0), action(e, 0));
    }
    for (int e = 0; e < kEpisodes; ++e) total += std::abs(obs(e, 0) - obs(e, 1));
    return total / kEpisodes;
  }
};

}  // namespace mact::learner::test_support
