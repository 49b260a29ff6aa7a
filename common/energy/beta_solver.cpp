#include "common/energy/beta_solver.h"

#include <algorithm>
#include <cmath>

#include "common/check.h"
#include "common/util/config_error.h"

namespace mact::common {

void BetaSolverConfig::validate() const {
  const std::string context = "beta_solver";
  common::require_positive(context, "tolerance", tolerance);
  common::require(std::isfinite(beta_min) && beta_min > 0.0f && beta_min <= 1.0f, context,
                  "beta_min", beta_min, "finite and in (0, 1]");
  common::require_in_range(context, "initial_beta", initial_beta, beta_min, 1.0);
  common::require_positive(context, "learning_rate", learning_rate);
  common::require_positive(context, "max_log_step", max_log_step);
  common::require(std::isfinite(relative_tolerance) && relative_tolerance >= 0.0f && relative_tolerance < 1.0f,
                  context, "relative_tolerance", relative_tolerance, "in [0, 1) (0 = off)");
  common::require_positive(context, "relative_learning_rate", relative_learning_rate);
}

BetaSolver::BetaSolver(const BetaSolverConfig& config) : config_(config) {
  config_.validate();
  log_beta_min_ = std::log(config_.beta_min);
  set_beta(config_.initial_beta);
  if (!config_.relative()) effective_tolerance_ = config_.tolerance;
}

void BetaSolver::set_beta(float beta) {
  MACT_CHECK(std::isfinite(beta)) << "beta = " << beta;
  log_beta_ = std::clamp(std::log(std::max(beta, config_.beta_min)), log_beta_min_, 0.0f);
  beta_ = std::clamp(std::exp(log_beta_), config_.beta_min, 1.0f);
}

float BetaSolver::update(float measured_energy, float reference_energy) {
  if (!config_.relative()) return update(measured_energy);
  if (!std::isfinite(measured_energy) || measured_energy < 0.0f || !std::isfinite(reference_energy) ||
      reference_energy <= 0.0f) {
    ++rejected_;
    return beta_;
  }
  effective_tolerance_ = config_.relative_tolerance * reference_energy;
  const float violation = (measured_energy - effective_tolerance_) / effective_tolerance_;
  const float step =
      std::clamp(config_.relative_learning_rate * violation, -config_.max_log_step, config_.max_log_step);
  log_beta_ = std::clamp(log_beta_ - step, log_beta_min_, 0.0f);
  beta_ = std::clamp(std::exp(log_beta_), config_.beta_min, 1.0f);
  ++updates_;
  return beta_;
}

float BetaSolver::update(float measured_energy) {
  MACT_CHECK(!config_.relative()) << "relative tolerance: update needs the reference energy";
  if (!std::isfinite(measured_energy) || measured_energy < 0.0f) {
    ++rejected_;
    return beta_;
  }
  // d/d(log beta) of log(beta) * (E - M) is (E - M).
  const float step = std::clamp(config_.learning_rate * (measured_energy - config_.tolerance),
                                -config_.max_log_step, config_.max_log_step);
  log_beta_ = std::clamp(log_beta_ - step, log_beta_min_, 0.0f);
  beta_ = std::clamp(std::exp(log_beta_), config_.beta_min, 1.0f);
  ++updates_;
  return beta_;
}

float estimate_energy(EnergyModel& model, const common::TransitionBatch& t, const common::TransitionBatch& t1,
                      float beta, common::Rng& rng) {
  return model.estimate_energy(t, t1, beta, rng);
}

}  // namespace mact::common
