#include "discriminator/discriminator_core.h"

#include "common/check.h"

namespace mact::discriminator {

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
  return solver_.update(last_energy_);
}

}  // namespace mact::discriminator
