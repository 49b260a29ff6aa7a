#pragma once
/// Optimal Reciprocal Collision Avoidance (van den Berg, Guy, Lin, Manocha,
/// "Reciprocal n-body collision avoidance", ISRR 2009), written from the paper
/// with RVO2's structure as the model:
///   - per neighbour, the ORCA half-plane of the truncated velocity obstacle
///     (time horizon tau), each agent taking half of the change u;
///   - per static cylinder, a NON-reciprocal velocity obstacle with the
///     obstacle time horizon (the same construction with a zero-velocity
///     disc, the agent taking all of u), and per observed wall the exact
///     half-plane v . n <= gap / tau_obst;
///   - the 2-D linear program (linear_program1/2) for the velocity closest to
///     the preferred one inside the max-speed disc, and when it is infeasible
///     the 3-D program (linear_program3) that minimises the largest violation
///     of the agent half-planes while keeping the obstacle half-planes hard.
/// A half-plane is the set of velocities v with det(direction, v - point) >= 0
/// (to the left of the directed line), as in RVO2.
///
/// OrcaPolicy runs it on the decoded observation in the robot frame and maps
/// the chosen holonomic velocity to wheel speeds with drive.h (heading error
/// -> omega, projection onto the heading -> v).

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "common/baselines/drive.h"
#include "common/baselines/observation_policy.h"
#include "common/sim/scenario_config.h"
#include "common/sim/types.h"
#include "common/util/yaml_fields.h"

namespace mact::common {

/// A directed line; the permitted half-plane is to its left.
struct OrcaLine {
  Vec2 point;      ///< a point on the line, m/s
  Vec2 direction;  ///< unit direction
};

/// The agent that chooses a velocity (positions are relative to it).
struct OrcaAgent {
  Vec2 velocity;            ///< current velocity, m/s
  Vec2 preferred_velocity;  ///< m/s
  double radius = 0.05;     ///< metres, > 0
  double max_speed = 0.14;  ///< m/s, > 0
};

/// Another agent (reciprocal avoidance).
struct OrcaNeighbour {
  Vec2 position;          ///< centre relative to the agent, metres
  Vec2 velocity;          ///< m/s (same frame as the agent's)
  double radius = 0.05;   ///< metres
};

/// A static disc (non-reciprocal avoidance).
struct OrcaDisc {
  Vec2 position;         ///< centre relative to the agent, metres
  double radius = 0.1;   ///< metres
};

/// A straight wall: the agent must not reach it within the obstacle horizon.
struct OrcaWall {
  Vec2 normal;            ///< unit vector from the agent towards the wall
  double distance = 1.0;  ///< centre distance to the wall, metres
};

struct OrcaParams {
  double time_horizon = 2.0;           ///< tau for agents, seconds, > 0
  double time_horizon_obstacle = 1.0;  ///< tau for discs and walls, seconds, > 0
  double time_step = 0.032;            ///< control step, seconds (used when already overlapping)
};

/// Scratch for orca_velocity(); reuse it and nothing is allocated after warm-up.
struct OrcaWorkspace {
  std::vector<OrcaLine> lines;
  std::vector<OrcaLine> projected;
};

/// The ORCA half-plane for a neighbour (reciprocal: point = v + u / 2).
OrcaLine orca_agent_line(const OrcaAgent& agent, const OrcaNeighbour& neighbour,
                         double time_horizon, double time_step);
/// The half-plane for a static disc (non-reciprocal: point = v + u).
OrcaLine orca_disc_line(const OrcaAgent& agent, const OrcaDisc& disc, double time_horizon,
                        double time_step);
/// The half-plane for a wall: v . normal <= max(distance - radius, 0) / time_horizon.
OrcaLine orca_wall_line(const OrcaAgent& agent, const OrcaWall& wall, double time_horizon);

/// RVO2 linearProgram1: optimises on line `line_index` subject to lines
/// [0, line_index) and the disc |v| <= radius. False if infeasible.
bool linear_program1(std::span<const OrcaLine> lines, std::size_t line_index, double radius,
                     Vec2 optimal, bool direction_optimal, Vec2& result);
/// RVO2 linearProgram2: the point of {|v| <= radius} and all half-planes closest
/// to `optimal` (or, with direction_optimal, furthest along the unit vector
/// `optimal`). Returns lines.size() on success, else the index of the first
/// line that could not be satisfied (result then satisfies the lines before it).
std::size_t linear_program2(std::span<const OrcaLine> lines, double radius, Vec2 optimal,
                            bool direction_optimal, Vec2& result);
/// RVO2 linearProgram3: from `begin_line` on, minimises the largest violation of
/// lines [num_hard_lines, size) keeping lines [0, num_hard_lines) satisfied.
void linear_program3(std::span<const OrcaLine> lines, std::size_t num_hard_lines,
                     std::size_t begin_line, double radius, Vec2& result,
                     std::vector<OrcaLine>& projected);

/// The ORCA velocity: hard half-planes of walls and discs first, then one per
/// neighbour; LP2, with LP3 when infeasible. Afterwards workspace.lines holds
/// the half-planes used, hard ones first; `num_hard_out` (optional) how many are hard.
Vec2 orca_velocity(const OrcaAgent& agent, std::span<const OrcaNeighbour> neighbours,
                   std::span<const OrcaDisc> discs, std::span<const OrcaWall> walls,
                   const OrcaParams& params, OrcaWorkspace& workspace,
                   std::size_t* num_hard_out = nullptr);

/// The preferred velocity turned onto the tangent of the first disc (inflated
/// by `clearance`, metres) that the segment of length goal_distance along it
/// crosses, on the side away from the disc centre (right on ties), repeated for
/// discs the new direction crosses, keeping the side. Same speed. When the
/// first blocking disc's centre lies within roundabout_share * (inflated
/// radius) of the line, the side is right whatever the geometry (a roundabout
/// rule, counter-clockwise around the disc); 0 disables the rule.
Vec2 around_discs(Vec2 preferred, double goal_distance, std::span<const OrcaDisc> discs,
                  double clearance, double roundabout_share = 0.0);

struct OrcaConfig {
  /// Neighbours farther than this (centre distance) are ignored, metres; in
  /// (0, perception_range].
  double neighbour_distance = 0.4;
  /// At most this many nearest neighbours (the observation's K caps it), >= 0.
  int max_neighbours = 6;
  /// Agent time horizon tau, seconds; > 0.
  double time_horizon = 2.0;
  /// Obstacle (cylinder, wall) time horizon, seconds; > 0.
  double time_horizon_obstacle = 1.0;
  /// Added to every agent radius, metres, >= 0: agent pairs keep
  /// 2 (radius + margin) > danger.agent_distance apart.
  double agent_margin = 0.01;
  /// Cylinders are inflated so that the agent's radius (with agent_margin) plus
  /// the cylinder's radius is max(physical sum, danger.obstacle_distance) + this, metres, >= 0.
  double obstacle_margin = 0.02;
  /// Added to the radius for walls (beyond agent_margin), metres, >= 0.
  double wall_margin = 0.005;
  /// The preferred speed falls linearly inside this goal distance, metres; > 0.
  double slow_radius = 0.05;
  /// Deadlock breaking: the preferred velocity gets this share of its own
  /// magnitude added to its right (a fixed clockwise tilt of atan(bias)) when
  /// some neighbour is within neighbour_distance, in [0, 1].
  double deadlock_bias = 0.1;
  /// Preferred-velocity detour: when the straight line to the goal crosses an
  /// observed cylinder inflated by the agent radius plus this, the preferred
  /// velocity aims at the tangent of that inflated disc instead (ORCA is a
  /// local method; RVO2 takes preferred velocities from a roadmap), metres, >= 0.
  double detour_clearance = 0.02;
  /// Detour side for nearly head-on cylinders (see around_discs): when the
  /// line to the goal passes within this share of the inflated radius of the
  /// cylinder's centre, every agent passes it counter-clockwise, in [0, 1];
  /// 0 = always the far side. Measured (docs/BASELINES.md): 0 leaves 5% of
  /// 5-agent and 18% of 10-agent evaluation episodes deadlocked, 0.5 none.
  double roundabout_share = 0.5;
  DriveConfig drive;

