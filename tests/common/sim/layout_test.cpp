#include "common/sim/layout.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "common/sim/arena.h"
#include "common/sim/go_to_goal.h"
#include "common/sim/reward.h"
#include "common/util/config_error.h"
#include "common/util/rng.h"

namespace mact::common {
namespace {

// deploy/configs/heldout_layouts.yaml's ranges, with the circle too.
ScenarioConfig random_config() {
  ScenarioConfig config;
  config.arena.random.enabled = true;
  config.arena.random.min_obstacles = 5;
  config.arena.random.max_obstacles = 7;
  config.arena.random.min_obstacle_radius = 0.06;
  config.arena.random.max_obstacle_radius = 0.14;
  config.arena.random.layouts = {StartLayout::kCircle, StartLayout::kPairs, StartLayout::kSwap};
  return config;
}

double distance(Vec2 a, Vec2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

std::string error_of(const ScenarioConfig& config) {
  try {
    config.validate();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

// Smallest slack of each constraint over 1000 seeds (distance minus its
// bound, metres): every one must stay positive (>= 0 for the >= bounds).
TEST(LayoutTest, ThousandRandomLayoutsKeepEveryClearance) {
  const ScenarioConfig config = random_config();
  ASSERT_NO_THROW(config.validate());
  const RandomArenaConfig& r = config.arena.random;
  const double h = config.arena.half_size;
  const double inf = std::numeric_limits<double>::infinity();
  double cylinder_point = inf;  // centre distance - (max(danger(r), r + R) + margin)
  double cylinder_cylinder = inf;  // surface gap - obstacle_gap
  double cylinder_wall = inf;  // surface-wall gap - wall_margin
  double start_start = inf;  // - (agent_distance + margin)
  double goal_goal = inf;
  double start_goal = inf;  // pairs/swap: - min_start_goal_distance
  double point_wall = inf;  // pairs/swap: wall gap - wall_margin
  int kinds[3] = {0, 0, 0};
  int counts[8] = {};
  double min_radius = inf;
  double max_radius = 0.0;
  for (std::uint64_t seed = 0; seed < 1000; ++seed) {
    Rng rng(derive_seed(2024, seed));
    const RandomLayout layout = draw_random_layout(config, rng);
    ASSERT_FALSE(layout.fell_back_to_circle) << "seed " << seed;
    ASSERT_EQ(static_cast<int>(layout.obstacles.size()), layout.drawn_obstacles) << "seed " << seed;
    ASSERT_GE(layout.drawn_obstacles, 5);
    ASSERT_LE(layout.drawn_obstacles, 7);
    ++counts[layout.drawn_obstacles];
    ++kinds[static_cast<int>(layout.kind)];
    const StartsAndGoals& a = layout.agents;
    ASSERT_EQ(a.starts.size(), 10U);
    ASSERT_EQ(a.goals.size(), 10U);
    ASSERT_EQ(a.heading_offsets.size(), 10U);
    for (std::size_t k = 0; k < layout.obstacles.size(); ++k) {
      const Obstacle& o = layout.obstacles[k];
      min_radius = std::min(min_radius, o.radius);
      max_radius = std::max(max_radius, o.radius);
      const double need = std::max(config.danger.obstacle_danger_distance(o.radius),
                                   o.radius + config.agents.radius) +
                          r.clearance_margin;
      for (std::size_t i = 0; i < 10; ++i) {
        cylinder_point = std::min(cylinder_point, distance({o.x, o.y}, a.starts[i]) - need);
        cylinder_point = std::min(cylinder_point, distance({o.x, o.y}, a.goals[i]) - need);
      }
      for (std::size_t j = 0; j < k; ++j) {
        const Obstacle& p = layout.obstacles[j];
        cylinder_cylinder = std::min(
            cylinder_cylinder, distance({o.x, o.y}, {p.x, p.y}) - o.radius - p.radius - r.obstacle_gap);
      }
      cylinder_wall = std::min(cylinder_wall, h - std::max(std::abs(o.x), std::abs(o.y)) - o.radius - r.wall_margin);
    }
    for (std::size_t i = 0; i < 10; ++i) {
      for (std::size_t j = 0; j < i; ++j) {
        start_start = std::min(start_start, distance(a.starts[i], a.starts[j]) - 0.10);
        goal_goal = std::min(goal_goal, distance(a.goals[i], a.goals[j]) - 0.10);
      }
      if (layout.kind != StartLayout::kCircle) {
        start_goal = std::min(start_goal, distance(a.starts[i], a.goals[i]) - r.min_start_goal_distance);
        for (const Vec2 p : {a.starts[i], a.goals[i]}) {
          point_wall = std::min(point_wall, h - std::max(std::abs(p.x), std::abs(p.y)) - r.wall_margin);
        }
      }
      if (layout.kind == StartLayout::kSwap) {
        const std::size_t partner = i ^ 1U;
        EXPECT_EQ(a.starts[i].x, a.goals[partner].x);
        EXPECT_EQ(a.starts[i].y, a.goals[partner].y);
      }
    }
  }
  std::printf("min slack (m): cylinder-start/goal %.1e, cylinder-cylinder %.1e, cylinder-wall %.1e, "
              "start-start %.1e, goal-goal %.1e, start-goal %.1e, point-wall %.1e; radii %.4f..%.4f; "
              "layouts circle/pairs/swap %d/%d/%d; counts 5/6/7 %d/%d/%d\n",
              cylinder_point, cylinder_cylinder, cylinder_wall, start_start, goal_goal, start_goal,
              point_wall, min_radius, max_radius, kinds[0], kinds[1], kinds[2], counts[5], counts[6],
              counts[7]);
  EXPECT_GT(cylinder_point, 0.0);
  EXPECT_GE(cylinder_cylinder, 0.0);
  EXPECT_GE(cylinder_wall, 0.0);
  EXPECT_GT(start_start, 0.0);
  EXPECT_GT(goal_goal, 0.0);
  EXPECT_GE(start_goal, 0.0);
  EXPECT_GE(point_wall, 0.0);
  EXPECT_GE(min_radius, 0.06);
  EXPECT_LE(max_radius, 0.14);
  // The ranges are used, not just respected: near both ends, every count and layout drawn.
  EXPECT_LT(min_radius, 0.061);
  EXPECT_GT(max_radius, 0.139);
  for (int kind : kinds) EXPECT_GT(kind, 250);
  for (int count = 5; count <= 7; ++count) EXPECT_GT(counts[count], 250) << count;
}

bool same_layout(const RandomLayout& a, const RandomLayout& b) {
  if (a.kind != b.kind || a.obstacles.size() != b.obstacles.size()) return false;
  for (std::size_t k = 0; k < a.obstacles.size(); ++k) {
    if (std::memcmp(&a.obstacles[k], &b.obstacles[k], sizeof(Obstacle)) != 0) return false;
  }
  for (std::size_t i = 0; i < a.agents.starts.size(); ++i) {
    if (std::memcmp(&a.agents.starts[i], &b.agents.starts[i], sizeof(Vec2)) != 0) return false;
    if (std::memcmp(&a.agents.goals[i], &b.agents.goals[i], sizeof(Vec2)) != 0) return false;
  }
  return a.agents.heading_offsets == b.agents.heading_offsets;
}

TEST(LayoutTest, SameSeedSameLayoutBitwiseDifferentSeedsDiffer) {
  const ScenarioConfig config = random_config();
  int differing = 0;
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    Rng a(seed);
    Rng b(seed);
    Rng c(seed + 1000);
    const RandomLayout first = draw_random_layout(config, a);
    EXPECT_TRUE(same_layout(first, draw_random_layout(config, b))) << "seed " << seed;
    const RandomLayout other = draw_random_layout(config, c);
    // Every cylinder moved (continuous draws): no centre is shared.
    bool shared = false;
    for (const Obstacle& o : first.obstacles) {
      for (const Obstacle& p : other.obstacles) shared = shared || (o.x == p.x && o.y == p.y);
    }
    differing += !shared && !same_layout(first, other) ? 1 : 0;
  }
  EXPECT_EQ(differing, 200);
}

// Through the Arena: the same seed replays the episode bit for bit, the
// episode's cylinders are in the physics (no robot enters one), in the
// observation and in the danger count; another seed is another arena.
TEST(LayoutTest, ArenaUsesTheEpisodeCylindersEverywhere) {
  const ScenarioConfig config = random_config();
  Arena arena(config);
  Arena twin(config);
  const auto n = static_cast<std::size_t>(arena.num_agents());
  std::vector<float> actions(2 * n);
  int obstacle_danger_steps = 0;
  double closest_surface = 1.0;
  for (std::uint64_t seed = 0; seed < 6; ++seed) {
    arena.reset(derive_seed(7, seed));
    twin.reset(derive_seed(7, seed));
    Rng expected_rng(derive_seed(7, seed));
    const RandomLayout expected = draw_random_layout(config, expected_rng);
    ASSERT_EQ(arena.obstacles().size(), expected.obstacles.size());
    for (std::size_t k = 0; k < expected.obstacles.size(); ++k) {
      EXPECT_EQ(arena.obstacles()[k].x, expected.obstacles[k].x);
      EXPECT_EQ(arena.obstacles()[k].radius, expected.obstacles[k].radius);
    }
    EXPECT_EQ(arena.start_layout(), expected.kind);
    EXPECT_NEAR(arena.goal(3).x, expected.agents.goals[3].x, 1e-12);
    for (int t = 0; t < 600 && !arena.done(); ++t) {
      for (std::size_t i = 0; i < n; ++i) {
        const auto g = go_to_goal(arena.agent_kinematics(static_cast<int>(i)), arena.goal(static_cast<int>(i)));
        actions[2 * i] = g[0];
        actions[2 * i + 1] = g[1];
      }
      arena.step(actions.data());
      twin.step(actions.data());
      ASSERT_EQ(std::memcmp(arena.observations(), twin.observations(),
                            n * static_cast<std::size_t>(arena.obs_dim()) * sizeof(float)),
                0);
      std::vector<Vec2> positions(n);
      for (std::size_t i = 0; i < n; ++i) {
        positions[i] = {arena.agent_kinematics(static_cast<int>(i)).x,
                        arena.agent_kinematics(static_cast<int>(i)).y};
      }
      for (std::size_t i = 0; i < n; ++i) {
        if (!arena.last_step().active_before[i]) continue;
        int near = 0;
        for (const Obstacle& o : arena.obstacles()) {
          const double d = distance(positions[i], {o.x, o.y});
          closest_surface = std::min(closest_surface, d - o.radius - config.agents.radius);
          near += d < config.danger.obstacle_danger_distance(o.radius) ? 1 : 0;
        }
        const bool flagged = (arena.last_step().danger_kinds[i] & kDangerObstacle) != 0;
        ASSERT_EQ(flagged, near > 0) << "seed " << seed << " step " << t << " agent " << i;
        obstacle_danger_steps += near > 0 ? 1 : 0;
      }
    }
  }
  // Go-to-goal drives straight into the cylinders in its way: they stop it.
  EXPECT_GT(obstacle_danger_steps, 20);
  EXPECT_GT(closest_surface, -2e-3);
  arena.reset(1);
  const std::vector<Obstacle> first = arena.obstacles();
  arena.reset(2);
  EXPECT_NE(first.front().x, arena.obstacles().front().x);
}

// layouts: [circle] draws the starts exactly as the fixed arena does.
TEST(LayoutTest, RandomCircleLayoutHasTheFixedArenaStarts) {
  ScenarioConfig random = random_config();
  random.arena.random.layouts = {StartLayout::kCircle};
  Arena fixed{ScenarioConfig{}};
  Arena drawn(random);
  fixed.reset(99);
  drawn.reset(99);
  for (int i = 0; i < 10; ++i) {
    EXPECT_EQ(fixed.start(i).x, drawn.start(i).x);
    EXPECT_EQ(fixed.goal(i).y, drawn.goal(i).y);
    EXPECT_EQ(fixed.agent_kinematics(i).heading, drawn.agent_kinematics(i).heading);
  }
}

// arena.random.agents: each episode its own robot count; the robots sitting
// it out are nowhere (no transitions, zero rows, not seen, not in the metrics).
TEST(LayoutTest, RandomAgentCountPerEpisode) {
  const ScenarioConfig parsed =
      scenario_config_from_yaml(YAML::Load("arena: {random: {enabled: true, agents: [8, 10]}}\n"), "test.yaml");
  EXPECT_EQ(parsed.arena.random.min_agents, 8);
  EXPECT_EQ(parsed.arena.random.max_agents, 10);
  ScenarioConfig config = random_config();
  config.arena.random.min_agents = 8;
  config.arena.random.max_agents = 10;
  ASSERT_EQ(error_of(config), "");
  std::vector<int> seen(11, 0);
  for (std::uint64_t seed = 0; seed < 300; ++seed) {
    Rng rng(seed);
    const RandomLayout layout = draw_random_layout(config, rng);
    const auto n = layout.agents.starts.size();
    ASSERT_GE(n, 8U);
    ASSERT_LE(n, 10U);
    EXPECT_EQ(layout.agents.goals.size(), n);
    EXPECT_EQ(layout.agents.heading_offsets.size(), n);
    ++seen[n];
  }
  for (int n = 8; n <= 10; ++n) EXPECT_GT(seen[static_cast<std::size_t>(n)], 70) << n;  // ~100 each

  Arena arena(config);
  const int slots = arena.num_agents();
  const int dim = arena.obs_dim();
  EXPECT_EQ(slots, 10);
  std::vector<float> actions(static_cast<std::size_t>(2 * slots), 0.5F);
  int episodes_with_fewer = 0;
  for (std::uint64_t seed = 0; seed < 12; ++seed) {
    arena.reset(derive_seed(11, seed));
    const int n = arena.episode_agents();
    episodes_with_fewer += n < slots ? 1 : 0;
    for (int t = 0; t < 40 && !arena.done(); ++t) {
      for (int i = 0; i < n; ++i) {
        const auto g = go_to_goal(arena.agent_kinematics(i), arena.goal(i));
        actions[static_cast<std::size_t>(2 * i)] = g[0];
        actions[static_cast<std::size_t>(2 * i + 1)] = g[1];
      }
      arena.step(actions.data());
      const StepResult& r = arena.last_step();
      for (int i = n; i < slots; ++i) {
        const auto u = static_cast<std::size_t>(i);
        EXPECT_EQ(r.active_before[u], 0) << i;
        EXPECT_EQ(r.reward[u], 0.0F) << i;
        EXPECT_FALSE(arena.agent_active(i));
        const float* row = arena.observations() + static_cast<std::ptrdiff_t>(i) * dim;
        EXPECT_TRUE(std::all_of(row, row + dim, [](float x) { return x == 0.0F; })) << i;
      }
      if (t == 0) {
        for (int i = 0; i < n; ++i) EXPECT_EQ(r.active_before[static_cast<std::size_t>(i)], 1) << i;
      }
    }
    EXPECT_EQ(arena.metrics().agents.size(), static_cast<std::size_t>(n));
  }
  EXPECT_GE(episodes_with_fewer, 6);

  // One count: no draw, the layouts of a config without the range.
  ScenarioConfig ten = random_config();
  ten.arena.random.min_agents = ten.arena.random.max_agents = 10;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    Rng a(seed);
    Rng b(seed);
    EXPECT_TRUE(same_layout(draw_random_layout(ten, a), draw_random_layout(random_config(), b))) << seed;
  }
  // Bad ranges name the field.
  for (const auto& [lo, hi] : std::vector<std::pair<int, int>>{{0, 8}, {9, 8}, {8, 11}}) {
    ScenarioConfig bad = random_config();
    bad.arena.random.min_agents = lo;
    bad.arena.random.max_agents = hi;
    EXPECT_NE(error_of(bad).find("arena.random.agents = [" + std::to_string(lo) + ", " + std::to_string(hi) + "]"),
              std::string::npos)
        << error_of(bad);
  }
}

TEST(LayoutTest, ImpossibleRangesAreConfigErrorsNamingTheField) {
  ScenarioConfig c = random_config();
  c.arena.random.min_obstacles = 3;
  c.arena.random.max_obstacles = 2;
  EXPECT_NE(error_of(c).find("arena.random.obstacles = [3, 2]"), std::string::npos) << error_of(c);
  c = random_config();
  c.arena.random.min_obstacle_radius = 0.5;
  c.arena.random.max_obstacle_radius = 0.9;  // wider than the arena inside the margins
  EXPECT_NE(error_of(c).find("arena.random.obstacle_radius = [0.5, 0.9]"), std::string::npos) << error_of(c);
  c = random_config();
  c.arena.random.min_obstacles = 30;
  c.arena.random.max_obstacles = 40;  // 40 discs of 0.2 m cover 5 m^2 of 2.9 m^2
  EXPECT_NE(error_of(c).find("arena.random.obstacles = [30, 40]"), std::string::npos) << error_of(c);
  c = random_config();
  c.arena.random.min_obstacles = 9;
  c.arena.random.max_obstacles = 9;  // within the packing bound; the trial draws cannot place them
  c.arena.random.min_obstacle_radius = 0.14;
  c.arena.random.layouts = {StartLayout::kPairs};
  EXPECT_NE(error_of(c).find("arena.random.obstacles = [9, 9]"), std::string::npos) << error_of(c);
  EXPECT_NE(error_of(c).find("placed only"), std::string::npos) << error_of(c);
  c = random_config();
  c.arena.random.min_start_goal_distance = 1.8;  // > the 1.7 m side of the placement square
  EXPECT_NE(error_of(c).find("arena.random.min_start_goal_distance = 1.8"), std::string::npos)
      << error_of(c);
  c = random_config();
  c.arena.random.wall_margin = 0.03;  // a start could touch a wall
  EXPECT_NE(error_of(c).find("arena.random.wall_margin = 0.03"), std::string::npos) << error_of(c);
  c = random_config();
  c.arena.random.layouts.clear();
  EXPECT_NE(error_of(c).find("arena.random.layouts"), std::string::npos) << error_of(c);
  c = random_config();
  c.agents.num_agents = 64;  // 128 discs of 0.10 m: 1.0 m^2 > 40% of 2.89 m^2
  c.starts.jitter = false;
  c.arena.random.layouts = {StartLayout::kPairs};
  EXPECT_NE(error_of(c).find("agents.num_agents = 64"), std::string::npos) << error_of(c);
  // Off, nothing of the section is checked (the fixed arena as before).
  c.arena.random.enabled = false;
  c.agents.num_agents = 10;
  EXPECT_EQ(error_of(c), "");
}

TEST(LayoutTest, YamlSectionIsReadStrictly) {
  const ScenarioConfig c = scenario_config_from_yaml(
      YAML::Load("arena:\n  random: {enabled: true, obstacles: [2, 4], obstacle_radius: [0.05, 0.08],\n"
                 "           layouts: [swap, pairs], min_start_goal_distance: 0.8, max_tries: 50}\n"),
      "test.yaml");
  EXPECT_TRUE(c.arena.random.enabled);
  EXPECT_EQ(c.arena.random.min_obstacles, 2);
  EXPECT_EQ(c.arena.random.max_obstacles, 4);
  EXPECT_DOUBLE_EQ(c.arena.random.max_obstacle_radius, 0.08);
  ASSERT_EQ(c.arena.random.layouts.size(), 2U);
  EXPECT_EQ(c.arena.random.layouts[0], StartLayout::kSwap);
  EXPECT_EQ(c.arena.random.max_tries, 50);
  auto error_of_yaml = [](const std::string& text) {
    try {
      scenario_config_from_yaml(YAML::Load(text), "test.yaml");
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  std::string e = error_of_yaml("arena: {random: {enabled: true, layouts: [circle, spiral]}}\n");
  EXPECT_NE(e.find("test.yaml.arena.random.layouts[1] = 'spiral'"), std::string::npos) << e;
  e = error_of_yaml("arena: {random: {obstacles: [5]}}\n");
  EXPECT_NE(e.find("arena.random.obstacles: expected a list [min, max]"), std::string::npos) << e;
  e = error_of_yaml("arena: {random: {obstacle_count: [5, 7]}}\n");
  EXPECT_NE(e.find("obstacle_count"), std::string::npos) << e;
  e = error_of_yaml("arena: {random: {enabled: true, obstacles: [8, 6]}}\n");
  EXPECT_NE(e.find("test.yaml: arena.random.obstacles = [8, 6]"), std::string::npos) << e;
}

TEST(LayoutTest, ShippedRandomScenariosLoad) {
  const ScenarioConfig heldout = load_scenario_config("deploy/configs/heldout_layouts.yaml");
  EXPECT_TRUE(heldout.arena.random.enabled);
  EXPECT_EQ(heldout.agents.num_agents, 10);
  EXPECT_EQ(heldout.arena.random.min_obstacles, 5);
  EXPECT_EQ(heldout.arena.random.max_obstacles, 7);
  EXPECT_EQ(heldout.arena.random.layouts.size(), 2U);
  EXPECT_FALSE(heldout.starts.jitter);
  const ScenarioConfig train = load_scenario_config("deploy/configs/experiments/scenario_10_random.yaml");
  EXPECT_TRUE(train.arena.random.enabled);
  EXPECT_EQ(train.arena.random.layouts.size(), 3U);
  for (const char* path : {"deploy/configs/scenario_10.yaml", "deploy/configs/scenario_5.yaml"}) {
    EXPECT_FALSE(load_scenario_config(path).arena.random.enabled) << path;
  }
  EXPECT_EQ(heldout.arena.random.min_agents, 8);
  EXPECT_EQ(heldout.arena.random.max_agents, 10);
  EXPECT_EQ(describe_arena(heldout),
            "random arenas: 8-10 robots, 5-7 cylinders of 0.06-0.14 m, layouts pairs+swap (no jitter)");
  // The 10-robot held-out set of docs/RESULTS.md sections 13-14: the same draws as before the count existed.
  const ScenarioConfig ten = load_scenario_config("deploy/configs/experiments/heldout_layouts_10_agents.yaml");
  EXPECT_EQ(describe_arena(ten), "random arenas: 10-10 robots, 5-7 cylinders of 0.06-0.14 m, layouts pairs+swap (no jitter)");
  ScenarioConfig ten_unset = ten;
  ten_unset.arena.random.min_agents = ten_unset.arena.random.max_agents = 0;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    Rng a(seed);
    Rng b(seed);
    EXPECT_TRUE(same_layout(draw_random_layout(ten, a), draw_random_layout(ten_unset, b))) << seed;
  }
  const ScenarioConfig radius = load_scenario_config("deploy/configs/heldout_layouts_radius.yaml");
  EXPECT_TRUE(radius.observation.obstacle_radius);
  EXPECT_EQ(describe_arena(radius), describe_arena(heldout));
  EXPECT_EQ(describe_arena(load_scenario_config("deploy/configs/scenario_10.yaml")),
            "fixed arena: 5 cylinders, circle crossing (jitter)");
}

}  // namespace
}  // namespace mact::common
