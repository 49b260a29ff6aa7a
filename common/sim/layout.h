#pragma once
/// Episode layouts: where the agents start, where their goals are and, for a
/// random arena (ArenaConfig::random), where the cylinders stand. Pure
/// functions of the config and a seeded Rng; the Arena calls them in reset().
///
///   Rng rng(seed);
///   const RandomLayout layout = draw_random_layout(config, rng);  // config.arena.random.enabled
///   // layout.obstacles, layout.starts[i], layout.goals[i], layout.heading_offsets[i]
///
/// The same config and seed give the same layout bit for bit on every
/// standard library: draws use the engine's raw 64-bit output, never a
/// std:: distribution.

#include <vector>

#include "common/sim/scenario_config.h"
#include "common/sim/types.h"
#include "common/util/rng.h"

namespace mact::common {

/// Starts, goals and initial heading offsets of one episode, metres and radians.
struct StartsAndGoals {
  std::vector<Vec2> starts;
  std::vector<Vec2> goals;
  /// Initial heading minus the start-to-goal direction, radians.
  std::vector<double> heading_offsets;
};

/// The circle crossing (StartLayout::kCircle): agent i starts at angle
/// 2 pi i / N on starts.circle_radius, its goal antipodal; with starts.jitter,
/// five draws per agent (start angle, start radius, goal angle, goal radius,
/// heading), in that order. The fixed arena's layout since the first version.
StartsAndGoals draw_circle_starts(const ScenarioConfig& config, Rng& rng);
/// The same for `num_agents` robots on the circle (1 <= num_agents; an
/// episode of a random arena with fewer robots than config.agents.num_agents).
StartsAndGoals draw_circle_starts(const ScenarioConfig& config, int num_agents, Rng& rng);

/// One episode of a random arena.
struct RandomLayout {
  StartLayout kind = StartLayout::kCircle;
  std::vector<Obstacle> obstacles;
  /// The robots taking part, agents.starts.size() of them: config.agents.num_agents,
  /// or the count drawn from arena.random.agents.
  StartsAndGoals agents;
  /// The cylinder count drawn; obstacles.size() is smaller only when a
  /// cylinder found no place in max_tries draws and was left out.
  int drawn_obstacles = 0;
  /// The pairs/swap start-goal set found no place in max_tries attempts and
  /// the circle layout was used instead (kind is then kCircle).
  bool fell_back_to_circle = false;
};

/// Draws one random episode as RandomArenaConfig documents: the robot count
/// (only when arena.random.agents is a range of more than one), the layout
/// kind, then the starts and goals, then the cylinders. Precondition:
/// config.arena.random.enabled and the config validated (or being validated).
RandomLayout draw_random_layout(const ScenarioConfig& config, Rng& rng);

}  // namespace mact::common
