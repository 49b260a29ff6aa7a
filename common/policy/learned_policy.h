#pragma once
/// Policy adapters for the simulator-side controllers and learned networks.

#include <string>

#include "common/nn/gaussian_policy.h"
#include "common/policy/policy.h"
#include "common/sim/go_to_goal.h"

namespace mact::common {

/// The deterministic (mean) action of a tanh-Gaussian network: SAC / MACT.
class GaussianMeanPolicy final : public Policy {
 public:
  /// `policy` must outlive this adapter (it may change between calls, e.g. the
  /// learner's live actor).
  GaussianMeanPolicy(const GaussianPolicy& policy, std::string name)
      : policy_(policy), name_(std::move(name)) {}
  std::string name() const override { return name_; }
  std::uint64_t obs_spec_hash() const override { return policy_.obs_spec_hash(); }
  void act(const RowMatrix& obs, RowMatrix& actions) override {
    policy_.act_deterministic(obs, actions, workspace_);
  }

 private:
  const GaussianPolicy& policy_;
  std::string name_;
  PolicyWorkspace workspace_;
};

}  // namespace mact::common
