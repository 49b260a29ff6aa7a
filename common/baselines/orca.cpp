#include "common/baselines/orca.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "common/baselines/vec2_ops.h"
#include "common/check.h"
#include "common/util/config_error.h"

namespace mact::common {

using namespace vec2_ops;

namespace {

// RVO_EPSILON: parallel-line tolerance of the linear programs.
constexpr double kEpsilon = 1e-9;

// The half-plane of a truncated velocity obstacle of a disc at relative
// position `relative_position` with combined radius `combined_radius`, for the
// relative velocity `relative_velocity`; `share` of u is taken by this agent
// (1/2 reciprocal, 1 for static obstacles). RVO2 Agent::computeNewVelocity.
OrcaLine velocity_obstacle_line(Vec2 velocity, Vec2 relative_position, Vec2 relative_velocity,
                                double combined_radius, double time_horizon, double time_step,
                                double share) {
  const double dist_sq = abs_sq(relative_position);
  const double combined_radius_sq = combined_radius * combined_radius;
  OrcaLine line;
  Vec2 u;
  if (dist_sq > combined_radius_sq) {
    const double inv_time_horizon = 1.0 / time_horizon;
    // Vector from the cut-off centre to the relative velocity.
    const Vec2 w = relative_velocity - inv_time_horizon * relative_position;
    const double w_length_sq = abs_sq(w);
    const double dot1 = dot(w, relative_position);
    if (dot1 < 0.0 && dot1 * dot1 > combined_radius_sq * w_length_sq) {
      // Project on the cut-off circle.
      const double w_length = std::sqrt(w_length_sq);
      const Vec2 unit_w = w / w_length;
      line.direction = right_perp(unit_w);
      u = (combined_radius * inv_time_horizon - w_length) * unit_w;
    } else {
      // Project on the legs.
      const double leg = std::sqrt(dist_sq - combined_radius_sq);
      const Vec2 p = relative_position;
      if (det(p, w) > 0.0) {
        line.direction =
            Vec2{p.x * leg - p.y * combined_radius, p.x * combined_radius + p.y * leg} / dist_sq;
      } else {
        line.direction =
            -(Vec2{p.x * leg + p.y * combined_radius, -p.x * combined_radius + p.y * leg} / dist_sq);
      }
      const double dot2 = dot(relative_velocity, line.direction);
      u = dot2 * line.direction - relative_velocity;
    }
  } else {
    // Already overlapping: leave the overlap within one time step.
    const double inv_time_step = 1.0 / time_step;
    const Vec2 w = relative_velocity - inv_time_step * relative_position;
    const double w_length = norm(w);
    const Vec2 unit_w = w_length > 0.0 ? w / w_length : Vec2{-1.0, 0.0};
    line.direction = right_perp(unit_w);
    u = (combined_radius * inv_time_step - w_length) * unit_w;
  }
  line.point = velocity + share * u;
  return line;
}

// True when `v` violates the half-plane (lies strictly to the right).
inline bool violates(const OrcaLine& line, Vec2 v) { return det(line.direction, line.point - v) > 0.0; }

}  // namespace

Vec2 around_discs(Vec2 preferred, double goal_distance, std::span<const OrcaDisc> discs,
                  double clearance, double roundabout_share) {
  const double speed = norm(preferred);
  if (speed <= 0.0) return preferred;
  Vec2 direction = preferred / speed;
  // Side of the detour: decided by the first blocking disc, then kept, so
  // that several discs are passed on one side (RVO2 leaves this to a roadmap).
  int side = 0;  // -1 right (clockwise), +1 left
  for (std::size_t pass = 0; pass <= discs.size(); ++pass) {
    bool blocked = false;
    for (const OrcaDisc& disc : discs) {
      const double distance = norm(disc.position);
      const double radius = disc.radius + clearance;
      if (distance <= radius) continue;  // inside the inflated disc: ORCA's own line handles it
      const double along = dot(disc.position, direction);
      if (along <= 0.0 || along - radius > goal_distance) continue;  // behind, or past the goal
      const double across = det(direction, disc.position);            // > 0: disc to the left
      if (std::abs(across) >= radius) continue;                       // the ray misses it
      if (side == 0) {
        // Nearly head-on: the roundabout rule (turn right, keep the disc on
        // the left), the same for every agent, so two agents detouring one
        // disc from opposite sides never meet head-on beside it. Otherwise
        // pass on the far side; right on ties.
        side = std::abs(across) < roundabout_share * radius ? -1 : (across >= 0.0 ? -1 : 1);
      }
      // Rotate onto the tangent of the inflated disc on `side`.
      const double half_angle = std::asin(radius / distance);
      const double bearing = std::atan2(disc.position.y, disc.position.x) + side * half_angle;
      direction = {std::cos(bearing), std::sin(bearing)};
      blocked = true;
    }
    if (!blocked) break;
  }
  return speed * direction;
}

OrcaLine orca_agent_line(const OrcaAgent& agent, const OrcaNeighbour& neighbour,
                         double time_horizon, double time_step) {
  return velocity_obstacle_line(agent.velocity, neighbour.position,
                                agent.velocity - neighbour.velocity,
                                agent.radius + neighbour.radius, time_horizon, time_step, 0.5);
}

OrcaLine orca_disc_line(const OrcaAgent& agent, const OrcaDisc& disc, double time_horizon,
                        double time_step) {
  return velocity_obstacle_line(agent.velocity, disc.position, agent.velocity,
                                agent.radius + disc.radius, time_horizon, time_step, 1.0);
}

OrcaLine orca_wall_line(const OrcaAgent& agent, const OrcaWall& wall, double time_horizon) {
  const double gap = std::max(wall.distance - agent.radius, 0.0);
  OrcaLine line;
  line.point = (gap / time_horizon) * wall.normal;
  // Permitted side (left of the direction) is -normal.
  line.direction = left_perp(wall.normal);
  return line;
}

bool linear_program1(std::span<const OrcaLine> lines, std::size_t line_index, double radius,
                     Vec2 optimal, bool direction_optimal, Vec2& result) {
  const OrcaLine& line = lines[line_index];
  const double dot_product = dot(line.point, line.direction);
  const double discriminant = dot_product * dot_product + radius * radius - abs_sq(line.point);
  if (discriminant < 0.0) return false;  // the max-speed disc misses the line
  const double sqrt_discriminant = std::sqrt(discriminant);
  double t_left = -dot_product - sqrt_discriminant;
  double t_right = -dot_product + sqrt_discriminant;
  for (std::size_t i = 0; i < line_index; ++i) {
    const double denominator = det(line.direction, lines[i].direction);
    const double numerator = det(lines[i].direction, line.point - lines[i].point);
    if (std::abs(denominator) <= kEpsilon) {
      // Parallel lines.
      if (numerator < 0.0) return false;
      continue;
    }
    const double t = numerator / denominator;
    if (denominator >= 0.0) {
      t_right = std::min(t_right, t);  // line i bounds this line on the right
    } else {
      t_left = std::max(t_left, t);  // line i bounds this line on the left
    }
    if (t_left > t_right) return false;
  }
  if (direction_optimal) {
    result = line.point + (dot(optimal, line.direction) > 0.0 ? t_right : t_left) * line.direction;
  } else {
    const double t = dot(line.direction, optimal - line.point);
    result = line.point + std::clamp(t, t_left, t_right) * line.direction;
  }
  return true;
}

std::size_t linear_program2(std::span<const OrcaLine> lines, double radius, Vec2 optimal,
                            bool direction_optimal, Vec2& result) {
  if (direction_optimal) {
    // `optimal` is a unit direction: start at the disc boundary along it.
    result = radius * optimal;
  } else if (abs_sq(optimal) > radius * radius) {
    result = radius * normalize(optimal);
  } else {
    result = optimal;
  }
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (!violates(lines[i], result)) continue;
    const Vec2 previous = result;
    if (!linear_program1(lines, i, radius, optimal, direction_optimal, result)) {
      result = previous;
      return i;
    }
  }
  return lines.size();
}

