#include "common/energy/discriminator_core.h"

#include "common/check.h"

namespace mact::common {

void read_discriminator_sections(common::FieldReader& root, EnergyModelConfig& energy, BetaSolverConfig& solver) {
  common::FieldReader e = root.child("energy_model");
  e.read("hidden_sizes", energy.hidden_sizes);
  e.read("learning_rate", energy.learning_rate);
  e.read("batch_size", energy.batch_size);
  e.read("normalize_targets", energy.normalize_targets);
  e.finish();
  common::FieldReader b = root.child("beta_solver");
  b.read("tolerance", solver.tolerance);
  b.read("beta_min", solver.beta_min);
  b.read("learning_rate", solver.learning_rate);
  b.read("max_log_step", solver.max_log_step);
  b.read("relative_tolerance", solver.relative_tolerance);
  b.read("relative_learning_rate", solver.relative_learning_rate);
  b.finish();
}

DiscriminatorCore::DiscriminatorCore(const EnergyModelConfig& energy, const BetaSolverConfig& solver,
                                     int obs_dim, int act_dim, int pairs_per_step, common::Rng& init_rng)
    : model_(energy, obs_dim, act_dim, init_rng), solver_(solver), pairs_per_step_(pairs_per_step) {
  MACT_CHECK(pairs_per_step >= 1) << "pairs_per_step = " << pairs_per_step;
}

float DiscriminatorCore::step(const common::ContinuousTransitionBuffer& buffer, common::Rng& rng) {
  MACT_CHECK(buffer.num_pairs() > 0) << "discriminator step on a buffer without pairs";
  buffer.sample_pairs(pairs_per_step_, rng, t_, t1_);
  last_loss_ = model_.train_step(t_);
  last_energy_ = model_.estimate_energy(t_, t1_, solver_.beta(), rng);
  ++steps_;
  if (!solver_.config().relative()) return solver_.update(last_energy_);
  // The reference: the same pairs mixed with eps ~ Uniform(0, 1).
  last_reference_energy_ = model_.estimate_energy(t_, t1_, 1.0f, rng);
  return solver_.update(last_energy_, last_reference_energy_);
}

}  // namespace mact::common
