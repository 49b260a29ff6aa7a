#pragma once
/// The SAC actor: a tanh-squashed diagonal Gaussian policy.
///
///   head = Mlp(obs) = [mean | log_std]      (batch x 2*act_dim)
///   log_std clamped to [kLogStdMin, kLogStdMax] (as SB3 and the reference code)
///   u = mean + exp(log_std) * n, n ~ N(0, I);   action = tanh(u) in (-1, 1)
///   log pi(a|s) = sum_j [ log N(u_j; mean_j, std_j) - log(1 - tanh(u_j)^2) ]
///
/// Used as is by actors and the gateway (inference), and trained by
/// learner/sac. The obs-spec hash ties a policy to the observation layout it was
/// trained on: loading with another hash is refused.

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "common/nn/matrix.h"
#include "common/nn/mlp.h"
#include "common/nn/serialization.h"
#include "common/util/rng.h"

namespace mact::common {

/// Scratch for GaussianPolicy inference; reuse it and nothing is allocated
/// after the first call with a given batch size.
struct PolicyWorkspace {
  MlpWorkspace mlp;
};

class GaussianPolicy {
 public:
  static constexpr float kLogStdMin = -20.0f;
  static constexpr float kLogStdMax = 2.0f;

  GaussianPolicy() = default;
  /// A freshly initialised policy: Mlp {obs_dim, hidden..., 2*act_dim}.
  /// obs_dim, act_dim and every hidden size >= 1.
  GaussianPolicy(int obs_dim, int act_dim, const std::vector<int>& hidden_sizes,
                 std::uint64_t obs_spec_hash, Rng& rng);
  /// Wraps an existing network (e.g. received parameters); its output size
  /// must be even (mean and log_std halves).
  GaussianPolicy(Mlp network, std::uint64_t obs_spec_hash);

  int obs_dim() const { return network_.input_dim(); }
  int act_dim() const { return network_.output_dim() / 2; }
  std::uint64_t obs_spec_hash() const { return obs_spec_hash_; }
  const Mlp& network() const { return network_; }
  /// Mutable access for training and for installing published parameters.
  Mlp& network() { return network_; }

  /// actions = tanh(mean(obs)); obs: batch x obs_dim (batch >= 1), out_actions
  /// resized to batch x act_dim, entries in (-1, 1).
  void act_deterministic(ConstRowMatrixRef obs, RowMatrix& out_actions, PolicyWorkspace& ws) const;
  /// actions = tanh(mean + std * n), n ~ N(0, I) drawn from rng (row by row).
  void act_sample(ConstRowMatrixRef obs, Rng& rng, RowMatrix& out_actions,
                  PolicyWorkspace& ws) const;
  /// As above with an internal workspace: NOT thread-safe on one policy object.
  void act_deterministic(ConstRowMatrixRef obs, RowMatrix& out_actions) const;
  void act_sample(ConstRowMatrixRef obs, Rng& rng, RowMatrix& out_actions) const;

  /// Saves as an Mlp record with role kGaussianPolicy and obs_spec_hash()
  /// (common/nn/serialization.h), atomically.
  void save(const std::string& path) const;
  /// Loads a file written by save(); throws ConfigError naming the file when
  /// it is not a policy file, its obs-spec hash differs from
  /// expected_obs_spec_hash, or it is corrupt.
  static GaussianPolicy load(const std::string& path, std::uint64_t expected_obs_spec_hash);

  void write(BinaryWriter& writer) const;
  static GaussianPolicy read(BinaryReader& reader, std::uint64_t expected_obs_spec_hash,
                             std::span<const int> expected_layer_sizes = {});

 private:
  Mlp network_;
  std::uint64_t obs_spec_hash_ = 0;
  mutable PolicyWorkspace scratch_;
};

/// log 2 and 0.5 log(2 pi), for the log-densities below and their batched twins.
inline constexpr float kLog2 = 0.69314718055994531f;
inline constexpr float kHalfLog2Pi = 0.91893853320467274f;

/// softplus(x) = log(1 + e^x), without overflow.
inline float softplus(float x) { return std::fmax(x, 0.0f) + std::log1p(std::exp(-std::fabs(x))); }

/// log(1 - tanh(u)^2) in the numerically stable form 2 (log 2 - u - softplus(-2u)).
inline float log1m_tanh_squared(float u) {
  return 2.0f * (kLog2 - u - softplus(-2.0f * u));
}

/// One dimension of log pi: the log-density, at a = tanh(u), of the tanh of
/// N(mean, exp(log_std)^2). u is the pre-squash value (any real).
inline float squashed_gaussian_log_prob(float u, float mean, float log_std) {
  const float z = (u - mean) * std::exp(-log_std);
  return -0.5f * z * z - log_std - kHalfLog2Pi - log1m_tanh_squared(u);
}

}  // namespace mact::common
