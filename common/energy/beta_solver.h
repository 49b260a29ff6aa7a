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
/// Relative tolerance (relative_tolerance = rho in (0, 1), 0 = off): the
/// absolute M is an energy, and the energy's scale follows the observation
/// scale and the training (1e-5..1e-4 here, where the reference's M = 0.1
/// never binds). With rho set, each update also gets the reference energy
/// E_1 of the SAME pairs mixed with eps ~ Uniform(0, 1) = Beta(1, 1), the
/// largest mix, and the constraint becomes
///
///   E_beta[energy] <= M_eff = rho * E_1,
///
/// which binds on any scale (E_beta -> 0 as beta -> 0, E_beta = E_1 at
/// beta = 1). The step is then scale-free too:
///
///   log beta <- log beta - relative_learning_rate * (E_beta - M_eff) / M_eff
///
/// (clipped as above). The hand-tuned absolute runs stepped
/// learning_rate * M = 1e-3 per unit of (E - M) / M, the default here.
///
/// Plain C++, no DDS: used in-process by the trainer and by the
/// discriminator service.

#include <cstdint>

#include "common/energy/energy_model.h"
#include "common/util/rng.h"

namespace mact::common {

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
  /// rho: M_eff = rho * E_1 (energy of uniform mixes of the same pairs); in
  /// [0, 1), 0 = off (the absolute tolerance). When > 0, `tolerance` and
  /// `learning_rate` are unused.
  float relative_tolerance = 0.0f;
  /// Step on log(beta) per unit of (E - M_eff) / M_eff, > 0 (relative mode).
  float relative_learning_rate = 1e-3f;

  bool relative() const { return relative_tolerance > 0.0f; }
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
  /// Relative mode: one step on E_beta against M_eff = rho * reference_energy
  /// (E_1 of the same pairs). A non-finite or negative measurement, or a
  /// reference <= 0 (no signal), is ignored and counted. Absolute mode
  /// ignores the reference (same as update(measured_energy)).
  float update(float measured_energy, float reference_energy);
  /// The tolerance of the last update: M, or rho * E_1 in relative mode
  /// (0 before the first relative update).
  float effective_tolerance() const { return effective_tolerance_; }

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
  float effective_tolerance_ = 0.0f;
  std::int64_t updates_ = 0;
  std::int64_t rejected_ = 0;
};

/// E[energy] under eps ~ Beta(beta, beta) for the consecutive pairs (t, t1)
/// (rows k of t and t1 are T_t and T_{t+1}, e.g. from sample_pairs()), via
/// the discriminator. beta > 0.
float estimate_energy(EnergyModel& model, const common::TransitionBatch& t, const common::TransitionBatch& t1,
                      float beta, common::Rng& rng);

}  // namespace mact::common
