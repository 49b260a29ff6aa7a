#include "common/sim/layout.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>

namespace mact::common {

namespace {

// Uniform in [0, 1) from the top 53 bits: unlike std::uniform_real_distribution
// this is the same on every standard library, so seeds mean the same everywhere.
double uniform01(Rng& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }
double uniform(Rng& rng, double lo, double hi) { return lo + (hi - lo) * uniform01(rng); }

double squared_distance(Vec2 a, Vec2 b) {
  const double dx = a.x - b.x;
  const double dy = a.y - b.y;
  return dx * dx + dy * dy;
}

// True when p is more than `distance` from every point of `points`.
bool clear_of(Vec2 p, const std::vector<Vec2>& points, double distance) {
  const double d2 = distance * distance;
  return std::all_of(points.begin(), points.end(),
                     [&](Vec2 q) { return squared_distance(p, q) > d2; });
}

// Draws a point uniform in the placement square (half side `half`) that is
// more than `spacing` from every point of `taken` and, when `partner` is
// given, at least `min_partner` from it; false when max_tries draws found none.
bool draw_point(Rng& rng, double half, const std::vector<Vec2>& taken, double spacing,
                const Vec2* partner, double min_partner, int max_tries, Vec2& out) {
  const double min_partner2 = min_partner * min_partner;
  for (int t = 0; t < max_tries; ++t) {
    const Vec2 p{uniform(rng, -half, half), uniform(rng, -half, half)};
    if (partner != nullptr && squared_distance(p, *partner) < min_partner2) continue;
    if (!clear_of(p, taken, spacing)) continue;
    out = p;
    return true;
  }
  return false;
}

// One attempt at a pairs or swap start-goal set; false if some point found no place.
bool draw_points(const ScenarioConfig& config, int num_agents, StartLayout kind, Rng& rng,
                 StartsAndGoals& out) {
  const RandomArenaConfig& r = config.arena.random;
  const auto n = static_cast<std::size_t>(num_agents);
  const double half = config.arena.half_size - r.wall_margin;
  const double spacing = config.danger.agent_distance + r.clearance_margin;
  out.starts.assign(n, Vec2{});
  out.goals.assign(n, Vec2{});
  std::vector<Vec2> starts;
  std::vector<Vec2> goals;
  starts.reserve(n);
  goals.reserve(n);
  std::size_t i = 0;
  if (kind == StartLayout::kSwap) {
    // Both points of a swap are a start and a goal: each must clear all.
    for (; i + 1 < n; i += 2) {
      Vec2 a;
      Vec2 b;
      if (!draw_point(rng, half, starts, spacing, nullptr, 0.0, r.max_tries, a)) return false;
      starts.push_back(a);
      if (!draw_point(rng, half, starts, spacing, &a, r.min_start_goal_distance, r.max_tries, b)) {
        return false;
      }
      starts.push_back(b);
      out.starts[i] = a;
      out.goals[i] = b;
      out.starts[i + 1] = b;
      out.goals[i + 1] = a;
    }
    goals = starts;
  }
  for (; i < n; ++i) {
    Vec2 s;
    Vec2 g;
    if (!draw_point(rng, half, starts, spacing, nullptr, 0.0, r.max_tries, s)) return false;
    if (!draw_point(rng, half, goals, spacing, &s, r.min_start_goal_distance, r.max_tries, g)) {
      return false;
    }
    starts.push_back(s);
    goals.push_back(g);
    out.starts[i] = s;
    out.goals[i] = g;
  }
  return true;
}

}  // namespace

StartsAndGoals draw_circle_starts(const ScenarioConfig& config, Rng& rng) {
  return draw_circle_starts(config, config.agents.num_agents, rng);
}

StartsAndGoals draw_circle_starts(const ScenarioConfig& config, int num_agents, Rng& rng) {
  const int n = num_agents;
  const StartConfig& s = config.starts;
  StartsAndGoals out;
  out.starts.resize(static_cast<std::size_t>(n));
  out.goals.resize(static_cast<std::size_t>(n));
  out.heading_offsets.assign(static_cast<std::size_t>(n), 0.0);
  for (int i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    const double base = 2.0 * std::numbers::pi * i / n;
    double start_angle = base;
    double start_radius = s.circle_radius;
    double goal_angle = base + std::numbers::pi;
    double goal_radius = s.circle_radius;
    if (s.jitter) {
      start_angle += uniform(rng, -s.angle_jitter, s.angle_jitter);
      start_radius += uniform(rng, -s.radius_jitter, s.radius_jitter);
      goal_angle += uniform(rng, -s.angle_jitter, s.angle_jitter);
      goal_radius += uniform(rng, -s.radius_jitter, s.radius_jitter);
      out.heading_offsets[ui] = uniform(rng, -s.heading_jitter, s.heading_jitter);
    }
    out.starts[ui] = {start_radius * std::cos(start_angle), start_radius * std::sin(start_angle)};
    out.goals[ui] = {goal_radius * std::cos(goal_angle), goal_radius * std::sin(goal_angle)};
  }
  return out;
}

RandomLayout draw_random_layout(const ScenarioConfig& config, Rng& rng) {
  const RandomArenaConfig& r = config.arena.random;
  RandomLayout layout;
  // A count only from a range of more than one, so that configs without one
  // draw what they drew before it existed.
  int agents = config.agents.num_agents;
  if (r.max_agents > 0) {
    const int span = r.max_agents - r.min_agents + 1;
    agents = span > 1 ? r.min_agents + std::min(static_cast<int>(uniform01(rng) * span), span - 1)
                      : r.min_agents;
  }
  // One layout: no draw, so that layouts: [circle] starts as the fixed arena does.
  if (r.layouts.size() > 1) {
    const auto k = static_cast<std::size_t>(uniform01(rng) * static_cast<double>(r.layouts.size()));
    layout.kind = r.layouts[std::min(k, r.layouts.size() - 1)];
  } else {
    layout.kind = r.layouts.front();
  }

  if (layout.kind == StartLayout::kCircle) {
    layout.agents = draw_circle_starts(config, agents, rng);
  } else {
    bool placed = false;
    for (int attempt = 0; attempt < r.max_tries && !placed; ++attempt) {
      placed = draw_points(config, agents, layout.kind, rng, layout.agents);
    }
    if (placed) {
      layout.agents.heading_offsets.assign(static_cast<std::size_t>(agents), 0.0);
      if (config.starts.jitter) {
        for (double& h : layout.agents.heading_offsets) {
          h = uniform(rng, -config.starts.heading_jitter, config.starts.heading_jitter);
        }
      }
    } else {
      layout.fell_back_to_circle = true;
      layout.kind = StartLayout::kCircle;
      layout.agents = draw_circle_starts(config, agents, rng);
    }
  }

  const int span = r.max_obstacles - r.min_obstacles + 1;
  layout.drawn_obstacles =
      r.min_obstacles + std::min(static_cast<int>(uniform01(rng) * span), span - 1);
  layout.obstacles.reserve(static_cast<std::size_t>(layout.drawn_obstacles));
  const double agent_radius = config.agents.radius;
  for (int k = 0; k < layout.drawn_obstacles; ++k) {
    const double radius = uniform(rng, r.min_obstacle_radius, r.max_obstacle_radius);
    const double half = config.arena.half_size - r.wall_margin - radius;
    const double clearance =
        std::max(config.danger.obstacle_danger_distance(radius), radius + agent_radius) +
        r.clearance_margin;
    for (int t = 0; t < r.max_tries; ++t) {
      const Vec2 c{uniform(rng, -half, half), uniform(rng, -half, half)};
      if (!clear_of(c, layout.agents.starts, clearance) || !clear_of(c, layout.agents.goals, clearance)) {
        continue;
      }
      const bool apart = std::all_of(layout.obstacles.begin(), layout.obstacles.end(), [&](const Obstacle& o) {
        const double need = o.radius + radius + r.obstacle_gap;
        return squared_distance(c, {o.x, o.y}) >= need * need;
      });
      if (!apart) continue;
      layout.obstacles.push_back({c.x, c.y, radius});
      break;
    }
  }
  return layout;
}

}  // namespace mact::common
