#include "common/sim/observation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>

#include "common/check.h"

namespace mact::common {

namespace {

class Fnv1a64 {
 public:
  void add_bytes(const void* data, std::size_t size) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i) {
      state_ ^= bytes[i];
      state_ *= 0x100000001B3ULL;
    }
  }
  void add(std::int64_t value) { add_bytes(&value, sizeof value); }
  void add(double value) { add_bytes(&value, sizeof value); }
  void add(const char* text) { add_bytes(text, std::strlen(text)); }
  std::uint64_t value() const { return state_; }

 private:
  std::uint64_t state_ = 0xCBF29CE484222325ULL;
};

// Writes the world vector (dx, dy) rotated into the robot frame.
inline void to_robot_frame(double c, double s, double dx, double dy, double& rx, double& ry) {
  rx = c * dx + s * dy;
  ry = -s * dx + c * dy;
}

struct Candidate {
  double distance;  ///< what ranks the candidate: squared centre distance, or surface distance
  int index;
};

// Keeps the `capacity` nearest candidates sorted by distance (ties by index,
// so the order is deterministic). Returns the new count.
inline int insert_nearest(Candidate* slots, int count, int capacity, Candidate candidate) {
  if (capacity == 0) return 0;
  auto closer = [](const Candidate& a, const Candidate& b) {
    return a.distance < b.distance || (a.distance == b.distance && a.index < b.index);
  };
  if (count == capacity) {
    if (!closer(candidate, slots[count - 1])) return count;
    --count;
  }
  int i = count;
  while (i > 0 && closer(candidate, slots[i - 1])) {
    slots[i] = slots[i - 1];
    --i;
  }
  slots[i] = candidate;
  return count + 1;
}

}  // namespace

std::uint64_t ObservationSpec::hash() const {
  Fnv1a64 h;
  h.add("mact.observation;goal6;self6;neighbour5xK;obstacle3xM;wall4;");
  h.add(static_cast<std::int64_t>(version));
  h.add(static_cast<std::int64_t>(max_neighbours));
  h.add(static_cast<std::int64_t>(max_obstacles));
  h.add(perception_range);
  h.add(goal_scale);
  h.add(goal_distance_clip);
  h.add(near_goal_radius);
  h.add(position_scale);
  h.add(speed_scale);
  h.add(turn_rate_scale);
  h.add(relative_speed_scale);
  h.add(static_cast<std::int64_t>(dim()));
  if (obstacle_radius) h.add("obstacle_radius;surface_ranked;");
  return h.value();
}

ObservationSpec make_observation_spec(const ScenarioConfig& config) {
  ObservationSpec spec;
  spec.max_neighbours = config.observation.max_neighbours;
  spec.max_obstacles = config.observation.max_obstacles;
  spec.perception_range = config.observation.perception_range;
  spec.goal_scale = config.observation.goal_scale;
  spec.goal_distance_clip = config.observation.goal_distance_clip;
  spec.near_goal_radius = config.observation.near_goal_radius;
  spec.position_scale = config.arena.half_size;
  spec.speed_scale = config.agents.v_max;
  spec.turn_rate_scale = config.omega_max();
  spec.relative_speed_scale = 2.0 * config.agents.v_max;
  spec.obstacle_radius = config.observation.obstacle_radius;
  return spec;
}

std::vector<float> slot_jump_limits(const ObservationSpec& spec, float position_jump) {
  std::vector<float> limits(static_cast<std::size_t>(spec.dim()),
                            std::numeric_limits<float>::infinity());
  auto slot = [&](int first, int features) {
    limits[static_cast<std::size_t>(first)] = position_jump;      // relative x
    limits[static_cast<std::size_t>(first + 1)] = position_jump;  // relative y
    limits[static_cast<std::size_t>(first + features - 1)] = 0.5f;  // presence
  };
  for (int k = 0; k < spec.max_neighbours; ++k) {
    slot(spec.neighbour_offset() + k * ObservationSpec::kNeighbourFeatures,
         ObservationSpec::kNeighbourFeatures);
  }
  for (int m = 0; m < spec.max_obstacles; ++m) {
    const int first = spec.obstacle_offset() + m * spec.obstacle_features();
    slot(first, spec.obstacle_features());
    if (spec.obstacle_radius) limits[static_cast<std::size_t>(first + 2)] = 0.0f;
  }
  return limits;
}

