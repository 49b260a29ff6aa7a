#include "common/sim/scenario_config.h"

#include <cmath>
#include <numbers>
#include <sstream>

#include "common/util/config_error.h"

namespace mact::common {

const char* to_string(ArrivalMode mode) {
  return mode == ArrivalMode::kStop ? "stop" : "continue";
}

ArrivalMode parse_arrival_mode(const std::string& text, const std::string& field) {
  if (text == "stop") return ArrivalMode::kStop;
  if (text == "continue") return ArrivalMode::kContinue;
  throw ConfigError(field + " = '" + text + "': must be 'stop' or 'continue'");
}

std::vector<Obstacle> default_obstacle_layout() {
  return {
      {0.0, 0.0, 0.10},
      {0.45, 0.20, 0.10},
      {-0.45, -0.20, 0.10},
      {0.20, -0.45, 0.10},
      {-0.20, 0.45, 0.10},
  };
}

int ScenarioConfig::min_steps_for(double distance) const {
  return static_cast<int>(std::ceil(distance / (agents.v_max * episode.dt)));
}

namespace {

void require_int_in_range(const std::string& context, const std::string& field, int value, int lo,
                          int hi) {
  std::ostringstream what;
  what << "an integer in [" << lo << ", " << hi << "]";
  require(value >= lo && value <= hi, context, field, value, what.str());
}

}  // namespace

void ScenarioConfig::validate() const {
  // Arena.
  require_in_range("arena", "half_size", arena.half_size, 0.1, 100.0);
  for (std::size_t k = 0; k < arena.obstacles.size(); ++k) {
    const Obstacle& o = arena.obstacles[k];
    const std::string name = "arena.obstacles[" + std::to_string(k) + "]";
    require_in_range(name, "x", o.x, -arena.half_size, arena.half_size);
    require_in_range(name, "y", o.y, -arena.half_size, arena.half_size);
    require_positive(name, "radius", o.radius);
  }
  // Agents.
  require_int_in_range("agents", "num_agents", agents.num_agents, 1, 64);
  require_positive("agents", "radius", agents.radius);
  require(agents.radius < 0.25 * arena.half_size, "agents", "radius", agents.radius,
          "smaller than a quarter of arena.half_size");
  require_positive("agents", "v_max", agents.v_max);
  require_positive("agents", "wheel_radius", agents.wheel_radius);
  require_positive("agents", "axle_length", agents.axle_length);
  // Episode.
  require_positive("episode", "dt", episode.dt);
  require(episode.dt <= 1.0, "episode", "dt", episode.dt, "at most 1 s");
  require_int_in_range("episode", "max_steps", episode.max_steps, 1, 10000000);
  require_positive("episode", "arrival_radius", episode.arrival_radius);
  if (episode.free_running && episode.arrival_mode != ArrivalMode::kContinue) {
    throw ConfigError("episode.free_running = true: needs episode.arrival_mode = 'continue', not '" +
                      std::string(to_string(episode.arrival_mode)) + "'");
  }
  // Danger.
  require_positive("danger", "agent_distance", danger.agent_distance);
  require_positive("danger", "obstacle_distance", danger.obstacle_distance);
  require(danger.obstacle_distance > DangerConfig::kReferenceObstacleRadius, "danger", "obstacle_distance",
          danger.obstacle_distance, "> 0.10 m (the centre distance to a 0.10 m cylinder: outside it)");
  require_non_negative("danger", "wall_contact_margin", danger.wall_contact_margin);
  // Reward.
  require_in_range("reward", "w_goal", reward.w_goal, 0.0, 1e6);
  require_in_range("reward", "r_arrival", reward.r_arrival, -1e6, 1e6);
  require_in_range("reward", "c_collision", reward.c_collision, -1e6, 0.0);
  require_in_range("reward", "c_proximity", reward.c_proximity, -1e6, 0.0);
  require_in_range("reward", "proximity_margin", reward.proximity_margin, 0.0, 10.0);
  require(reward.c_proximity == 0.0 || reward.proximity_margin > 0.0, "reward", "proximity_margin",
          reward.proximity_margin, "> 0 when reward.c_proximity is not 0");
  // Observation.
  require_positive("observation", "perception_range", observation.perception_range);
  require_int_in_range("observation", "max_neighbours", observation.max_neighbours, 0, 32);
  require_int_in_range("observation", "max_obstacles", observation.max_obstacles, 0, 32);
  require_positive("observation", "goal_scale", observation.goal_scale);
  require_positive("observation", "goal_distance_clip", observation.goal_distance_clip);
  require_positive("observation", "near_goal_radius", observation.near_goal_radius);
  // Physics.
  require_int_in_range("physics", "velocity_iterations", physics.velocity_iterations, 1, 50);
  require_int_in_range("physics", "position_iterations", physics.position_iterations, 1, 50);

  // Starts, and the geometry that makes an episode well posed.
  require_positive("starts", "circle_radius", starts.circle_radius);
  require_in_range("starts", "angle_jitter", starts.angle_jitter, 0.0, std::numbers::pi);
  require_non_negative("starts", "radius_jitter", starts.radius_jitter);
  require_in_range("starts", "heading_jitter", starts.heading_jitter, 0.0, std::numbers::pi);
  const double angle_jitter = starts.jitter ? starts.angle_jitter : 0.0;
  const double radius_jitter = starts.jitter ? starts.radius_jitter : 0.0;
  require(radius_jitter < starts.circle_radius, "starts", "radius_jitter", starts.radius_jitter,
          "smaller than starts.circle_radius");
  const double outer = starts.circle_radius + radius_jitter;
  require(outer + agents.radius + danger.wall_contact_margin < arena.half_size, "starts",
          "circle_radius", starts.circle_radius,
          "such that circle_radius + radius_jitter + agents.radius stays clear of the walls "
          "(arena.half_size)");
  if (agents.num_agents > 1) {
    // Neighbouring starts (and goals) must not begin in danger of each other,
    // in the worst case of the jitter.
    constexpr double kSpacingMargin = 0.02;
    const double half_gap = std::numbers::pi / agents.num_agents - angle_jitter;
    const double chord = half_gap > 0.0
                             ? 2.0 * (starts.circle_radius - radius_jitter) * std::sin(half_gap)
                             : 0.0;
    std::ostringstream what;
    what << "small enough that neighbouring starts on the " << starts.circle_radius
         << " m circle are more than danger.agent_distance + " << kSpacingMargin
         << " m apart (worst-case chord " << chord << " m)";
    require(chord > danger.agent_distance + kSpacingMargin, "agents", "num_agents",
            agents.num_agents, what.str());
  }
  for (std::size_t k = 0; k < arena.obstacles.size(); ++k) {
    const Obstacle& o = arena.obstacles[k];
    const double centre_distance = std::hypot(o.x, o.y);
    const double gap = std::abs(centre_distance - starts.circle_radius);
    // Obstacle danger is a centre distance that includes the radius; the
    // body must fit too.
    const double needed =
        std::max(danger.obstacle_danger_distance(o.radius), o.radius + agents.radius) + radius_jitter;
    require(gap > needed, "arena.obstacles[" + std::to_string(k) + "]", "radius", o.radius,
            "such that the cylinder is clear of the start/goal circle (centre " +
                std::to_string(centre_distance) + " m from the origin, gap " +
                std::to_string(gap) + " m, needs > " + std::to_string(needed) + " m)");
    require(std::max(std::abs(o.x), std::abs(o.y)) + o.radius < arena.half_size,
            "arena.obstacles[" + std::to_string(k) + "]", "radius", o.radius,
            "such that the cylinder lies inside the walls");
  }
}

namespace {

void read_obstacles(FieldReader& parent, std::vector<Obstacle>& obstacles) {
  if (!parent.has("obstacles")) {
    parent.raw("obstacles");
    return;
  }
  const YAML::Node list = parent.raw("obstacles");
  const std::string context = parent.context() + ".obstacles";
  if (!list.IsSequence() && !list.IsNull()) {
    throw ConfigError(context + ": expected a list of {x, y, radius}");
  }
  obstacles.clear();
  for (std::size_t k = 0; k < list.size(); ++k) {
    FieldReader item(list[k], context + "[" + std::to_string(k) + "]");
    Obstacle o;
    item.read("x", o.x);
    item.read("y", o.y);
    item.read("radius", o.radius);
    item.finish();
    obstacles.push_back(o);
  }
}

}  // namespace

ScenarioConfig scenario_config_from_yaml(const YAML::Node& node, const std::string& context) {
  ScenarioConfig config;
  FieldReader root(node, context);

  FieldReader arena = root.child("arena");
  arena.read("half_size", config.arena.half_size);
  read_obstacles(arena, config.arena.obstacles);
  arena.finish();

  FieldReader agents = root.child("agents");
  agents.read("num_agents", config.agents.num_agents);
  agents.read("radius", config.agents.radius);
  agents.read("v_max", config.agents.v_max);
  agents.read("wheel_radius", config.agents.wheel_radius);
  agents.read("axle_length", config.agents.axle_length);
  agents.finish();

  FieldReader starts = root.child("starts");
  starts.read("circle_radius", config.starts.circle_radius);
  starts.read("jitter", config.starts.jitter);
  starts.read("angle_jitter", config.starts.angle_jitter);
  starts.read("radius_jitter", config.starts.radius_jitter);
  starts.read("heading_jitter", config.starts.heading_jitter);
  starts.finish();

  FieldReader episode = root.child("episode");
  episode.read("dt", config.episode.dt);
  episode.read("max_steps", config.episode.max_steps);
  episode.read("arrival_radius", config.episode.arrival_radius);
  std::string mode = to_string(config.episode.arrival_mode);
  episode.read("arrival_mode", mode);
  config.episode.arrival_mode = parse_arrival_mode(mode, episode.context() + ".arrival_mode");
  episode.read("arrival_terminal", config.episode.arrival_terminal);
  episode.finish();

  FieldReader danger = root.child("danger");
  danger.read("agent_distance", config.danger.agent_distance);
  danger.read("obstacle_distance", config.danger.obstacle_distance);
  danger.read("wall_contact_margin", config.danger.wall_contact_margin);
  danger.finish();

  FieldReader reward = root.child("reward");
  reward.read("w_goal", config.reward.w_goal);
  reward.read("r_arrival", config.reward.r_arrival);
  reward.read("c_collision", config.reward.c_collision);
  reward.read("c_proximity", config.reward.c_proximity);
  reward.read("proximity_margin", config.reward.proximity_margin);
  reward.read("proximity_obstacles", config.reward.proximity_obstacles);
  reward.finish();

  FieldReader observation = root.child("observation");
  observation.read("perception_range", config.observation.perception_range);
  observation.read("max_neighbours", config.observation.max_neighbours);
  observation.read("max_obstacles", config.observation.max_obstacles);
  observation.read("goal_scale", config.observation.goal_scale);
  observation.read("goal_distance_clip", config.observation.goal_distance_clip);
  observation.read("near_goal_radius", config.observation.near_goal_radius);
  observation.finish();

  FieldReader physics = root.child("physics");
  physics.read("velocity_iterations", config.physics.velocity_iterations);
  physics.read("position_iterations", config.physics.position_iterations);
  physics.finish();

  root.finish();
  try {
    config.validate();
  } catch (const ConfigError& e) {
    throw ConfigError(context + ": " + e.what());
  }
  return config;
}

ScenarioConfig load_scenario_config(const std::string& path) {
  return scenario_config_from_yaml(load_yaml_file(path), path);
}

}  // namespace mact::common