  /// Throws ConfigError naming `context`.field on the first bad field.
  void validate(const std::string& context = "orca") const;
};

/// Reads an `orca` mapping strictly, then validates.
OrcaConfig orca_config_from_yaml(FieldReader& reader);

class OrcaPolicy final : public ObservationPolicy {
 public:
  /// Validates `config` against the scenario (throws ConfigError). Cylinders
  /// are given their own radius when the observation carries it
  /// (observation.obstacle_radius), else the largest radius of
  /// scenario.arena.obstacles (0.1 m if none).
  OrcaPolicy(const ScenarioConfig& scenario, const OrcaConfig& config = {});
  std::string name() const override { return "orca"; }
  std::array<float, 2> act_one(const ObservationView& observation) override;
  const OrcaConfig& config() const { return config_; }
  /// The holonomic velocity ORCA chooses for one observation (robot frame, m/s).
  Vec2 holonomic_velocity(const ObservationView& observation);

 private:
  /// The disc ORCA avoids for a cylinder of `radius` metres (beside the robot's
  /// own agent_radius_): its body or `danger_distance` (to its centre),
  /// whichever is larger, plus the margin.
  double disc_radius(double radius, double danger_distance) const;

  ScenarioConfig scenario_;
  OrcaConfig config_;
  double agent_radius_ = 0.05;
  double disc_radius_ = 0.12;
  std::vector<OrcaNeighbour> neighbours_;
  std::vector<OrcaDisc> discs_;
  std::vector<OrcaWall> walls_;
  OrcaWorkspace workspace_;
};

}  // namespace mact::common
