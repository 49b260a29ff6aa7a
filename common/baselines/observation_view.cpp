#include "common/baselines/observation_view.h"

#include <cmath>

#include "common/check.h"

namespace mact::common {

namespace {

constexpr double kWallDirections[4][2] = {{1.0, 0.0}, {-1.0, 0.0}, {0.0, 1.0}, {0.0, -1.0}};

}  // namespace

Vec2 ObservationView::goal() const {
  const float* g = obs_ + spec_.goal_offset();
  return {g[0] * spec_.goal_scale, g[1] * spec_.goal_scale};
}

double ObservationView::goal_distance() const {
  const Vec2 g = goal();
  return std::hypot(g.x, g.y);
}

Vec2 ObservationView::position() const {
  const float* f = obs_ + spec_.self_offset();
  return {f[0] * spec_.position_scale, f[1] * spec_.position_scale};
}

double ObservationView::heading() const {
  const float* f = obs_ + spec_.self_offset();
  return std::atan2(static_cast<double>(f[3]), static_cast<double>(f[2]));
}

double ObservationView::v() const { return obs_[spec_.self_offset() + 4] * spec_.speed_scale; }

double ObservationView::omega() const {
  return obs_[spec_.self_offset() + 5] * spec_.turn_rate_scale;
}

bool ObservationView::neighbour_present(int k) const {
  MACT_CHECK(k >= 0 && k < spec_.max_neighbours) << "neighbour slot " << k;
  return obs_[spec_.neighbour_offset() + ObservationSpec::kNeighbourFeatures * k + 4] > 0.5F;
}

Vec2 ObservationView::neighbour_position(int k) const {
  MACT_CHECK(k >= 0 && k < spec_.max_neighbours) << "neighbour slot " << k;
  const float* slot = obs_ + spec_.neighbour_offset() + ObservationSpec::kNeighbourFeatures * k;
  return {slot[0] * spec_.perception_range, slot[1] * spec_.perception_range};
}

Vec2 ObservationView::neighbour_relative_velocity(int k) const {
  MACT_CHECK(k >= 0 && k < spec_.max_neighbours) << "neighbour slot " << k;
  const float* slot = obs_ + spec_.neighbour_offset() + ObservationSpec::kNeighbourFeatures * k;
  return {slot[2] * spec_.relative_speed_scale, slot[3] * spec_.relative_speed_scale};
}

Vec2 ObservationView::neighbour_velocity(int k) const {
  const Vec2 relative = neighbour_relative_velocity(k);
  return {relative.x + v(), relative.y};
}

const float* ObservationView::obstacle_slot(int k) const {
  MACT_CHECK(k >= 0 && k < spec_.max_obstacles) << "obstacle slot " << k;
  return obs_ + spec_.obstacle_offset() + spec_.obstacle_features() * k;
}

bool ObservationView::obstacle_present(int k) const {
  return obstacle_slot(k)[spec_.obstacle_features() - 1] > 0.5F;  // presence is the slot's last float
}

Vec2 ObservationView::obstacle_position(int k) const {
  const float* slot = obstacle_slot(k);
  return {slot[0] * spec_.perception_range, slot[1] * spec_.perception_range};
}

std::optional<double> ObservationView::obstacle_radius(int k) const {
  const float* slot = obstacle_slot(k);
  if (!spec_.obstacle_radius) return std::nullopt;
  return slot[2] * spec_.perception_range;
}

double ObservationView::wall_distance(int k) const {
  MACT_CHECK(k >= 0 && k < ObservationSpec::kWallFeatures) << "wall " << k;
  return obs_[spec_.wall_offset() + k] * spec_.perception_range;
}

bool ObservationView::wall_in_range(int k) const {
  MACT_CHECK(k >= 0 && k < ObservationSpec::kWallFeatures) << "wall " << k;
  return obs_[spec_.wall_offset() + k] < 1.0F;
}

Vec2 ObservationView::wall_direction(int k) const {
  MACT_CHECK(k >= 0 && k < ObservationSpec::kWallFeatures) << "wall " << k;
  return to_robot_frame({kWallDirections[k][0], kWallDirections[k][1]});
}

Vec2 ObservationView::to_robot_frame(Vec2 world) const {
  const float* f = obs_ + spec_.self_offset();
  const double c = f[2];
  const double s = f[3];
  return {c * world.x + s * world.y, -s * world.x + c * world.y};
}

}  // namespace mact::common