void linear_program3(std::span<const OrcaLine> lines, std::size_t num_hard_lines,
                     std::size_t begin_line, double radius, Vec2& result,
                     std::vector<OrcaLine>& projected) {
  double distance = 0.0;  // largest violation so far
  for (std::size_t i = begin_line; i < lines.size(); ++i) {
    if (det(lines[i].direction, lines[i].point - result) <= distance) continue;
    // Result violates line i by more than the current distance: optimise on
    // the set where line i is violated no more than lines [num_hard, i).
    projected.assign(lines.begin(), lines.begin() + static_cast<std::ptrdiff_t>(num_hard_lines));
    for (std::size_t j = num_hard_lines; j < i; ++j) {
      OrcaLine line;
      const double determinant = det(lines[i].direction, lines[j].direction);
      if (std::abs(determinant) <= kEpsilon) {
        if (dot(lines[i].direction, lines[j].direction) > 0.0) continue;  // same direction
        line.point = 0.5 * (lines[i].point + lines[j].point);             // opposite
      } else {
        line.point = lines[i].point +
                     (det(lines[j].direction, lines[i].point - lines[j].point) / determinant) *
                         lines[i].direction;
      }
      line.direction = normalize(lines[j].direction - lines[i].direction);
      projected.push_back(line);
    }
    const Vec2 previous = result;
    if (linear_program2(projected, radius, left_perp(lines[i].direction), true, result) <
        projected.size()) {
      // Only floating-point error gets here: keep the previous result.
      result = previous;
    }
    distance = det(lines[i].direction, lines[i].point - result);
  }
}

