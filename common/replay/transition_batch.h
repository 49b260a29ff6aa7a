#pragma once
/// The batch that flows from the continuous-transition buffer (and mixup) into
/// the SAC update. Hot data only: row-major float32 matrices, one row per
/// sample, allocated once and reused (resize() keeps capacity when the size
/// does not change).

#include "common/nn/matrix.h"

namespace mact::common {


struct TransitionBatch {
  RowMatrix obs;            ///< batch x obs_dim
  RowMatrix action;         ///< batch x act_dim, each entry in [-1, 1]
  Eigen::VectorXf reward;   ///< batch
  RowMatrix next_obs;       ///< batch x obs_dim
  /// 1 where the transition is terminal (no bootstrap), 0 otherwise. Mixed
  /// samples carry the mixed value eps*d_t + (1-eps)*d_{t+1}. A time-out
  /// (truncation) is 0: it bootstraps.
  Eigen::VectorXf terminal;

  int size() const { return static_cast<int>(obs.rows()); }
  void resize(int batch, int obs_dim, int act_dim) {
    obs.resize(batch, obs_dim);
    action.resize(batch, act_dim);
    reward.resize(batch);
    next_obs.resize(batch, obs_dim);
    terminal.resize(batch);
  }
};

}  // namespace mact::common
