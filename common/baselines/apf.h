#pragma once
/// Artificial potential field baseline (Khatib 1986) for differential-drive
/// robots, on the decoded observation.
///
/// Forces in the robot frame, dimensionless (1 = "drive at v_max"):
///   attraction   F_a = attractive_gain * g/|g| * clamp(|g| / slow_radius, min_approach, 1)
///   repulsion    for each observed agent, cylinder and wall with clearance rho
///                (centre distance minus the danger distance) below the influence
///                distance rho0:  F_r = gain * (1/q - 1) / q^2 * away,  q = max(rho, rho_min) / rho0
///                (Khatib's gradient of eta/2 (1/rho - 1/rho0)^2 with eta folded into gain)
///   tangential   agents and cylinders add tangential_ratio * |F_r| along the perpendicular
///                of `away` on the goal side (the right one unless the left is clearly
///                better): a vortex term that lets symmetric encounters slide past each
///                other instead of stopping in a local minimum (set 0 for plain APF).
/// The desired velocity is u = v_max * F, clipped to v_max, and goes through the
/// differential-drive mapping (drive.h): turn towards F, forward speed by alignment.

#include <string>

#include "common/baselines/drive.h"
#include "common/baselines/observation_policy.h"
#include "common/sim/scenario_config.h"
#include "common/util/yaml_fields.h"

namespace mact::common {

struct ApfConfig {
  /// Magnitude of the attraction far from the goal (1 = v_max); finite, > 0.
  double attractive_gain = 1.0;
  /// The attraction shrinks linearly inside this goal distance, metres; > 0.
  double slow_radius = 0.08;
  /// Smallest attraction factor near the goal, in (0, 1].
  double min_approach = 0.3;
  /// Repulsion gain of other agents (dimensionless); >= 0.
  double agent_gain = 0.15;
  /// Agents repel when the clearance (centre distance - danger.agent_distance)
  /// is below this, metres; > 0.
  double agent_influence = 0.12;
  /// Repulsion gain of cylinders; >= 0.
  double obstacle_gain = 0.15;
  /// Cylinders repel when centre distance - danger.obstacle_distance is below this, m; > 0.
  double obstacle_influence = 0.08;
  /// Repulsion gain of walls; >= 0.
  double wall_gain = 0.1;
  /// Walls repel when centre distance - agent radius is below this, metres; > 0.
  double wall_influence = 0.05;
  /// Clearances are floored at this before 1/rho, metres; > 0.
  double min_clearance = 0.005;
  /// Tangential (vortex) share of agent and cylinder repulsion, >= 0.
  double tangential_ratio = 0.5;
  DriveConfig drive;

  /// Throws ConfigError naming `context`.field on the first bad field.
  void validate(const std::string& context = "apf") const;
};

/// Reads an `apf` mapping strictly (unknown keys throw), then validates.
ApfConfig apf_config_from_yaml(FieldReader& reader);

/// The robot-frame force of the APF (dimensionless) for one observation, given
/// the scenario's danger distances and agent radius.
Vec2 apf_force(const ObservationView& observation, const ScenarioConfig& scenario,
               const ApfConfig& config);

class ApfPolicy final : public ObservationPolicy {
 public:
  /// Validates `config` (throws ConfigError).
  ApfPolicy(const ScenarioConfig& scenario, const ApfConfig& config = {});
  std::string name() const override { return "apf"; }
  std::array<float, 2> act_one(const ObservationView& observation) override;
  const ApfConfig& config() const { return config_; }

 private:
  ScenarioConfig scenario_;
  ApfConfig config_;
};

}  // namespace mact::common
