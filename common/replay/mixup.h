#pragma once
/// Continuous-transition mixup (Lin et al. 2021; DESIGN.md "Learning"):
/// a consecutive pair (T_t, T_{t+1}) of one agent in one episode becomes
///   T = eps * T_t + (1 - eps) * T_{t+1},   eps ~ Beta(beta, beta),
/// applied with the same eps to all five fields (s, a, r, s', d).

#include <cmath>
#include <limits>
#include <optional>
#include <random>

#include <Eigen/Core>

#include "common/check.h"
#include "common/util/rng.h"
#include "common/replay/transition_batch.h"

namespace mact::common {

/// Definition of the mixup step; validate() throws common::ConfigError.
struct MixupConfig {
  /// false: plain SAC, every sample is T_t unchanged.
  bool enabled = true;
  /// Beta(beta, beta) shape at the start of training, in (0, 1]. The
  /// reference code starts at 1 (eps uniform on [0, 1]).
  float initial_beta = 1.0f;
  /// true: the discriminator's BetaSolver tunes beta; false: initial_beta
  /// stays fixed.
  bool adapt_beta = true;
  /// Not in the paper (off when absent): a pair whose two rewards differ by
  /// more than this is not mixed (eps = 1, the sample is T_t unchanged). A
  /// reward jump between consecutive steps (contact starts or ends, arrival)
  /// marks a step where the transition is not smooth, so their interpolation
  /// is not a transition the environment could produce. Finite and >= 0.
  std::optional<float> max_reward_gap;
  /// Not in the paper (off when absent): a pair is mixed only if every
  /// neighbour and obstacle slot of its observations holds the same object in
  /// both steps - no presence flag changes and no present slot's position
  /// moves more than this (in units of the perception range) - for s_t vs
  /// s_{t+1} and for s_{t+1} vs s_{t+2}. Otherwise eps = 1. Slots are sorted
  /// nearest first and absent slots are zeros, so mixing across a change of
  /// occupant puts a phantom object between two real ones (or at half the
  /// distance of one entering the range). One step moves a slot by at most
  /// ~0.2 range units (a turn at full rate), so 0.25 catches swaps of objects
  /// further apart than 0.1 m. Finite and > 0.
  std::optional<float> max_slot_jump;

  void validate() const;
  /// max_reward_gap, or +infinity when absent (every pair is mixed).
  float reward_gap_limit() const {
    return max_reward_gap.value_or(std::numeric_limits<float>::infinity());
  }
  /// The beta to pass to mix(): current_beta when enabled, else 0 (plain SAC).
  float mix_beta(float current_beta) const { return enabled ? current_beta : 0.0f; }
};

/// eps ~ Beta(beta, beta) drawn as X / (X + Y), X, Y ~ Gamma(beta, 1).
/// Holds the Gamma distribution so a batch reuses it. beta must be finite
/// and > 0 (checked). For very small beta both Gamma draws can underflow to
/// 0; then eps is 0 or 1 with probability 1/2 each (the beta -> 0 limit).
/// Header-only so the discriminator can draw eps without linking the learner.
class SymmetricBetaSampler {
 public:
  explicit SymmetricBetaSampler(float beta) : beta_(beta), gamma_(beta, 1.0) {
    MACT_CHECK(std::isfinite(beta) && beta > 0.0f) << "beta = " << beta;
  }
  /// A draw in [0, 1].
  float operator()(common::Rng& rng) {
    const double x = gamma_(rng);
    const double y = gamma_(rng);
    const double sum = x + y;
    if (!(sum > 0.0) || !std::isfinite(sum)) return (rng() & 1U) != 0 ? 1.0f : 0.0f;
    return static_cast<float>(x / sum);
  }
  float beta() const { return beta_; }

 private:
  float beta_;
  std::gamma_distribution<double> gamma_;
};

/// Which pairs mix() leaves unmixed (eps = 1, the sample is T_t exactly).
/// The defaults mix every pair.
struct MixGuard {
  /// |r_t - r_{t+1}| above this: not mixed.
  float max_reward_gap = std::numeric_limits<float>::infinity();
  /// Empty, or one limit per observation feature: a row is not mixed if any
  /// |s_{t+1}[j] - s_t[j]| or |s_{t+2}[j] - s_{t+1}[j]| exceeds limit j
  /// (compares obs and next_obs of t and t1). +infinity: feature not checked.
  Eigen::VectorXf max_obs_jump;
};

/// out = eps * t + (1 - eps) * t1 row by row, with one eps ~ Beta(beta, beta)
/// per row shared by obs, action, reward, next_obs and terminal. t and t1
/// must have the same rows and dims (checked). beta <= 0 means no mixup: out
/// is a bit-identical copy of t, eps is 1 and rng is not used. A row the
/// guard rejects is T_t exactly with eps 1; its eps is still drawn, so the
/// rng stream and the other rows do not depend on the guard. eps_out, when
/// given, receives the per-row eps (batch); unmixed_out the number of rows
/// the guard rejected. out must not alias t or t1.
void mix(const TransitionBatch& t, const TransitionBatch& t1, float beta, common::Rng& rng,
         TransitionBatch& out, Eigen::VectorXf* eps_out = nullptr, const MixGuard& guard = {},
         int* unmixed_out = nullptr);

}  // namespace mact::common
