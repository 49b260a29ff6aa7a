#include "common/energy/energy_model.h"

#include <cmath>

#include "common/check.h"
#include "common/replay/mixup.h"
#include "common/util/config_error.h"

namespace mact::common {

void EnergyModelConfig::validate() const {
  const std::string context = "energy_model";
  for (std::size_t i = 0; i < hidden_sizes.size(); ++i) {
    common::require_positive(context, "hidden_sizes[" + std::to_string(i) + "]",
                             hidden_sizes[i]);
  }
  common::require_positive(context, "learning_rate", learning_rate);
  common::require_positive(context, "batch_size", batch_size);
  common::require_positive(context, "train_steps_per_call", train_steps_per_call);
}

namespace {

std::vector<int> layer_sizes(const EnergyModelConfig& config, int input_dim, int output_dim) {
  std::vector<int> sizes;
  sizes.push_back(input_dim);
  sizes.insert(sizes.end(), config.hidden_sizes.begin(), config.hidden_sizes.end());
  sizes.push_back(output_dim);
  return sizes;
}

}  // namespace

EnergyModel::EnergyModel(const EnergyModelConfig& config, int obs_dim, int act_dim,
                         common::Rng& rng)
    : config_(config), obs_dim_(obs_dim), act_dim_(act_dim) {
  config_.validate();
  common::require_positive("energy_model", "obs_dim", obs_dim);
  common::require_positive("energy_model", "act_dim", act_dim);
  output_dim_ = obs_dim + 1 + (config_.predict_terminal ? 1 : 0);
  network_ = common::Mlp(layer_sizes(config_, obs_dim + act_dim, output_dim_), rng);
  adam_config_.learning_rate = config_.learning_rate;
  adam_config_.validate("energy_model");
  adam_state_ = common::AdamState(network_.num_parameters());
  target_mean_ = Eigen::VectorXd::Zero(output_dim_);
  target_m2_ = Eigen::VectorXd::Zero(output_dim_);
}

void EnergyModel::check_batch(const common::TransitionBatch& batch, const char* what) const {
  MACT_CHECK(batch.size() > 0 && batch.obs.cols() == obs_dim_ &&
             batch.action.cols() == act_dim_ && batch.next_obs.cols() == obs_dim_ &&
             batch.action.rows() == batch.obs.rows() && batch.next_obs.rows() == batch.obs.rows() &&
             batch.reward.size() == batch.obs.rows() && batch.terminal.size() == batch.obs.rows())
      << what << ": batch " << batch.obs.rows() << " x " << batch.obs.cols() << " / "
      << batch.action.cols() << " does not fit obs_dim " << obs_dim_ << ", act_dim " << act_dim_;
}

Eigen::VectorXd EnergyModel::target_std() const {
  Eigen::VectorXd std_dev = Eigen::VectorXd::Constant(output_dim_, 1.0);
  if (target_count_ > 1) {
    std_dev = (target_m2_ / static_cast<double>(target_count_)).cwiseSqrt();
  }
  return std_dev.cwiseMax(kMinTargetStd);
}

void EnergyModel::update_target_stats() {
  // Chan et al. parallel merge of (count, mean, M2) with the batch's moments.
  const auto n = static_cast<double>(targets_.rows());
  const Eigen::VectorXd batch_mean = targets_.cast<double>().colwise().mean().transpose();
  const Eigen::VectorXd batch_m2 =
      (targets_.cast<double>().rowwise() - batch_mean.transpose()).colwise().squaredNorm().transpose();
  const auto count = static_cast<double>(target_count_);
  const double total = count + n;
  const Eigen::VectorXd delta = batch_mean - target_mean_;
  target_mean_ += delta * (n / total);
  target_m2_ += batch_m2 + delta.cwiseProduct(delta) * (count * n / total);
  target_count_ += targets_.rows();
}

void EnergyModel::build_targets(const common::TransitionBatch& real) {
  const int n = real.size();
  targets_.resize(n, output_dim_);
  targets_.leftCols(obs_dim_) = real.next_obs;
  targets_.col(obs_dim_) = real.reward;
  if (config_.predict_terminal) targets_.col(obs_dim_ + 1) = real.terminal;
  if (config_.normalize_targets) {
    update_target_stats();
    const Eigen::RowVectorXf mean = target_mean_.cast<float>().transpose();
    const Eigen::RowVectorXf inv_std = target_std().cwiseInverse().cast<float>().transpose();
    targets_ = (targets_.rowwise() - mean).array().rowwise() * inv_std.array();
  }
}

float EnergyModel::train_step(const common::TransitionBatch& real) {
  check_batch(real, "EnergyModel::train_step");
  build_targets(real);
  network_.forward(real.obs, real.action, workspace_);
  grad_output_ = workspace_.output() - targets_;
  const double count = static_cast<double>(grad_output_.size());
  const auto loss = static_cast<float>(grad_output_.cast<double>().squaredNorm() / count);
  grad_output_ *= static_cast<float>(2.0 / count);  // d mean((y - t)^2) / dy
  network_.backward(real.obs, real.action, grad_output_, workspace_, &gradient_, nullptr,
                    nullptr);
  common::adam_step(adam_config_, adam_state_, network_.parameters(), gradient_);
  return loss;
}

const RowMatrix& EnergyModel::predict(common::ConstRowMatrixRef obs,
                                      common::ConstRowMatrixRef action) {
  MACT_CHECK(obs.cols() == obs_dim_ && action.cols() == act_dim_ && obs.rows() == action.rows() &&
             obs.rows() > 0)
      << "EnergyModel::predict: " << obs.rows() << " x " << obs.cols() << " / " << action.rows()
      << " x " << action.cols();
  network_.forward(obs, action, workspace_);
  return workspace_.output();
}

void EnergyModel::energy(const common::TransitionBatch& t, const common::TransitionBatch& t1,
                         const Eigen::VectorXf& eps, Eigen::VectorXf& out) {
  check_batch(t, "EnergyModel::energy (t)");
  check_batch(t1, "EnergyModel::energy (t1)");
  const int n = t.size();
  MACT_CHECK(t1.size() == n && eps.size() == n)
      << "EnergyModel::energy: rows " << n << ", " << t1.size() << ", eps " << eps.size();

  mixed_obs_.resize(n, obs_dim_);
  mixed_action_.resize(n, act_dim_);
  for (int k = 0; k < n; ++k) {
    // The same expression as common::mix(), so x' is bit-identical to the
    // mixed batch SAC trains on.
    const float e = eps[k];
    const float rest = 1.0f - e;
    mixed_obs_.row(k) = e * t.obs.row(k) + rest * t1.obs.row(k);
    mixed_action_.row(k) = e * t.action.row(k) + rest * t1.action.row(k);
  }
  f_t_ = predict(t.obs, t.action);
  f_t1_ = predict(t1.obs, t1.action);
  const RowMatrix& f_mix = predict(mixed_obs_, mixed_action_);

  out.resize(n);
  for (int k = 0; k < n; ++k) {
    const float e = eps[k];
    out[k] = (f_mix.row(k) - (e * f_t_.row(k) + (1.0f - e) * f_t1_.row(k))).squaredNorm() /
             static_cast<float>(output_dim_);
  }
}

float EnergyModel::mean_energy(const common::TransitionBatch& t, const common::TransitionBatch& t1,
                               const Eigen::VectorXf& eps) {
  energy(t, t1, eps, energy_);
  return energy_.mean();
}

float EnergyModel::estimate_energy(const common::TransitionBatch& t, const common::TransitionBatch& t1,
                                   float beta, common::Rng& rng) {
  common::SymmetricBetaSampler sample_eps(beta);
  eps_.resize(t.size());
  for (Eigen::Index k = 0; k < eps_.size(); ++k) eps_[k] = sample_eps(rng);
  return mean_energy(t, t1, eps_);
}

}  // namespace mact::common
