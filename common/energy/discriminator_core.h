#pragma once
/// The discriminator step (DESIGN.md "Learning"), without transport: train the
/// energy model f_phi(s, a) -> (s', r, d) on real consecutive pairs, measure
/// E[energy] of mixed samples at the current beta, and take one step of the
/// beta solver (max beta s.t. E[energy] <= M). The discriminator process runs
/// it over its own buffer fed from mact/transitions; the in-process trainer
/// runs it over the learner's buffer.

#include <cstdint>

#include "common/energy/beta_solver.h"
#include "common/energy/energy_model.h"
#include "common/replay/continuous_buffer.h"
#include "common/replay/transition_batch.h"
#include "common/util/rng.h"
#include "common/util/yaml_fields.h"

namespace mact::common {

/// Reads the `energy_model` and `beta_solver` sections of a training config
/// (strictly: unknown keys throw ConfigError naming them) into the two defs.
/// Missing keys keep their values. The one reader of these keys, for the
/// in-process trainer and the discriminator process.
void read_discriminator_sections(common::FieldReader& root, EnergyModelConfig& energy, BetaSolverConfig& solver);

class DiscriminatorCore {
 public:
  /// `init_rng` initialises the energy model; `pairs_per_step` (>= 1) pairs
  /// are drawn per step. Configs are validated (ConfigError).
  DiscriminatorCore(const EnergyModelConfig& energy, const BetaSolverConfig& solver, int obs_dim,
                    int act_dim, int pairs_per_step, common::Rng& init_rng);

  /// One energy-model step and one beta step on pairs drawn from `buffer`.
  /// Returns the new beta. Precondition: buffer.num_pairs() > 0 (checked).
  float step(const common::ContinuousTransitionBuffer& buffer, common::Rng& rng);

  float beta() const { return solver_.beta(); }
  float last_energy() const { return last_energy_; }
  /// E_1 of the last step's pairs (relative tolerance only, else 0).
  float last_reference_energy() const { return last_reference_energy_; }
  /// M of the last step (rho * E_1 in relative mode).
  float tolerance() const { return solver_.effective_tolerance(); }
  float last_model_loss() const { return last_loss_; }
  std::int64_t steps() const { return steps_; }
  EnergyModel& model() { return model_; }
  BetaSolver& solver() { return solver_; }
  const BetaSolver& solver() const { return solver_; }

 private:
  EnergyModel model_;
  BetaSolver solver_;
  int pairs_per_step_;
  common::TransitionBatch t_, t1_;
  float last_energy_ = 0.0f;
  float last_reference_energy_ = 0.0f;
  float last_loss_ = 0.0f;
  std::int64_t steps_ = 0;
};

}  // namespace mact::common