Vec2 orca_velocity(const OrcaAgent& agent, std::span<const OrcaNeighbour> neighbours,
                   std::span<const OrcaDisc> discs, std::span<const OrcaWall> walls,
                   const OrcaParams& params, OrcaWorkspace& workspace, std::size_t* num_hard_out) {
  MACT_CHECK(agent.radius > 0.0 && agent.max_speed > 0.0)
      << "radius " << agent.radius << " max_speed " << agent.max_speed;
  MACT_CHECK(params.time_horizon > 0.0 && params.time_horizon_obstacle > 0.0 &&
             params.time_step > 0.0)
      << "time horizons and step must be positive";
  std::vector<OrcaLine>& lines = workspace.lines;
  lines.clear();
  for (const OrcaWall& wall : walls) {
    // A wall farther than max_speed * tau_obst cannot be reached: no line.
    if (wall.distance - agent.radius >= agent.max_speed * params.time_horizon_obstacle) continue;
    lines.push_back(orca_wall_line(agent, wall, params.time_horizon_obstacle));
  }
  for (const OrcaDisc& disc : discs) {
    lines.push_back(orca_disc_line(agent, disc, params.time_horizon_obstacle, params.time_step));
  }
  const std::size_t num_hard = lines.size();
  for (const OrcaNeighbour& neighbour : neighbours) {
    lines.push_back(orca_agent_line(agent, neighbour, params.time_horizon, params.time_step));
  }
  if (num_hard_out) *num_hard_out = num_hard;
  Vec2 result;
  const std::size_t failed =
      linear_program2(lines, agent.max_speed, agent.preferred_velocity, false, result);
  if (failed < lines.size()) {
    // If the hard lines themselves are infeasible (e.g. overlapping an
    // obstacle) every line becomes soft.
    linear_program3(lines, failed < num_hard ? 0 : num_hard, failed, agent.max_speed, result,
                    workspace.projected);
  }
  return result;
}

void OrcaConfig::validate(const std::string& context) const {
  require_positive(context, "neighbour_distance", neighbour_distance);
  require(max_neighbours >= 0 && max_neighbours <= 64, context, "max_neighbours", max_neighbours,
          "in [0, 64]");
  require_positive(context, "time_horizon", time_horizon);
  require_positive(context, "time_horizon_obstacle", time_horizon_obstacle);
  require_non_negative(context, "agent_margin", agent_margin);
  require_non_negative(context, "obstacle_margin", obstacle_margin);
  require_non_negative(context, "wall_margin", wall_margin);
  require_positive(context, "slow_radius", slow_radius);
  require_in_range(context, "deadlock_bias", deadlock_bias, 0.0, 1.0);
  require_non_negative(context, "detour_clearance", detour_clearance);
  require_in_range(context, "roundabout_share", roundabout_share, 0.0, 1.0);
  drive.validate(context + ".drive");
}

OrcaConfig orca_config_from_yaml(FieldReader& reader) {
  OrcaConfig c;
  reader.read("neighbour_distance", c.neighbour_distance);
  reader.read("max_neighbours", c.max_neighbours);
  reader.read("time_horizon", c.time_horizon);
  reader.read("time_horizon_obstacle", c.time_horizon_obstacle);
  reader.read("agent_margin", c.agent_margin);
  reader.read("obstacle_margin", c.obstacle_margin);
  reader.read("wall_margin", c.wall_margin);
  reader.read("slow_radius", c.slow_radius);
  reader.read("deadlock_bias", c.deadlock_bias);
  reader.read("detour_clearance", c.detour_clearance);
  reader.read("roundabout_share", c.roundabout_share);
  read_drive_config(reader, c.drive);
  reader.finish();
  c.validate(reader.context());
  return c;
}

