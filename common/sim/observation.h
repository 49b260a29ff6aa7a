#pragma once
/// The one observation builder, shared by the simulator and the real-robot
/// gateway so that a policy sees the same numbers in the lab as in training.
/// It works on plain structs (no Box2D) and writes a fixed-size float vector.
///
/// Layout (K = max_neighbours, M = max_obstacles; "robot frame" = x along the
/// heading, y to the left):
///
/// | index             | feature                                                       |
/// |-------------------|---------------------------------------------------------------|
/// | 0, 1              | goal vector, robot frame, / goal_scale                        |
/// | 2                 | goal distance min(d, goal_distance_clip) / goal_scale         |
/// | 3, 4              | goal bearing (cos, sin), robot frame ((1, 0) at d = 0)        |
/// | 5                 | near-goal feature min(d, near_goal_radius) / near_goal_radius |
/// | 6, 7              | own position x, y / arena_half_size                           |
/// | 8, 9              | heading (cos, sin), world frame                               |
/// | 10                | forward speed v / v_max                                       |
/// | 11                | yaw rate omega / omega_max                                    |
/// | 12 .. 12+5K-1     | K neighbours, nearest first: rel. position robot frame / range,|
/// |                   | rel. velocity robot frame / (2 v_max), presence (1 or 0)       |
/// | next 3M (4M)      | M obstacles, nearest first: rel. position robot frame / range, |
/// |                   | (with obstacle_radius: radius / range,) presence               |
/// | last 4            | wall distances of the centre to x=+h, x=-h, y=+h, y=-h,        |
/// |                   | min(distance, range) / range                                   |
///
/// Absent neighbour/obstacle slots are all zeros. "Within range" means centre
/// distance <= perception_range; "nearest" the smallest centre distance. With
/// ObservationSpec::obstacle_radius a cylinder is within range when its surface
/// is (centre distance - radius <= perception_range), "nearest" is the nearest
/// surface, and its slot holds its radius too, so that a policy can tell a
/// large cylinder from a small one (random arenas draw their radii).

#include <cstdint>
#include <span>
#include <vector>

#include "common/sim/scenario_config.h"
#include "common/sim/types.h"

namespace mact::common {

/// Everything that fixes the meaning of the observation vector. Its hash
/// travels with every policy, so a policy built for another spec is refused.
struct ObservationSpec {
  /// Bumped whenever the builder's layout or formulas change.
  static constexpr int kCurrentVersion = 1;
  static constexpr int kGoalFeatures = 6;
  static constexpr int kSelfFeatures = 6;
  static constexpr int kNeighbourFeatures = 5;
  /// Obstacle slot without / with the radius feature.
  static constexpr int kObstacleFeatures = 3;
  static constexpr int kObstacleFeaturesWithRadius = 4;
  static constexpr int kWallFeatures = 4;
  /// Upper bound on max_neighbours and max_obstacles (stack buffers in the builder).
  static constexpr int kMaxSlots = 32;

  int version = kCurrentVersion;
  int max_neighbours = 6;             ///< K
  int max_obstacles = 3;              ///< M
  double perception_range = 0.4;      ///< metres
  double goal_scale = 1.0;            ///< metres
  double goal_distance_clip = 2.0;    ///< metres
  double near_goal_radius = 0.2;      ///< metres
  double position_scale = 1.0;        ///< metres (the arena half size)
  double speed_scale = 0.14;          ///< metres per second (v_max)
  double turn_rate_scale = 5.3846;    ///< radians per second (omega_max)
  double relative_speed_scale = 0.28; ///< metres per second (2 v_max)
  /// Obstacle slots hold the radius and cylinders are ranked by surface
  /// distance (see the layout above). Off: the layout of every policy trained
  /// before it existed, with the same hash.
  bool obstacle_radius = false;

  /// Floats per obstacle slot; the presence flag is the slot's last float.
  int obstacle_features() const { return obstacle_radius ? kObstacleFeaturesWithRadius : kObstacleFeatures; }

  /// Number of floats per agent.
  int dim() const {
    return kGoalFeatures + kSelfFeatures + kNeighbourFeatures * max_neighbours +
           obstacle_features() * max_obstacles + kWallFeatures;
  }
  int goal_offset() const { return 0; }
  int self_offset() const { return kGoalFeatures; }
  int neighbour_offset() const { return kGoalFeatures + kSelfFeatures; }
  int obstacle_offset() const { return neighbour_offset() + kNeighbourFeatures * max_neighbours; }
  int wall_offset() const { return obstacle_offset() + obstacle_features() * max_obstacles; }

  /// FNV-1a 64 over every field, the dims and the layout description
  /// (obstacle_radius enters only when set, so older specs keep their hash).
  std::uint64_t hash() const;
};

/// The spec a scenario implies (K, M, range and scales from its fields).
ObservationSpec make_observation_spec(const ScenarioConfig& config);

/// Another agent as an observer sees it.
struct NeighbourState {
  AgentKinematics kinematics;
  /// Arrived agents (stopped, standing as obstacles) are observed like any
  /// other neighbour: their velocity is zero. The flag is informational and
  /// does not change the observation.
  bool arrived = false;
};

/// Inputs for one agent's observation. Spans are not owned.
struct ObservationInput {
  AgentKinematics self;
  Vec2 goal;
  /// Other agents; the entry at `self_index` (if >= 0) is skipped, so the
  /// simulator can pass all agents at once.
  std::span<const NeighbourState> agents;
  int self_index = -1;
  std::span<const Obstacle> obstacles;
  /// Walls at x, y = +-arena_half_size, metres.
  double arena_half_size = 1.0;
};

/// Per-feature limits on the change between two consecutive observations of
/// one agent under which every neighbour and obstacle slot still holds the
/// same object: position_jump (range units) on the slots' relative
/// positions, 0.5 on their presence flags (0 or 1), +infinity on every other
/// feature, except an obstacle slot's radius (with obstacle_radius), whose
/// limit is 0: a cylinder's radius never changes, so any change is another
/// cylinder. spec.dim() entries. Used by the learner's mixup guard.
std::vector<float> slot_jump_limits(const ObservationSpec& spec, float position_jump);

/// Writes spec.dim() floats to `out`. Allocation-free.
void build_observation(const ObservationSpec& spec, const ObservationInput& input, float* out);

}  // namespace mact::common
