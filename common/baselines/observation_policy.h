#pragma once
/// Policies that act agent by agent on the decoded observation (the classical
/// controllers), and the go-to-goal adapter.

#include <array>
#include <string>

#include "common/baselines/observation_view.h"
#include "common/policy/policy.h"
#include "common/sim/go_to_goal.h"
#include "common/sim/observation.h"
#include "common/sim/scenario_config.h"

namespace mact::common {

/// Base of the controllers that read one observation row at a time through
/// ObservationView. They read the observation through the spec given at
/// construction, so obs_spec_hash() is 0 (Policy's convention).
class ObservationPolicy : public Policy {
 public:
  explicit ObservationPolicy(const ObservationSpec& spec) : spec_(spec) {}
  std::uint64_t obs_spec_hash() const override { return 0; }
  /// Calls act_one() on every row; obs.cols() must equal spec().dim().
  void act(const RowMatrix& obs, RowMatrix& actions) override;
  /// (left, right) wheel commands in [-1, 1] for one observation.
  virtual std::array<float, 2> act_one(const ObservationView& observation) = 0;
  const ObservationSpec& spec() const { return spec_; }

 private:
  ObservationSpec spec_;
};

/// common::go_to_goal() behind the policy interface (name "go_to_goal"):
/// ignores neighbours and obstacles; a reference, not a baseline.
class GoToGoalPolicy final : public ObservationPolicy {
 public:
  explicit GoToGoalPolicy(const ScenarioConfig& scenario, const GoToGoalParams& params = {})
      : ObservationPolicy(make_observation_spec(scenario)), params_(params) {}
  std::string name() const override { return "go_to_goal"; }
  std::array<float, 2> act_one(const ObservationView& observation) override;

 private:
  GoToGoalParams params_;
};

}  // namespace mact::common
