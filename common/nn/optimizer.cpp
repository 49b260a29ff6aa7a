#include "common/nn/optimizer.h"

#include <cmath>

#include "common/check.h"
#include "common/util/config_error.h"

namespace mact::common {

void AdamConfig::validate(const std::string& context) const {
  require_positive(context, "learning_rate", learning_rate);
  require(std::isfinite(beta1) && beta1 >= 0.0f && beta1 < 1.0f, context, "beta1", beta1,
          "in [0, 1)");
  require(std::isfinite(beta2) && beta2 >= 0.0f && beta2 < 1.0f, context, "beta2", beta2,
          "in [0, 1)");
  require_positive(context, "epsilon", epsilon);
}

void adam_step(const AdamConfig& config, AdamState& state, Eigen::Ref<Eigen::VectorXf> params,
               const Eigen::Ref<const Eigen::VectorXf>& grad) {
  MACT_CHECK(params.size() == grad.size() && state.m.size() == params.size() &&
             state.v.size() == params.size())
      << "adam_step sizes: params " << params.size() << ", grad " << grad.size() << ", m "
      << state.m.size() << ", v " << state.v.size();
  state.step += 1;
  // Bias corrections in double: b^t underflows gracefully and 1-b^t keeps its digits.
  const double t = static_cast<double>(state.step);
  const double correction1 = 1.0 - std::pow(static_cast<double>(config.beta1), t);
  const double correction2 = 1.0 - std::pow(static_cast<double>(config.beta2), t);
  const float step_size = static_cast<float>(config.learning_rate / correction1);
  const float inv_sqrt_correction2 = static_cast<float>(1.0 / std::sqrt(correction2));
  const float b1 = config.beta1;
  const float b2 = config.beta2;
  const float eps = config.epsilon;
  state.m.array() = b1 * state.m.array() + (1.0f - b1) * grad.array();
  state.v.array() = b2 * state.v.array() + (1.0f - b2) * grad.array().square();
  params.array() -=
      step_size * state.m.array() / (state.v.array().sqrt() * inv_sqrt_correction2 + eps);
}

void polyak_update(const Eigen::Ref<const Eigen::VectorXf>& source,
                   Eigen::Ref<Eigen::VectorXf> target, float tau) {
  MACT_CHECK(source.size() == target.size())
      << "polyak_update sizes " << source.size() << " vs " << target.size();
  MACT_CHECK(tau >= 0.0f && tau <= 1.0f) << "tau = " << tau;
  target.array() = (1.0f - tau) * target.array() + tau * source.array();
}

}  // namespace mact::common
