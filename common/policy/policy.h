#pragma once
/// The one policy interface: every controller (go-to-goal, APF, ORCA, SAC,
/// PPO, MACT checkpoints) maps a batch of observations built by
/// common/sim/observation.h to a batch of actions. Actors, the evaluator and
/// the gateway run any of them through this interface.

#include <cstdint>
#include <string>

#include "common/nn/matrix.h"

namespace mact::common {

class Policy {
 public:
  virtual ~Policy() = default;
  /// Short name for tables and logs ("mact", "sac", "orca", ...).
  virtual std::string name() const = 0;
  /// Hash of the observation spec the policy was built for (0 when it reads
  /// the observation through the spec given at construction).
  virtual std::uint64_t obs_spec_hash() const = 0;
  /// Deterministic actions: `obs` is batch x obs_dim; `actions` is resized to
  /// batch x 2, each entry (left, right wheel speed / v_max) in [-1, 1].
  virtual void act(const RowMatrix& obs, RowMatrix& actions) = 0;
};

}  // namespace mact::common
