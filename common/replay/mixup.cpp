#include "common/replay/mixup.h"

#include <cmath>

#include "common/check.h"
#include "common/util/config_error.h"

namespace mact::common {

void MixupConfig::validate() const {
  common::require(std::isfinite(initial_beta) && initial_beta > 0.0f && initial_beta <= 1.0f,
                  "mixup", "initial_beta", initial_beta, "finite and in (0, 1]");
  if (max_reward_gap) {
    common::require(std::isfinite(*max_reward_gap) && *max_reward_gap >= 0.0f, "mixup",
                    "max_reward_gap", *max_reward_gap, "finite and >= 0");
  }
  if (max_slot_jump) {
    common::require(std::isfinite(*max_slot_jump) && *max_slot_jump > 0.0f, "mixup",
                    "max_slot_jump", *max_slot_jump, "finite and > 0");
  }
}

namespace {

bool jumps(const RowMatrix& a, const RowMatrix& b, int row, const Eigen::VectorXf& limit) {
  return ((a.row(row) - b.row(row)).transpose().array().abs() > limit.array()).any();
}

}  // namespace

void mix(const TransitionBatch& t, const TransitionBatch& t1, float beta, common::Rng& rng,
         TransitionBatch& out, Eigen::VectorXf* eps_out, const MixGuard& guard,
         int* unmixed_out) {
  MACT_CHECK(&out != &t && &out != &t1) << "mix() output must not alias its inputs";
  MACT_CHECK(t.obs.rows() == t1.obs.rows() && t.obs.cols() == t1.obs.cols() &&
             t.action.cols() == t1.action.cols() && t.next_obs.cols() == t1.next_obs.cols() &&
             t.reward.size() == t1.reward.size() && t.terminal.size() == t1.terminal.size())
      << "mix() of batches with different shapes";
  const int n = t.size();
  const auto obs_dim = static_cast<int>(t.obs.cols());
  const auto act_dim = static_cast<int>(t.action.cols());
  MACT_CHECK(guard.max_obs_jump.size() == 0 || guard.max_obs_jump.size() == obs_dim)
      << "MixGuard::max_obs_jump has " << guard.max_obs_jump.size() << " limits for obs dim "
      << obs_dim;
  out.resize(n, obs_dim, act_dim);
  if (eps_out != nullptr) eps_out->resize(n);
  if (unmixed_out != nullptr) *unmixed_out = 0;
  const bool check_obs = guard.max_obs_jump.size() > 0;

  if (!(beta > 0.0f)) {
    out.obs = t.obs;
    out.action = t.action;
    out.reward = t.reward;
    out.next_obs = t.next_obs;
    out.terminal = t.terminal;
    if (eps_out != nullptr) eps_out->setOnes();
    return;
  }

  SymmetricBetaSampler sample_eps(beta);
  for (int k = 0; k < n; ++k) {
    // eps * a + (1 - eps) * b (not b + eps * (a - b)) keeps eps = 0 and eps = 1
    // exact endpoints.
    const float drawn = sample_eps(rng);
    const bool rejected =
        std::abs(t.reward[k] - t1.reward[k]) > guard.max_reward_gap ||
        (check_obs && (jumps(t1.obs, t.obs, k, guard.max_obs_jump) ||
                       jumps(t1.next_obs, t.next_obs, k, guard.max_obs_jump)));
    if (rejected && unmixed_out != nullptr) ++*unmixed_out;
    const float eps = rejected ? 1.0f : drawn;
    const float rest = 1.0f - eps;
    out.obs.row(k) = eps * t.obs.row(k) + rest * t1.obs.row(k);
    out.action.row(k) = eps * t.action.row(k) + rest * t1.action.row(k);
    out.reward[k] = eps * t.reward[k] + rest * t1.reward[k];
    out.next_obs.row(k) = eps * t.next_obs.row(k) + rest * t1.next_obs.row(k);
    out.terminal[k] = eps * t.terminal[k] + rest * t1.terminal[k];
    if (eps_out != nullptr) (*eps_out)[k] = eps;
  }
}

}  // namespace mact::common
