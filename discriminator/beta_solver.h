#pragma once
/// Tunes the mixup shape beta (eps ~ Beta(beta, beta)) to
///
///   max beta  s.t.  E[energy] <= M,  0 < beta <= 1
///
/// (Lin et al. 2021; DESIGN.md "Learning"). As in the reference code the
/// constraint enters a Lagrangian-style loss on log(beta),
///
///   L(beta) = log(beta) * (E[energy] - M),
///
/// and each update takes one descent step on it in log space:
///
///   log beta <- log beta - learning_rate * (E_measured - M)
///
/// so beta grows (multiplicatively) while the measured energy is below M and
/// shrinks while it is above. The reference steps beta itself with Adam and
/// clamps to [0, 1]; here the step is on log beta (beta stays positive by
/// construction), one step is clipped to +-max_log_step so a single outlier
/// batch cannot collapse beta, and beta is clamped to [beta_min, 1]: beta_min
/// (default 1e-3) keeps eps ~ Beta(beta, beta) well defined, and at 1e-3 eps
/// is 0 or 1 (i.e. a real transition) for all but a tiny fraction of samples.
///
/// Plain C++, no DDS: used in-process by the trainer and later by the
/// discriminator service.

#include <cstdint>

#include "common/util/rng.h"
#include "discriminator/energy_model.h"

namespace mact::discriminator {

/// Definition of a BetaSolver; validate() throws common::ConfigError naming
/// the field.
struct BetaSolverConfig {
  float tolerance = 0.1f;       ///< M, energy units (EnergyModel), > 0; reference 0.1
  float initial_beta = 1.0f;    ///< in [beta_min, 1]; reference starts at 1
  float beta_min = 1e-3f;       ///< lower clamp, in (0, 1]
  /// Step on log(beta) per unit of (E - M), > 0.
  float learning_rate = 0.01f;
  /// Largest |change of log(beta)| in one update, > 0.
  float max_log_step = 0.01f;

  void validate() const;
};

class BetaSolver {
 public:
  /// Throws common::ConfigError for an invalid config.
  explicit BetaSolver(const BetaSolverConfig& config);

  /// One Lagrangian step with the measured E[energy] of the current beta (a
  /// batch mean). Returns the new beta. A non-finite or negative measurement
  /// (untrusted, e.g. from the network) is ignored and counted.
  float update(float measured_energy);

  /// Current beta, in [beta_min, 1].
  float beta() const { return beta_; }
  float log_beta() const { return log_beta_; }
  /// Restores a beta (e.g. from a checkpoint); clamped to [beta_min, 1].
  void set_beta(float beta);

  std::int64_t updates() const { return updates_; }
  std::int64_t rejected_measurements() const { return rejected_; }
  const BetaSolverConfig& config() const { return config_; }

 private:
  BetaSolverConfig config_;
  float log_beta_;
  float beta_;
  float log_beta_min_;
  std::int64_t updates_ = 0;
  std::int64_t rejected_ = 0;
};

/// E[energy] under eps ~ Beta(beta, beta) for the consecutive pairs (t, t1)
/// (rows k of t and t1 are T_t and T_{t+1}, e.g. from sample_pairs()), via
/// the discriminator. beta > 0.
float estimate_energy(EnergyModel& model, const common::TransitionBatch& t, const common::TransitionBatch& t1,
                      float beta, common::Rng& rng);

}  // namespace mact::discriminator
