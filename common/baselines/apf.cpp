#include "common/baselines/apf.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "common/baselines/vec2_ops.h"
#include "common/util/config_error.h"

namespace mact::common {

using namespace vec2_ops;

void ApfConfig::validate(const std::string& context) const {
  require_positive(context, "attractive_gain", attractive_gain);
  require_positive(context, "slow_radius", slow_radius);
  require(std::isfinite(min_approach) && min_approach > 0.0 && min_approach <= 1.0, context,
          "min_approach", min_approach, "in (0, 1]");
  require_non_negative(context, "agent_gain", agent_gain);
  require_positive(context, "agent_influence", agent_influence);
  require_non_negative(context, "obstacle_gain", obstacle_gain);
  require_positive(context, "obstacle_influence", obstacle_influence);
  require_non_negative(context, "wall_gain", wall_gain);
  require_positive(context, "wall_influence", wall_influence);
  require_positive(context, "min_clearance", min_clearance);
  require_non_negative(context, "tangential_ratio", tangential_ratio);
  drive.validate(context + ".drive");
}

ApfConfig apf_config_from_yaml(FieldReader& reader) {
  ApfConfig c;
  reader.read("attractive_gain", c.attractive_gain);
  reader.read("slow_radius", c.slow_radius);
  reader.read("min_approach", c.min_approach);
  reader.read("agent_gain", c.agent_gain);
  reader.read("agent_influence", c.agent_influence);
  reader.read("obstacle_gain", c.obstacle_gain);
  reader.read("obstacle_influence", c.obstacle_influence);
  reader.read("wall_gain", c.wall_gain);
  reader.read("wall_influence", c.wall_influence);
  reader.read("min_clearance", c.min_clearance);
  reader.read("tangential_ratio", c.tangential_ratio);
  read_drive_config(reader, c.drive);
  reader.finish();
  c.validate(reader.context());
  return c;
}

namespace {

// Khatib's repulsion magnitude for clearance `rho` and influence `rho0`, with
// the gain scaled so that gain = the force at half the influence distance / 4.
double repulsion(double rho, double rho0, double rho_min, double gain) {
  if (rho >= rho0) return 0.0;
  const double q = std::max(rho, rho_min) / rho0;
  return gain * (1.0 / q - 1.0) / (q * q);
}

// Repulsion from a point at robot-frame `position` (the robot is at the
// origin), with the vortex term on the goal side.
Vec2 point_repulsion(Vec2 position, double danger_distance, double influence, double gain,
                     const ApfConfig& config, Vec2 goal_direction) {
  const double distance = norm(position);
  if (distance <= 0.0) return {};
  const double magnitude = repulsion(distance - danger_distance, influence, config.min_clearance, gain);
  if (magnitude == 0.0) return {};
  const Vec2 away = -position / distance;
  // Perpendiculars of `away`: right_side passes the obstacle on the robot's left.
  const Vec2 right_side = left_perp(away);
  const Vec2 tangent = dot(right_side, goal_direction) >= -0.2 ? right_side : -right_side;
  return magnitude * away + (config.tangential_ratio * magnitude) * tangent;
}

}  // namespace

Vec2 apf_force(const ObservationView& observation, const ScenarioConfig& scenario,
               const ApfConfig& config) {
  const Vec2 goal = observation.goal();
  const double goal_distance = norm(goal);
  Vec2 goal_direction{1.0, 0.0};
  Vec2 force{};
  if (goal_distance > 0.0) {
    goal_direction = goal / goal_distance;
    const double approach =
        std::clamp(goal_distance / config.slow_radius, config.min_approach, 1.0);
    force = (config.attractive_gain * approach) * goal_direction;
  }
  for (int k = 0; k < observation.max_neighbours(); ++k) {
    if (!observation.neighbour_present(k)) continue;
    force = force + point_repulsion(observation.neighbour_position(k),
                                    scenario.danger.agent_distance, config.agent_influence,
                                    config.agent_gain, config, goal_direction);
  }
  for (int k = 0; k < observation.max_obstacles(); ++k) {
    if (!observation.obstacle_present(k)) continue;
    // Each cylinder's own danger distance when the observation carries its radius.
    const std::optional<double> radius = observation.obstacle_radius(k);
    const double danger =
        radius ? scenario.danger.obstacle_danger_distance(*radius) : scenario.danger.obstacle_distance;
    force = force + point_repulsion(observation.obstacle_position(k), danger, config.obstacle_influence,
                                    config.obstacle_gain, config, goal_direction);
  }
  for (int k = 0; k < ObservationSpec::kWallFeatures; ++k) {
    if (!observation.wall_in_range(k)) continue;
    const double clearance = observation.wall_distance(k) - scenario.agents.radius;
    const double magnitude =
        repulsion(clearance, config.wall_influence, config.min_clearance, config.wall_gain);
    force = force - magnitude * observation.wall_direction(k);
  }
  return force;
}

ApfPolicy::ApfPolicy(const ScenarioConfig& scenario, const ApfConfig& config)
    : ObservationPolicy(make_observation_spec(scenario)), scenario_(scenario), config_(config) {
  config_.validate();
}

std::array<float, 2> ApfPolicy::act_one(const ObservationView& observation) {
  const Vec2 force = apf_force(observation, scenario_, config_);
  const double v_max = scenario_.agents.v_max;
  Vec2 desired = v_max * force;
  const double speed = norm(desired);
  if (speed > v_max) desired = desired * (v_max / speed);
  return velocity_to_wheels(desired, force, v_max, scenario_.agents.axle_length, config_.drive);
}

}  // namespace mact::common