void build_observation(const ObservationSpec& spec, const ObservationInput& input, float* out) {
  MACT_CHECK(spec.max_neighbours >= 0 && spec.max_neighbours <= ObservationSpec::kMaxSlots)
      << "max_neighbours = " << spec.max_neighbours;
  MACT_CHECK(spec.max_obstacles >= 0 && spec.max_obstacles <= ObservationSpec::kMaxSlots)
      << "max_obstacles = " << spec.max_obstacles;
  const AgentKinematics& me = input.self;
  const double c = std::cos(me.heading);
  const double s = std::sin(me.heading);

  // Goal.
  {
    float* g = out + spec.goal_offset();
    const double dx = input.goal.x - me.x;
    const double dy = input.goal.y - me.y;
    double rx = 0.0;
    double ry = 0.0;
    to_robot_frame(c, s, dx, dy, rx, ry);
    const double d = std::hypot(dx, dy);
    g[0] = static_cast<float>(rx / spec.goal_scale);
    g[1] = static_cast<float>(ry / spec.goal_scale);
    g[2] = static_cast<float>(std::min(d, spec.goal_distance_clip) / spec.goal_scale);
    // The unit vector keeps the direction readable in the last centimetres,
    // where the goal vector itself is tiny.
    if (d > 1e-9) {
      g[3] = static_cast<float>(rx / d);
      g[4] = static_cast<float>(ry / d);
    } else {
      g[3] = 1.0F;
      g[4] = 0.0F;
    }
    g[5] = static_cast<float>(std::min(d, spec.near_goal_radius) / spec.near_goal_radius);
  }

  // Self.
  {
    float* f = out + spec.self_offset();
    f[0] = static_cast<float>(me.x / spec.position_scale);
    f[1] = static_cast<float>(me.y / spec.position_scale);
    f[2] = static_cast<float>(c);
    f[3] = static_cast<float>(s);
    f[4] = static_cast<float>(me.v / spec.speed_scale);
    f[5] = static_cast<float>(me.omega / spec.turn_rate_scale);
  }

  const double range = spec.perception_range;
  const double range_squared = range * range;

  // Neighbours.
  {
    std::array<Candidate, ObservationSpec::kMaxSlots> nearest;
    int count = 0;
    const int n = static_cast<int>(input.agents.size());
    for (int j = 0; j < n; ++j) {
      if (j == input.self_index) continue;
      const AgentKinematics& other = input.agents[j].kinematics;
      const double dx = other.x - me.x;
      const double dy = other.y - me.y;
      const double d2 = dx * dx + dy * dy;
      if (d2 > range_squared) continue;
      count = insert_nearest(nearest.data(), count, spec.max_neighbours, {d2, j});
    }
    float* f = out + spec.neighbour_offset();
    std::fill(f, f + ObservationSpec::kNeighbourFeatures * spec.max_neighbours, 0.0F);
    for (int k = 0; k < count; ++k) {
      const AgentKinematics& other = input.agents[nearest[k].index].kinematics;
      double rx = 0.0;
      double ry = 0.0;
      double rvx = 0.0;
      double rvy = 0.0;
      to_robot_frame(c, s, other.x - me.x, other.y - me.y, rx, ry);
      to_robot_frame(c, s, other.vx - me.vx, other.vy - me.vy, rvx, rvy);
      float* slot = f + ObservationSpec::kNeighbourFeatures * k;
      slot[0] = static_cast<float>(rx / range);
      slot[1] = static_cast<float>(ry / range);
      slot[2] = static_cast<float>(rvx / spec.relative_speed_scale);
      slot[3] = static_cast<float>(rvy / spec.relative_speed_scale);
      slot[4] = 1.0F;
    }
  }

  // Obstacles: by centre distance, as the paper's danger threshold is defined;
  // with the radius feature by surface distance, as the radius-following one.
  {
    std::array<Candidate, ObservationSpec::kMaxSlots> nearest;
    int count = 0;
    const int n = static_cast<int>(input.obstacles.size());
    for (int j = 0; j < n; ++j) {
      const Obstacle& o = input.obstacles[j];
      const double dx = o.x - me.x;
      const double dy = o.y - me.y;
      const double d2 = dx * dx + dy * dy;
      if (spec.obstacle_radius) {
        const double surface = std::sqrt(d2) - o.radius;
        if (surface > range) continue;
        count = insert_nearest(nearest.data(), count, spec.max_obstacles, {surface, j});
        continue;
      }
      if (d2 > range_squared) continue;
      count = insert_nearest(nearest.data(), count, spec.max_obstacles, {d2, j});
    }
    const int features = spec.obstacle_features();
    float* f = out + spec.obstacle_offset();
    std::fill(f, f + features * spec.max_obstacles, 0.0F);
    for (int k = 0; k < count; ++k) {
      const Obstacle& o = input.obstacles[nearest[k].index];
      double rx = 0.0;
      double ry = 0.0;
      to_robot_frame(c, s, o.x - me.x, o.y - me.y, rx, ry);
      float* slot = f + features * k;
      slot[0] = static_cast<float>(rx / range);
      slot[1] = static_cast<float>(ry / range);
      if (spec.obstacle_radius) slot[2] = static_cast<float>(o.radius / range);
      slot[features - 1] = 1.0F;
    }
  }

  // Walls.
  {
    const double h = input.arena_half_size;
    const double distances[4] = {h - me.x, h + me.x, h - me.y, h + me.y};
    float* f = out + spec.wall_offset();
    for (int k = 0; k < 4; ++k) {
      f[k] = static_cast<float>(std::clamp(distances[k], 0.0, range) / range);
    }
  }
}

}  // namespace mact::common
