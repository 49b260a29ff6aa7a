#include "common/sim/scenario_config.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <sstream>

#include "common/sim/layout.h"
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

const char* to_string(StartLayout layout) {
  switch (layout) {
    case StartLayout::kCircle:
      return "circle";
    case StartLayout::kPairs:
      return "pairs";
    case StartLayout::kSwap:
      return "swap";
  }
  return "?";
}

StartLayout parse_start_layout(const std::string& text, const std::string& field) {
  if (text == "circle") return StartLayout::kCircle;
  if (text == "pairs") return StartLayout::kPairs;
  if (text == "swap") return StartLayout::kSwap;
  throw ConfigError(field + " = '" + text + "': must be 'circle', 'pairs' or 'swap'");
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

std::string describe_arena(const ScenarioConfig& config) {
  std::ostringstream text;
  const char* jitter = config.starts.jitter ? " (jitter)" : " (no jitter)";
  const RandomArenaConfig& r = config.arena.random;
  if (!r.enabled) {
    text << "fixed arena: " << config.arena.obstacles.size() << " cylinders, circle crossing" << jitter;
    return text.str();
  }
  text << "random arenas: ";
  if (r.max_agents > 0) text << r.min_agents << "-" << r.max_agents << " robots, ";
  text << r.min_obstacles << "-" << r.max_obstacles << " cylinders of "
       << r.min_obstacle_radius << "-" << r.max_obstacle_radius << " m, layouts ";
  for (std::size_t k = 0; k < r.layouts.size(); ++k) {
    text << (k > 0 ? "+" : "") << to_string(r.layouts[k]);
  }
  text << jitter;
  return text.str();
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

std::string range_text(double lo, double hi) {
  std::ostringstream text;
  text << "[" << lo << ", " << hi << "]";
  return text.str();
}

// Throws ConfigError "arena.random.<field> = <value>: must be <what>".
void random_error(const std::string& field, const std::string& value, const std::string& what) {
  throw ConfigError("arena.random." + field + " = " + value + ": must be " + what);
}

// Seeds of the trial draws validate() makes of a random arena (any fixed
// numbers: they only probe whether the ranges fit).
constexpr std::uint64_t kTrialSeedBase = 0x4C41594F5554ULL;  // "LAYOUT"
constexpr int kTrialDraws = 16;

void validate_random_arena(const ScenarioConfig& config) {
  const RandomArenaConfig& r = config.arena.random;
  const std::string context = "arena.random";
  const double h = config.arena.half_size;
  if (r.min_obstacles < 0 || r.max_obstacles > 64 || r.min_obstacles > r.max_obstacles) {
    random_error("obstacles", range_text(r.min_obstacles, r.max_obstacles),
                 "a count range [min, max] with 0 <= min <= max <= 64");
  }
  if (!(std::isfinite(r.min_obstacle_radius) && std::isfinite(r.max_obstacle_radius) &&
        r.min_obstacle_radius > 0.0 && r.min_obstacle_radius <= r.max_obstacle_radius)) {
    random_error("obstacle_radius", range_text(r.min_obstacle_radius, r.max_obstacle_radius),
                 "a radius range [min, max] in metres with 0 < min <= max");
  }
  require(std::isfinite(r.wall_margin) &&
              r.wall_margin > config.agents.radius + config.danger.wall_contact_margin,
          context, "wall_margin", r.wall_margin,
          "> agents.radius + danger.wall_contact_margin (a start must not touch a wall)");
  require(r.wall_margin < h, context, "wall_margin", r.wall_margin, "< arena.half_size");
  require_non_negative(context, "obstacle_gap", r.obstacle_gap);
  require_non_negative(context, "clearance_margin", r.clearance_margin);
  require_int_in_range(context, "max_tries", r.max_tries, 1, 1000000);
  const bool agents_unset = r.min_agents == 0 && r.max_agents == 0;
  if (!agents_unset && !(r.min_agents >= 1 && r.min_agents <= r.max_agents &&
                         r.max_agents <= config.agents.num_agents)) {
    random_error("agents", range_text(r.min_agents, r.max_agents),
                 "a count range [min, max] with 1 <= min <= max <= agents.num_agents (" +
                     std::to_string(config.agents.num_agents) + ", the arena's robots)");
  }
  if (r.layouts.empty()) {
    throw ConfigError("arena.random.layouts = []: must name at least one of circle, pairs, swap");
  }
  const double half = h - r.wall_margin;  // the placement square of pairs/swap points
  if (r.max_obstacles > 0 && !(r.max_obstacle_radius < half)) {
    random_error("obstacle_radius", range_text(r.min_obstacle_radius, r.max_obstacle_radius),
                 "such that a cylinder of the largest radius fits inside the walls with "
                 "arena.random.wall_margin (max < arena.half_size - wall_margin = " +
                     std::to_string(half) + " m)");
  }
  const bool points = std::any_of(r.layouts.begin(), r.layouts.end(),
                                  [](StartLayout l) { return l != StartLayout::kCircle; });
  const double area = 4.0 * half * half;
  if (points) {
    require(std::isfinite(r.min_start_goal_distance) && r.min_start_goal_distance > 0.0 &&
                r.min_start_goal_distance <= 2.0 * half,
            context, "min_start_goal_distance", r.min_start_goal_distance,
            "in (0, 2 (arena.half_size - wall_margin)] metres (the side of the placement square)");
    // Random sequential packing of discs jams at about 55% of the area: 2N
    // points each owning a disc of diameter agent_distance + margin must stay
    // well below it.
    const double spacing = config.danger.agent_distance + r.clearance_margin;
    const double covered = 2.0 * config.agents.num_agents * std::numbers::pi * 0.25 * spacing * spacing;
    require(covered <= 0.4 * area, "agents", "num_agents", config.agents.num_agents,
            "small enough that the pairs/swap starts and goals fit the placement square "
            "(2 N discs of diameter danger.agent_distance + arena.random.clearance_margin cover at "
            "most 40% of it)");
  }
  const double owned = r.max_obstacle_radius + 0.5 * r.obstacle_gap;
  const double cylinders = r.max_obstacles * std::numbers::pi * owned * owned;
  if (cylinders > 0.4 * area) {
    random_error("obstacles", range_text(r.min_obstacles, r.max_obstacles),
                 "few enough that the largest cylinders (each with half of obstacle_gap around "
                 "it) cover at most 40% of the placement square");
  }
  // The packing bounds are necessary, not sufficient: draw a few arenas and
  // refuse ranges that already need a fallback there.
  for (int k = 0; k < kTrialDraws; ++k) {
    Rng rng(derive_seed(kTrialSeedBase, static_cast<std::uint64_t>(k)));
    const RandomLayout layout = draw_random_layout(config, rng);
    if (layout.fell_back_to_circle) {
      random_error("min_start_goal_distance", std::to_string(r.min_start_goal_distance),
                   "small enough (with agents.num_agents and wall_margin) that pairs/swap starts "
                   "and goals can be placed: a trial draw found no place in max_tries attempts");
    }
    if (static_cast<int>(layout.obstacles.size()) < layout.drawn_obstacles) {
      random_error("obstacles", range_text(r.min_obstacles, r.max_obstacles),
                   "few enough (with obstacle_radius, obstacle_gap, clearance_margin) to be placed: "
                   "a trial draw placed only " + std::to_string(layout.obstacles.size()) + " of " +
                       std::to_string(layout.drawn_obstacles) + " cylinders in max_tries draws each");
    }
  }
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
  require_in_range("reward", "terminal_arrival_bonus", reward.terminal_arrival_bonus, 0.0, 1e6);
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

  // Safety filter.
  require_in_range("safety_filter", "margin", safety_filter.margin, 0.0, 1.0);
  require(safety_filter.gain > 0.0 && safety_filter.gain <= 1.0, "safety_filter", "gain", safety_filter.gain,
          "in (0, 1]");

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
  // Last: the trial draws need every other field valid.
  if (arena.random.enabled) validate_random_arena(*this);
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

// Reads `key: [min, max]` into lo and hi (left as they are when absent).
template <typename T>
void read_range(FieldReader& reader, const std::string& key, T& lo, T& hi) {
  if (!reader.has(key)) {
    reader.raw(key);
    return;
  }
  std::vector<T> range;
  reader.read(key, range);
  if (range.size() != 2) {
    throw ConfigError(reader.context() + "." + key + ": expected a list [min, max] of 2 values, got " +
                      std::to_string(range.size()));
  }
  lo = range[0];
  hi = range[1];
}

void read_random_arena(FieldReader& arena, RandomArenaConfig& random) {
  FieldReader reader = arena.child("random");
  reader.read("enabled", random.enabled);
  read_range(reader, "obstacles", random.min_obstacles, random.max_obstacles);
  read_range(reader, "obstacle_radius", random.min_obstacle_radius, random.max_obstacle_radius);
  read_range(reader, "agents", random.min_agents, random.max_agents);
  reader.read("wall_margin", random.wall_margin);
  reader.read("obstacle_gap", random.obstacle_gap);
  reader.read("clearance_margin", random.clearance_margin);
  if (reader.has("layouts")) {
    std::vector<std::string> names;
    reader.read("layouts", names);
    random.layouts.clear();
    for (std::size_t k = 0; k < names.size(); ++k) {
      random.layouts.push_back(parse_start_layout(
          names[k], reader.context() + ".layouts[" + std::to_string(k) + "]"));
    }
  } else {
    reader.raw("layouts");
  }
  reader.read("min_start_goal_distance", random.min_start_goal_distance);
  reader.read("max_tries", random.max_tries);
  reader.finish();
}

}  // namespace

ScenarioConfig scenario_config_from_yaml(const YAML::Node& node, const std::string& context) {
  ScenarioConfig config;
  FieldReader root(node, context);

  FieldReader arena = root.child("arena");
  arena.read("half_size", config.arena.half_size);
  read_obstacles(arena, config.arena.obstacles);
  read_random_arena(arena, config.arena.random);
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
  reward.read("terminal_arrival_bonus", config.reward.terminal_arrival_bonus);
  reward.finish();

  FieldReader observation = root.child("observation");
  observation.read("perception_range", config.observation.perception_range);
  observation.read("max_neighbours", config.observation.max_neighbours);
  observation.read("max_obstacles", config.observation.max_obstacles);
  observation.read("goal_scale", config.observation.goal_scale);
  observation.read("goal_distance_clip", config.observation.goal_distance_clip);
  observation.read("near_goal_radius", config.observation.near_goal_radius);
  observation.read("obstacle_radius", config.observation.obstacle_radius);
  observation.finish();

  FieldReader physics = root.child("physics");
  physics.read("velocity_iterations", config.physics.velocity_iterations);
  physics.read("position_iterations", config.physics.position_iterations);
  physics.finish();

  FieldReader safety = root.child("safety_filter");
  safety.read("enabled", config.safety_filter.enabled);
  safety.read("margin", config.safety_filter.margin);
  safety.read("gain", config.safety_filter.gain);
  safety.finish();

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
