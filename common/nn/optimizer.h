#pragma once
/// Adam and Polyak averaging on flat parameter vectors (Mlp::parameters()).
/// The optimiser's hyper-parameters (AdamConfig) and its state (AdamState) are
/// separate structs; adam_step is a pure update of (state, parameters).

#include <cstdint>
#include <string>

#include <Eigen/Core>

namespace mact::common {

/// Adam hyper-parameters (Kingma & Ba 2015), PyTorch defaults except the
/// learning rate, which is SAC's 3e-4.
struct AdamConfig {
  float learning_rate = 3e-4f;  ///< step size, > 0
  float beta1 = 0.9f;           ///< first-moment decay, in [0, 1)
  float beta2 = 0.999f;         ///< second-moment decay, in [0, 1)
  float epsilon = 1e-8f;        ///< denominator guard, > 0
  /// Throws ConfigError naming "<context>.<field>" for an invalid field.
  void validate(const std::string& context) const;
};

/// Adam moments for one parameter vector. Hot: 2 x n floats.
struct AdamState {
  Eigen::VectorXf m;      ///< first-moment estimate, size n
  Eigen::VectorXf v;      ///< second-moment estimate, size n
  std::int64_t step = 0;  ///< number of steps taken

  AdamState() = default;
  /// Zero moments for n parameters.
  explicit AdamState(Eigen::Index n) : m(Eigen::VectorXf::Zero(n)), v(Eigen::VectorXf::Zero(n)) {}
};

/// One Adam step, as torch.optim.Adam (no weight decay, no amsgrad):
///   m = b1 m + (1-b1) g;  v = b2 v + (1-b2) g^2;  t += 1
///   p -= lr / (1-b1^t) * m / (sqrt(v) / sqrt(1-b2^t) + eps)
/// params, grad, state.m and state.v must have the same size. No allocation.
void adam_step(const AdamConfig& config, AdamState& state, Eigen::Ref<Eigen::VectorXf> params,
               const Eigen::Ref<const Eigen::VectorXf>& grad);

/// Polyak averaging: target = (1 - tau) target + tau source. tau in [0, 1];
/// same sizes.
void polyak_update(const Eigen::Ref<const Eigen::VectorXf>& source,
                   Eigen::Ref<Eigen::VectorXf> target, float tau);

}  // namespace mact::common
