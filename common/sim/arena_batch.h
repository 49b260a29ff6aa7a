#pragma once
/// Several arenas stepped together, with one contiguous observation buffer
/// (total_agents x obs_dim) for batched policy inference.
///
/// Done arenas are NOT reset here: after step(), the caller reads each done
/// arena's last_step() and metrics(), then calls reset(k, new_seed).

#include <cstdint>
#include <vector>

#include "common/sim/arena.h"

namespace mact::common {

class ArenaBatch {
 public:
  /// Builds `num_arenas` arenas (validates the config) and resets arena k with
  /// derive_seed(base_seed, k).
  ArenaBatch(const ScenarioConfig& config, int num_arenas, std::uint64_t base_seed);

  int num_arenas() const { return static_cast<int>(arenas_.size()); }
  /// Sum of num_agents over the arenas.
  int total_agents() const { return total_agents_; }
  int obs_dim() const { return obs_dim_; }
  /// Row of arena k's agent 0 in observations() and in the action buffer.
  int agent_offset(int k) const;

  /// Steps every arena: phase 1 (velocities from actions) for all arenas, then
  /// physics and results for all. `actions_all`: total_agents x 2 row-major.
  /// Precondition: no arena is done (reset the done ones first).
  void step(const float* actions_all);

  /// Starts a new episode in arena k and refreshes its observation rows.
  void reset(int k, std::uint64_t seed);

  /// total_agents x obs_dim row-major, current state of every arena.
  const float* observations() const { return observations_.data(); }

  Arena& arena(int k);
  const Arena& arena(int k) const;

 private:
  void gather(int k);

  std::vector<Arena> arenas_;
  std::vector<int> offsets_;
  std::vector<float> observations_;
  int total_agents_ = 0;
  int obs_dim_ = 0;
};

}  // namespace mact::common