OrcaPolicy::OrcaPolicy(const ScenarioConfig& scenario, const OrcaConfig& config)
    : ObservationPolicy(make_observation_spec(scenario)), scenario_(scenario), config_(config) {
  config_.validate();
  require(config_.neighbour_distance <= scenario.observation.perception_range, "orca",
          "neighbour_distance", config_.neighbour_distance,
          "<= observation.perception_range (" +
              std::to_string(scenario.observation.perception_range) + ")");
  agent_radius_ = scenario.agents.radius + config_.agent_margin;
  double physical = 0.0;
  for (const Obstacle& o : scenario.arena.obstacles) physical = std::max(physical, o.radius);
  if (scenario.arena.obstacles.empty()) physical = 0.1;
  disc_radius_ = disc_radius(physical, scenario.danger.obstacle_distance);
  neighbours_.reserve(static_cast<std::size_t>(ObservationSpec::kMaxSlots));
  discs_.reserve(static_cast<std::size_t>(ObservationSpec::kMaxSlots));
  walls_.reserve(ObservationSpec::kWallFeatures);
}

double OrcaPolicy::disc_radius(double radius, double danger_distance) const {
  const double combined = std::max(scenario_.agents.radius + radius, danger_distance) + config_.obstacle_margin;
  return std::max(combined - agent_radius_, 0.0);
}

Vec2 OrcaPolicy::holonomic_velocity(const ObservationView& observation) {
  const double v_max = scenario_.agents.v_max;
  OrcaAgent agent;
  agent.velocity = observation.own_velocity();
  agent.radius = agent_radius_;
  agent.max_speed = v_max;

  neighbours_.clear();
  const double range_sq = config_.neighbour_distance * config_.neighbour_distance;
  // Observation slots are nearest first, so the first max_neighbours present
  // ones within range are the nearest.
  for (int k = 0; k < observation.max_neighbours(); ++k) {
    if (static_cast<int>(neighbours_.size()) >= config_.max_neighbours) break;
    if (!observation.neighbour_present(k)) continue;
    const Vec2 p = observation.neighbour_position(k);
    if (abs_sq(p) > range_sq) continue;
    neighbours_.push_back({p, observation.neighbour_velocity(k), agent_radius_});
  }
  discs_.clear();
  for (int k = 0; k < observation.max_obstacles(); ++k) {
    if (!observation.obstacle_present(k)) continue;
    const std::optional<double> radius = observation.obstacle_radius(k);
    discs_.push_back({observation.obstacle_position(k),
                      radius ? disc_radius(*radius, scenario_.danger.obstacle_danger_distance(*radius))
                             : disc_radius_});
  }
  walls_.clear();
  for (int k = 0; k < ObservationSpec::kWallFeatures; ++k) {
    if (!observation.wall_in_range(k)) continue;
    walls_.push_back({observation.wall_direction(k),
                      observation.wall_distance(k) - config_.wall_margin});
  }

  const Vec2 goal = observation.goal();
  const double goal_distance = norm(goal);
  Vec2 preferred{};
  if (goal_distance > 0.0) {
    preferred = (v_max * std::min(1.0, goal_distance / config_.slow_radius) / goal_distance) * goal;
  }
  preferred = around_discs(preferred, goal_distance, discs_, agent_radius_ + config_.detour_clearance,
                           config_.roundabout_share);
  if (!neighbours_.empty()) preferred = preferred + config_.deadlock_bias * right_perp(preferred);
  agent.preferred_velocity = preferred;

  OrcaParams params;
  params.time_horizon = config_.time_horizon;
  params.time_horizon_obstacle = config_.time_horizon_obstacle;
  params.time_step = scenario_.episode.dt;
  return orca_velocity(agent, neighbours_, discs_, walls_, params, workspace_);
}

std::array<float, 2> OrcaPolicy::act_one(const ObservationView& observation) {
  const Vec2 velocity = holonomic_velocity(observation);
  return velocity_to_wheels(velocity, observation.goal(), scenario_.agents.v_max,
                            scenario_.agents.axle_length, config_.drive);
}

}  // namespace mact::common
