#pragma once
/// Decodes ONE observation vector (built by common/sim/observation.h) back into
/// robot-frame quantities in metres, metres per second and radians, so that the
/// classical planners read exactly the numbers the learned policies see (and
/// the gateway can run any policy through the one observation builder).
///
/// Robot frame: x along the heading, y to the left. A view does not own the
/// floats; it is a cheap value (a spec reference and a pointer).

#include <optional>

#include "common/sim/observation.h"
#include "common/sim/types.h"

namespace mact::common {

class ObservationView {
 public:
  /// `obs` points at spec.dim() floats; both must outlive the view.
  ObservationView(const ObservationSpec& spec, const float* obs) : spec_(spec), obs_(obs) {}

  const ObservationSpec& spec() const { return spec_; }

  /// Goal vector, robot frame, metres (not clipped).
  Vec2 goal() const;
  /// |goal()|, metres.
  double goal_distance() const;
  /// Own position, world frame, metres.
  Vec2 position() const;
  /// Own heading, world frame, radians in (-pi, pi].
  double heading() const;
  /// Forward speed along the heading, metres per second.
  double v() const;
  /// Yaw rate, radians per second, counter-clockwise positive.
  double omega() const;
  /// Own velocity in the robot frame as the observation carries it: (v, 0), m/s.
  Vec2 own_velocity() const { return {v(), 0.0}; }

  /// Number of neighbour slots K.
  int max_neighbours() const { return spec_.max_neighbours; }
  /// Slot k in [0, K) holds a neighbour (slots are nearest first, present ones first).
  bool neighbour_present(int k) const;
  /// Neighbour centre relative to the own centre, robot frame, metres.
  Vec2 neighbour_position(int k) const;
  /// Neighbour velocity minus own velocity, robot frame, metres per second.
  Vec2 neighbour_relative_velocity(int k) const;
  /// Neighbour velocity, robot frame, m/s: relative velocity + own_velocity().
  Vec2 neighbour_velocity(int k) const;

  /// Number of obstacle slots M.
  int max_obstacles() const { return spec_.max_obstacles; }
  bool obstacle_present(int k) const;
  /// Cylinder centre relative to the own centre, robot frame, metres.
  Vec2 obstacle_position(int k) const;
  /// Cylinder radius, metres, when the spec carries it (obstacle_radius).
  std::optional<double> obstacle_radius(int k) const;

  /// Centre distance to wall k (0: x=+h, 1: x=-h, 2: y=+h, 3: y=-h), metres,
  /// clipped at the perception range.
  double wall_distance(int k) const;
  /// The wall is observed (distance below the perception range).
  bool wall_in_range(int k) const;
  /// Unit vector from the robot towards wall k (its outward normal), robot frame.
  Vec2 wall_direction(int k) const;

  /// A world-frame vector rotated into the robot frame.
  Vec2 to_robot_frame(Vec2 world) const;

 private:
  /// Obstacle slot k's first float (checks k).
  const float* obstacle_slot(int k) const;

  const ObservationSpec& spec_;
  const float* obs_;
};

}  // namespace mact::common
