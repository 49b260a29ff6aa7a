#pragma once
/// The discriminator of continuous transitions (Lin et al. 2021; DESIGN.md
/// "Learning"): an MLP f_phi(s, a) -> (s', r, d) fitted by MSE to REAL
/// transitions, and the energy of a mixed sample
///
///   x' = eps * x_t + (1 - eps) * x_{t+1},   x = (s, a)
///   energy(x') = mean_j ( f(x')_j - (eps * f(x_t)_j + (1 - eps) * f(x_{t+1})_j) )^2
///
/// (mean over output dims, as the reference code's `.pow(2).mean(-1)`). The
/// energy is 0 where the dynamics are linear between the two transitions and
/// grows with their curvature, so E[energy] over eps ~ Beta(beta, beta)
/// measures how far mixup leaves the manifold of real transitions.
///
/// Targets: next_obs (obs_dim), reward, and terminal when predict_terminal
/// (the reference predicts (s', r) only). With normalize_targets each target
/// dim is standardised by running mean / std of the real targets seen in
/// training (std floored at kMinTargetStd), the network predicts the
/// standardised values, and energies are in those units (so the tolerance M
/// means "fraction of the target variance"). Off by default, as in the
/// reference (raw units).
///
/// Not thread-safe: forward/backward use workspaces owned by the model.

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/nn/matrix.h"
#include "common/nn/mlp.h"
#include "common/nn/optimizer.h"
#include "common/replay/transition_batch.h"
#include "common/util/rng.h"

namespace mact::common {

using common::RowMatrix;
using common::TransitionBatch;

/// Definition of an EnergyModel; validate() throws common::ConfigError naming
/// the field.
struct EnergyModelConfig {
  /// ReLU hidden layer widths; empty gives a linear model. Reference: 256 x 256;
  /// the shipped trainer configs set 128 x 128 (energy_model.hidden_sizes).
  std::vector<int> hidden_sizes{256, 256};
  float learning_rate = 3e-4f;  ///< Adam step size, > 0 (reference: critic lr)
  int batch_size = 256;         ///< real transitions per training step, > 0
  int train_steps_per_call = 1; ///< Adam steps per train() call, > 0
  bool predict_terminal = true; ///< add d to the outputs (s', r)
  bool normalize_targets = false;

  void validate() const;
};

class EnergyModel {
 public:
  /// Floor of the running target std used by normalize_targets.
  static constexpr double kMinTargetStd = 1e-2;

  /// obs_dim, act_dim > 0. Weights drawn from rng (PyTorch nn.Linear init).
  /// Throws common::ConfigError for an invalid config.
  EnergyModel(const EnergyModelConfig& config, int obs_dim, int act_dim, common::Rng& rng);

  int obs_dim() const { return obs_dim_; }
  int act_dim() const { return act_dim_; }
  /// obs_dim + 1, plus 1 with predict_terminal.
  int output_dim() const { return output_dim_; }
  const EnergyModelConfig& config() const { return config_; }

  /// One Adam step on the MSE between f(s, a) and (s', r[, d]) over `real`
  /// (mean over rows and output dims, in target units). Returns the loss
  /// before the step. real must have the model's dims and >= 1 row.
  float train_step(const common::TransitionBatch& real);

  /// config.train_steps_per_call steps, each on a fresh batch filled by
  /// sample_real(config.batch_size, batch), e.g.
  ///   model.train([&](int n, common::TransitionBatch& b) { buffer.sample(n, rng, b); });
  /// Returns the mean pre-step loss.
  template <typename SampleReal>
  float train(SampleReal&& sample_real) {
    double total = 0.0;
    for (int step = 0; step < config_.train_steps_per_call; ++step) {
      sample_real(config_.batch_size, train_batch_);
      total += train_step(train_batch_);
    }
    return static_cast<float>(total / config_.train_steps_per_call);
  }

  /// f(s, a) for a batch (rows x output_dim), in model units (standardised
  /// when normalize_targets). The reference stays valid until the next call
  /// on this model.
  const RowMatrix& predict(common::ConstRowMatrixRef obs, common::ConstRowMatrixRef action);

  /// Per-row energy of the mix of t (row k) and t1 (row k) with weight
  /// eps[k] in [0, 1] on t, into out (rows). The mixed input is formed here as
  /// eps * x_t + (1 - eps) * x_{t+1}, the same floats mix() produces.
  void energy(const common::TransitionBatch& t, const common::TransitionBatch& t1, const Eigen::VectorXf& eps,
              Eigen::VectorXf& out);
  /// Batch mean of energy().
  float mean_energy(const common::TransitionBatch& t, const common::TransitionBatch& t1,
                    const Eigen::VectorXf& eps);
  /// E[energy] for eps ~ Beta(beta, beta) drawn per row (beta > 0), the
  /// quantity BetaSolver constrains to <= M.
  float estimate_energy(const common::TransitionBatch& t, const common::TransitionBatch& t1, float beta,
                        common::Rng& rng);

  /// Running target statistics (normalize_targets); size output_dim.
  const Eigen::VectorXd& target_mean() const { return target_mean_; }
  Eigen::VectorXd target_std() const;

  common::Mlp& network() { return network_; }
  const common::Mlp& network() const { return network_; }
  common::AdamState& optimizer_state() { return adam_state_; }

 private:
  void check_batch(const common::TransitionBatch& batch, const char* what) const;
  void build_targets(const common::TransitionBatch& real);
  void update_target_stats();

  EnergyModelConfig config_;
  int obs_dim_;
  int act_dim_;
  int output_dim_;
  common::Mlp network_;
  common::AdamConfig adam_config_;
  common::AdamState adam_state_;

  // Running target statistics (Chan et al. batch merge), double for stability.
  Eigen::VectorXd target_mean_;
  Eigen::VectorXd target_m2_;
  std::int64_t target_count_ = 0;

  // Scratch, sized on first use per batch size (no allocation afterwards).
  common::MlpWorkspace workspace_;
  Eigen::VectorXf gradient_;
  RowMatrix targets_;
  RowMatrix grad_output_;
  RowMatrix f_t_;
  RowMatrix f_t1_;
  RowMatrix mixed_obs_;
  RowMatrix mixed_action_;
  Eigen::VectorXf energy_;
  Eigen::VectorXf eps_;
  common::TransitionBatch train_batch_;
};

}  // namespace mact::common
