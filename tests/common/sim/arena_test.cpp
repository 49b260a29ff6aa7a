#include "common/sim/arena.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <random>
#include <vector>

#include "common/sim/arena_batch.h"
#include "common/sim/go_to_goal.h"
#include "common/sim/reward.h"
#include "common/util/config_error.h"
#include "common/util/rng.h"
#include "common/util/sha256.h"

namespace mact::common {
namespace {

std::vector<float> go_to_goal_actions(const Arena& arena) {
  std::vector<float> actions(static_cast<std::size_t>(arena.num_agents()) * 2);
  for (int i = 0; i < arena.num_agents(); ++i) {
    const auto a = go_to_goal(arena.agent_kinematics(i), arena.goal(i));
    actions[2 * static_cast<std::size_t>(i)] = a[0];
    actions[2 * static_cast<std::size_t>(i) + 1] = a[1];
  }
  return actions;
}

ScenarioConfig single_agent_empty_arena() {
  ScenarioConfig config;
  config.agents.num_agents = 1;
  config.arena.obstacles.clear();
  return config;
}

TEST(ArenaTest, ResetGivesConsistentStartsGoalsAndObservations) {
  Arena arena{ScenarioConfig{}};
  arena.reset(7);
  EXPECT_EQ(arena.num_agents(), 10);
  EXPECT_EQ(arena.obs_dim(), 55);
  EXPECT_EQ(arena.step_count(), 0);
  EXPECT_FALSE(arena.done());
  for (int i = 0; i < arena.num_agents(); ++i) {
    const Vec2 s = arena.start(i);
    const Vec2 g = arena.goal(i);
    EXPECT_NEAR(std::hypot(s.x, s.y), 0.85, 0.0501);
    EXPECT_NEAR(std::hypot(g.x, g.y), 0.85, 0.0501);
    EXPECT_GT(std::hypot(g.x - s.x, g.y - s.y), 1.5);  // roughly antipodal
    const float* obs = arena.observations() + i * arena.obs_dim();
    EXPECT_NEAR(obs[6], s.x, 1e-6);  // position / half size 1
    EXPECT_NEAR(obs[7], s.y, 1e-6);
    EXPECT_NEAR(obs[2], std::min(std::hypot(g.x - s.x, g.y - s.y), 2.0), 1e-5);
  }
}

TEST(ArenaTest, JitterOffGivesTheSymmetricCircle) {
  ScenarioConfig config;
  config.starts.jitter = false;
  Arena arena(config);
  arena.reset(1);
  for (int i = 0; i < 10; ++i) {
    const double angle = 2.0 * std::numbers::pi * i / 10;
    EXPECT_NEAR(arena.start(i).x, 0.85 * std::cos(angle), 1e-6);
    EXPECT_NEAR(arena.start(i).y, 0.85 * std::sin(angle), 1e-6);
    EXPECT_NEAR(arena.goal(i).x, -0.85 * std::cos(angle), 1e-6);
    // Facing the goal.
    EXPECT_NEAR(std::cos(arena.agent_kinematics(i).heading), -std::cos(angle), 1e-5);
  }
}

// Random actions, each held for a random number of steps so that robots really
// drive into walls, cylinders and each other.
TEST(ArenaTest, TenThousandRandomStepsStayInsideWallsAndOutOfObstacles) {
  const ScenarioConfig config;
  Arena arena(config);
  Rng rng(12345);
  std::uniform_real_distribution<float> action(-1.0F, 1.0F);
  std::uniform_int_distribution<int> hold(1, 80);
  std::uniform_int_distribution<int> bias(0, 2);
  std::vector<float> actions(20, 0.0F);
  std::vector<int> remaining(10, 0);
  std::uint64_t episode = 0;
  arena.reset(derive_seed(99, episode));
  const double r = config.agents.radius;
  constexpr double kTol = 2e-3;
  double closest_wall_gap = 1.0;
  double closest_obstacle_gap = 1.0;
  int danger_steps = 0;
  for (int step = 0; step < 10000; ++step) {
    for (int i = 0; i < 10; ++i) {
      if (remaining[static_cast<std::size_t>(i)]-- > 0) continue;
      remaining[static_cast<std::size_t>(i)] = hold(rng);
      float left = action(rng);
      float right = action(rng);
      if (bias(rng) == 0) left = right = 1.0F;  // full speed straight ahead
      actions[2 * static_cast<std::size_t>(i)] = left;
      actions[2 * static_cast<std::size_t>(i) + 1] = right;
    }
    arena.step(actions.data());
    for (int i = 0; i < 10; ++i) {
      const AgentKinematics& k = arena.agent_kinematics(i);
      ASSERT_LE(std::abs(k.x), 1.0 - r + kTol) << "step " << step << " agent " << i;
      ASSERT_LE(std::abs(k.y), 1.0 - r + kTol) << "step " << step << " agent " << i;
      closest_wall_gap = std::min(closest_wall_gap, 1.0 - r - std::max(std::abs(k.x), std::abs(k.y)));
      for (const Obstacle& o : arena.obstacles()) {
        const double d = std::hypot(k.x - o.x, k.y - o.y);
        ASSERT_GE(d, o.radius + r - kTol) << "step " << step << " agent " << i;
        closest_obstacle_gap = std::min(closest_obstacle_gap, d - o.radius - r);
      }
      danger_steps += arena.last_step().danger[static_cast<std::size_t>(i)];
    }
    if (arena.done()) arena.reset(derive_seed(99, ++episode));
  }
  // The test is only meaningful if robots were actually pushed against both.
  EXPECT_LT(closest_wall_gap, 1e-3);
  EXPECT_LT(closest_obstacle_gap, 1e-3);
  EXPECT_GT(danger_steps, 100);
}

TEST(ArenaTest, FullSpeedIntoEachWallIsStopped) {
  ScenarioConfig config = single_agent_empty_arena();
  config.starts.jitter = false;
  config.episode.arrival_radius = 1e-6;  // drive through the goal, not stop at it
  for (double angle : {0.0, std::numbers::pi / 2, std::numbers::pi, -std::numbers::pi / 2, std::numbers::pi / 4}) {
    Arena arena(config);
    arena.reset(3);
    // Turn in place to `angle`, then drive straight for 20 s.
    const std::vector<float> forward = {1.0F, 1.0F};
    for (int t = 0; t < 200 && !arena.done(); ++t) {
      const double error =
          std::remainder(angle - arena.agent_kinematics(0).heading, 2.0 * std::numbers::pi);
      const float turn = static_cast<float>(std::clamp(2.0 * error, -1.0, 1.0));
      const std::vector<float> a = {-turn, turn};
      arena.step(a.data());
    }
    int wall_steps = 0;
    for (int t = 0; t < 600 && !arena.done(); ++t) {
      arena.step(forward.data());
      wall_steps += arena.last_step().collisions[0] > 0 ? 1 : 0;
    }
    const AgentKinematics& k = arena.agent_kinematics(0);
    EXPECT_LE(std::max(std::abs(k.x), std::abs(k.y)), 0.96 + 1e-3) << "angle " << angle;
    EXPECT_GE(std::max(std::abs(k.x), std::abs(k.y)), 0.955) << "angle " << angle;
    EXPECT_GT(wall_steps, 100) << "angle " << angle;
  }
}

std::vector<float> run_trajectory(std::uint64_t seed, int steps) {
  Arena arena{ScenarioConfig{}};
  arena.reset(seed);
  Rng rng(seed ^ 0xABCDEFULL);
  std::uniform_real_distribution<float> action(-1.0F, 1.0F);
  std::vector<float> trace;
  std::vector<float> actions(20);
  for (int t = 0; t < steps && !arena.done(); ++t) {
    for (float& a : actions) a = action(rng);
    arena.step(actions.data());
    trace.insert(trace.end(), arena.observations(),
                 arena.observations() + arena.num_agents() * arena.obs_dim());
    trace.insert(trace.end(), arena.last_step().reward.begin(), arena.last_step().reward.end());
  }
  return trace;
}

TEST(ArenaTest, SameSeedSameTrajectoryBitwiseDifferentSeedDiffers) {
  const std::vector<float> a = run_trajectory(42, 300);
  const std::vector<float> b = run_trajectory(42, 300);
  const std::vector<float> c = run_trajectory(43, 300);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(float)), 0);
  EXPECT_NE(a, c);
}

TEST(ArenaTest, ResetOnAUsedArenaReplaysTheEpisode) {
  Arena arena{ScenarioConfig{}};
  std::vector<float> actions(20, 0.6F);
  arena.reset(5);
  for (int t = 0; t < 50; ++t) arena.step(actions.data());
  const std::vector<float> first(arena.observations(),
                                 arena.observations() + 10 * arena.obs_dim());
  arena.reset(6);
  for (int t = 0; t < 80; ++t) arena.step(actions.data());
  arena.reset(5);
  for (int t = 0; t < 50; ++t) arena.step(actions.data());
  const std::vector<float> again(arena.observations(),
                                 arena.observations() + 10 * arena.obs_dim());
  EXPECT_EQ(first, again);
}

TEST(ArenaTest, StepLimitIsATruncationNotATerminal) {
  ScenarioConfig config;
  config.episode.max_steps = 20;
  Arena arena(config);
  arena.reset(1);
  const std::vector<float> still(20, 0.0F);
  for (int t = 0; t < 19; ++t) {
    arena.step(still.data());
    EXPECT_FALSE(arena.done());
    EXPECT_FALSE(arena.truncated());
  }
  arena.step(still.data());
  EXPECT_TRUE(arena.done());
  EXPECT_TRUE(arena.truncated());
  EXPECT_EQ(arena.step_count(), 20);
  const StepResult& r = arena.last_step();
  for (int i = 0; i < 10; ++i) {
    EXPECT_EQ(r.terminal[static_cast<std::size_t>(i)], 0);
    EXPECT_EQ(r.truncated[static_cast<std::size_t>(i)], 1);
    EXPECT_EQ(r.active_before[static_cast<std::size_t>(i)], 1);
  }
  const EpisodeMetrics m = arena.metrics();
  EXPECT_FALSE(m.success);
  EXPECT_EQ(m.steps, 20);
}

TEST(ArenaTest, GoToGoalReachesTheGoalAloneWithin1000Steps) {
  for (std::uint64_t seed : {1ULL, 2ULL, 3ULL, 4ULL}) {
    Arena arena(single_agent_empty_arena());
    arena.reset(seed);
    while (!arena.done()) arena.step(go_to_goal_actions(arena).data());
    const EpisodeMetrics m = arena.metrics();
    EXPECT_TRUE(m.success) << "seed " << seed;
    EXPECT_FALSE(arena.truncated());
    EXPECT_LT(arena.step_count(), 1000);
    EXPECT_EQ(arena.last_step().terminal[0], 1);
    const Vec2 g = arena.goal(0);
    const AgentKinematics& k = arena.agent_kinematics(0);
    EXPECT_LT(std::hypot(k.x - g.x, k.y - g.y), 0.03);
    // Straight-ish: little detour, few extra steps (turning and slowing down).
    EXPECT_LT(m.agents[0].extra_distance, 0.05);
    EXPECT_LT(m.agents[0].extra_steps, 150);
    EXPECT_GT(m.mean_return, 100.0 * (m.agents[0].straight_distance - 0.03));
  }
}

// Agent 0 drives to its goal while agent 1 stays put, until agent 0 arrives
// or the episode ends. `extra`: the arrival step's reward beyond its
// progress and collision terms; `step`: the step count at arrival (-1: none).
struct ArrivalStep {
  double extra = 0.0;
  int step = -1;
  bool terminal = false;
};
ArrivalStep drive_agent_0_home(Arena& arena, const ScenarioConfig& config) {
  const Vec2 g = arena.goal(0);
  const auto goal_distance = [&] {
    const AgentKinematics& k = arena.agent_kinematics(0);
    return std::hypot(k.x - g.x, k.y - g.y);
  };
  while (!arena.done()) {
    std::vector<float> a = go_to_goal_actions(arena);
    a[2] = a[3] = 0.0F;
    const double before = goal_distance();
    arena.step(a.data());
    const StepResult& r = arena.last_step();
    if (r.arrived[0]) {
      return {r.reward[0] - config.reward.w_goal * (before - goal_distance()) -
                  config.reward.c_collision * r.collisions[0],
              arena.step_count(), r.terminal[0] != 0};
    }
  }
  return {};
}

TEST(ArenaTest, StopModeArrivalFreezesTheAgent) {
  ScenarioConfig config;
  config.agents.num_agents = 2;
  config.arena.obstacles.clear();
  config.starts.jitter = false;
  Arena arena(config);
  arena.reset(1);
  const ArrivalStep arrival = drive_agent_0_home(arena, config);
  const int arrival_step = arrival.step;
  const Vec2 g = arena.goal(0);
  const auto goal_distance = [&] {
    const AgentKinematics& k = arena.agent_kinematics(0);
    return std::hypot(k.x - g.x, k.y - g.y);
  };
  ASSERT_GT(arrival_step, 0);
  EXPECT_LT(goal_distance(), config.episode.arrival_radius);
  EXPECT_NEAR(arrival.extra, 0.05, 1e-5);  // r_arrival, paid once on the arrival step
  EXPECT_EQ(arena.last_step().terminal[0], 1);
  EXPECT_EQ(arena.last_step().active_before[0], 1);
  EXPECT_FALSE(arena.agent_active(0));
  EXPECT_FALSE(arena.done());
  const AgentKinematics frozen = arena.agent_kinematics(0);
  const std::vector<float> full = {1.0F, 1.0F, 0.0F, 0.0F};
  for (int t = 0; t < 100; ++t) {
    arena.step(full.data());
    const AgentKinematics& k = arena.agent_kinematics(0);
    ASSERT_EQ(k.x, frozen.x);
    ASSERT_EQ(k.y, frozen.y);
    ASSERT_EQ(k.heading, frozen.heading);
    EXPECT_EQ(k.v, 0.0);
    EXPECT_EQ(arena.last_step().active_before[0], 0);
    EXPECT_EQ(arena.last_step().reward[0], 0.0F);
    EXPECT_EQ(arena.last_step().terminal[0], 0);
    EXPECT_EQ(arena.last_step().arrived[0], 1);
  }
  EXPECT_EQ(arena.metrics().agents[0].steps_to_arrival, arrival_step);
}

TEST(ArenaTest, TerminalArrivalBonusIsPaidOnlyOnATerminalArrival) {
  ScenarioConfig config;
  config.agents.num_agents = 2;
  config.arena.obstacles.clear();
  config.starts.jitter = false;
  config.reward.terminal_arrival_bonus = 4.95;
  const auto arrive = [&] {
    Arena arena(config);
    arena.reset(1);
    return drive_agent_0_home(arena, config);
  };
  const ArrivalStep terminal = arrive();
  ASSERT_GT(terminal.step, 0);
  EXPECT_TRUE(terminal.terminal);
  EXPECT_NEAR(terminal.extra, 0.05 + 4.95, 1e-5);  // r_arrival + the bonus
  config.episode.arrival_terminal = false;         // stop mode, arrival a truncation: no bonus
  const ArrivalStep truncated = arrive();
  ASSERT_GT(truncated.step, 0);
  EXPECT_FALSE(truncated.terminal);
  EXPECT_NEAR(truncated.extra, 0.05, 1e-5);
  config.episode.arrival_mode = ArrivalMode::kContinue;  // continue mode: r_arrival every step inside, no bonus
  config.episode.arrival_terminal = true;
  const ArrivalStep continued = arrive();
  ASSERT_GT(continued.step, 0);
  EXPECT_FALSE(continued.terminal);
  EXPECT_NEAR(continued.extra, 0.05, 1e-5);
}

TEST(ArenaTest, StoppedAgentIsNotPushedAway) {
  ScenarioConfig config;
  config.agents.num_agents = 2;
  config.arena.obstacles.clear();
  config.starts.jitter = false;
  Arena arena(config);
  arena.reset(1);
  // Agent 0 (start (0.85, 0), goal (-0.85, 0)) arrives; agent 1 then drives into it.
  while (!arena.agent_arrived(0)) {
    std::vector<float> a = go_to_goal_actions(arena);
    a[2] = a[3] = 0.0F;
    arena.step(a.data());
  }
  const AgentKinematics frozen = arena.agent_kinematics(0);
  int touching = 0;
  while (!arena.done() && arena.step_count() < 2500) {
    AgentKinematics target = arena.agent_kinematics(1);
    const auto a1 = go_to_goal(target, {frozen.x, frozen.y});
    const std::vector<float> a = {0.0F, 0.0F, a1[0], a1[1]};
    arena.step(a.data());
    touching += arena.last_step().danger[1];
    if (touching > 50) break;
  }
  EXPECT_GT(touching, 50);
  EXPECT_EQ(arena.agent_kinematics(0).x, frozen.x);
  EXPECT_EQ(arena.agent_kinematics(0).y, frozen.y);
}

TEST(ArenaTest, ContinueModePaysArrivalEveryStepAndNeverTerminates) {
  ScenarioConfig config;
  config.agents.num_agents = 2;
  config.arena.obstacles.clear();
  config.starts.jitter = false;
  config.episode.arrival_mode = ArrivalMode::kContinue;
  config.episode.max_steps = 900;
  Arena arena(config);
  arena.reset(1);
  const Vec2 g = arena.goal(0);
  const auto goal_distance = [&] {
    const AgentKinematics& k = arena.agent_kinematics(0);
    return std::hypot(k.x - g.x, k.y - g.y);
  };
  // reward - w_goal * progress - c_collision * collisions is eq. 5's arrival
  // term: r_arrival inside the radius, 0 outside.
  int rewarded_inside = 0;
  int outside = 0;
  while (!arena.done()) {
    std::vector<float> a = go_to_goal_actions(arena);
    a[2] = a[3] = 0.0F;  // agent 1 never arrives
    const double before = goal_distance();
    arena.step(a.data());
    const double after = goal_distance();
    const StepResult& r = arena.last_step();
    EXPECT_EQ(r.terminal[0], 0);
    EXPECT_EQ(r.active_before[0], 1);
    const double bonus = r.reward[0] - config.reward.w_goal * (before - after) -
                         config.reward.c_collision * r.collisions[0];
    if (after < config.episode.arrival_radius) {
      EXPECT_TRUE(r.arrived[0]);
      EXPECT_TRUE(arena.agent_active(0));
      EXPECT_NEAR(bonus, 0.05, 1e-5) << "step " << arena.step_count();
      ++rewarded_inside;
    } else {
      EXPECT_NEAR(bonus, 0.0, 1e-5) << "step " << arena.step_count();
      ++outside;
    }
  }
  EXPECT_GT(rewarded_inside, 100);
  EXPECT_GT(outside, 100);
  EXPECT_TRUE(arena.truncated());
  EXPECT_FALSE(arena.metrics().success);
  EXPECT_TRUE(arena.metrics().agents[0].arrived);
}

// Free running (the lab emulator): robots drive on through their goals at
// the last actions, far past max_steps, and the episode never ends.
TEST(ArenaTest, FreeRunningNeverEndsAndRobotsDriveThroughTheirGoals) {
  ScenarioConfig config;
  config.agents.num_agents = 3;
  config.arena.obstacles.clear();
  config.starts.jitter = false;
  config.episode.arrival_mode = ArrivalMode::kContinue;
  config.episode.free_running = true;
  config.episode.max_steps = 10;
  Arena arena(config);
  arena.reset(1);
  // Agent 0 starts at (0.85, 0) facing its goal (-0.85, 0); agents 1 and 2
  // (at +-120 degrees, 0.74 m off its path) stay put.
  const std::vector<float> actions = {1.0F, 1.0F, 0.0F, 0.0F, 0.0F, 0.0F};
  const int steps = 1000;  // 0.14 m/s x 32 s = 4.5 m of driving: through the goal and into the wall
  int steps_in_wall_danger = 0;
  for (int t = 0; t < steps; ++t) {
    ASSERT_FALSE(arena.done()) << "step " << t;
    arena.step(actions.data());
    const StepResult& r = arena.last_step();
    for (int i = 0; i < 3; ++i) {
      const auto ui = static_cast<std::size_t>(i);
      EXPECT_EQ(r.terminal[ui], 0);
      EXPECT_EQ(r.truncated[ui], 0);
      EXPECT_EQ(r.active_before[ui], 1);
    }
    steps_in_wall_danger += (r.danger_kinds[0] & kDangerWall) != 0 ? 1 : 0;
  }
  EXPECT_FALSE(arena.done());
  EXPECT_FALSE(arena.truncated());
  EXPECT_EQ(arena.step_count(), steps);
  EXPECT_TRUE(arena.agent_arrived(0));
  EXPECT_TRUE(arena.agent_active(0));
  EXPECT_FALSE(arena.agent_arrived(1));
  // Past the goal at x = -0.85, pressed against the wall at x = -1.
  EXPECT_NEAR(arena.agent_kinematics(0).x, -1.0 + config.agents.radius, 2e-3);
  EXPECT_GT(steps_in_wall_danger, 500);
  EXPECT_DOUBLE_EQ(arena.agent_kinematics(1).x, arena.start(1).x);
  const EpisodeMetrics m = arena.metrics();
  EXPECT_EQ(m.steps, steps);
  // Arrival after 1.7 m at 0.14 m/s: 380 steps of 0.032 s; danger counted before it only.
  EXPECT_NEAR(m.agents[0].steps_to_arrival, config.min_steps_for(1.7 - 0.03), 2);
  EXPECT_EQ(m.agents[0].steps_before_arrival, m.agents[0].steps_to_arrival);
  EXPECT_EQ(m.agents[0].danger_steps, 0);
  EXPECT_EQ(m.agents[1].steps_before_arrival, steps);
}

TEST(ArenaTest, FreeRunningNeedsContinueMode) {
  ScenarioConfig config;
  config.episode.free_running = true;  // arrival_mode stop
  try {
    Arena arena(config);
    FAIL() << "free running in stop mode was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("episode.free_running"), std::string::npos) << e.what();
  }
}

TEST(ArenaTest, CollisionsAreCountedAndPenalised) {
  ScenarioConfig config;
  config.agents.num_agents = 2;
  config.arena.obstacles.clear();
  config.starts.jitter = false;
  Arena arena(config);
  arena.reset(1);
  // Head-on: both face each other and drive at full speed.
  const std::vector<float> full = {1.0F, 1.0F, 1.0F, 1.0F};
  bool collided = false;
  for (int t = 0; t < 400 && !collided; ++t) {
    arena.step(full.data());
    const StepResult& r = arena.last_step();
    if (r.danger[0]) {
      collided = true;
      EXPECT_EQ(r.collisions[0], 1);
      EXPECT_EQ(r.danger[1], 1);
      EXPECT_EQ(r.danger_kinds[0], kDangerAgent);
      // Progress this step is at most v_max dt = 4.48 mm (0.448), minus 0.35.
      EXPECT_LT(r.reward[0], 0.448F - 0.35F + 1e-3F);
    }
  }
  EXPECT_TRUE(collided);
  EXPECT_EQ(arena.metrics().collisions, 2);
  EXPECT_GT(arena.metrics().danger_rate_agents, 0.0);
  EXPECT_EQ(arena.metrics().danger_rate_agents, arena.metrics().danger_rate);
  EXPECT_EQ(arena.metrics().danger_rate_obstacles, 0.0);
}

// The fixed layout (arena.random off, the default) is bit-identical to the
// arena before the random layouts existed: SHA-256 of every observation,
// reward, flag and collision count of 3 episodes in each of 4 scenarios, and
// of their metrics, recorded on the code before the change (commit 1655edc).
// Actions mix go-to-goal and seeded noise so that episodes see arrivals,
// danger and walls. The digests depend on the floating-point code the compiler
// emits (-O3 -march=native on x86-64 here): a build for another CPU may need
// them re-recorded from the failure message, on code known to be unchanged.
std::string fixed_layout_trace_digest(const ScenarioConfig& config, std::uint64_t seed_base) {
  Sha256 hash;
  Arena arena(config);
  const auto n = static_cast<std::size_t>(arena.num_agents());
  std::vector<float> actions(2 * n);
  for (std::uint64_t episode = 0; episode < 3; ++episode) {
    const std::uint64_t seed = derive_seed(seed_base, episode);
    arena.reset(seed);
    Rng noise(seed ^ 0x5EEDULL);
    hash.update(arena.observations(), n * static_cast<std::size_t>(arena.obs_dim()) * sizeof(float));
    while (!arena.done()) {
      for (std::size_t i = 0; i < n; ++i) {
        const auto goal = go_to_goal(arena.agent_kinematics(static_cast<int>(i)), arena.goal(static_cast<int>(i)));
        // Top 24 bits as a float in [-1, 1): the same on every standard library.
        const float a = static_cast<float>(noise() >> 40) * 0x1.0p-23F - 1.0F;
        const float b = static_cast<float>(noise() >> 40) * 0x1.0p-23F - 1.0F;
        actions[2 * i] = i % 3 == 0 ? a : 0.7F * goal[0] + 0.3F * a;
        actions[2 * i + 1] = i % 3 == 0 ? b : 0.7F * goal[1] + 0.3F * b;
      }
      arena.step(actions.data());
      const StepResult& r = arena.last_step();
      hash.update(arena.observations(), n * static_cast<std::size_t>(arena.obs_dim()) * sizeof(float));
      hash.update(r.reward.data(), n * sizeof(float));
      hash.update(r.terminal.data(), n);
      hash.update(r.truncated.data(), n);
      hash.update(r.active_before.data(), n);
      hash.update(r.danger.data(), n);
      hash.update(r.danger_kinds.data(), n);
      hash.update(r.arrived.data(), n);
      hash.update(r.collisions.data(), n * sizeof(int));
    }
    const EpisodeMetrics m = arena.metrics();
    const double numbers[] = {m.success ? 1.0 : 0.0,     static_cast<double>(m.steps),
                              static_cast<double>(m.num_arrived), m.danger_rate,
                              m.danger_rate_agents,           m.danger_rate_obstacles,
                              m.danger_rate_walls,            static_cast<double>(m.collisions),
                              m.mean_path_length,             m.mean_return};
    hash.update(numbers, sizeof(numbers));
    const int truncated = arena.truncated() ? 1 : 0;
    hash.update(&truncated, sizeof(truncated));
  }
  return hash.hex();
}

TEST(ArenaTest, FixedLayoutTracesAreBitIdenticalToBeforeRandomLayouts) {
  ScenarioConfig jitter_stop;  // the training/evaluation defaults: 10 agents, jitter, stop mode
  ScenarioConfig symmetric;
  symmetric.starts.jitter = false;
  ScenarioConfig continue_mode;
  continue_mode.episode.arrival_mode = ArrivalMode::kContinue;
  continue_mode.episode.max_steps = 400;
  continue_mode.reward.c_proximity = -0.2;
  continue_mode.reward.proximity_margin = 0.04;
  ScenarioConfig five;
  five.agents.num_agents = 5;
  const std::string digests[4] = {fixed_layout_trace_digest(jitter_stop, 11),
                                  fixed_layout_trace_digest(symmetric, 12),
                                  fixed_layout_trace_digest(continue_mode, 13),
                                  fixed_layout_trace_digest(five, 14)};
  const char* expected[4] = {
      "269d89d7185390aad2a84f824fa18de4fa76b7ef81bd77fb521b0ea98152b0cc",
      "290ff94744f04a737c61a8c1c0b88dbea04fdc5d01f3dc7db0fe7ebdc935e2cf",
      "1fe9db6b9932acc9af8b777c2c90f4f64a04fb85778f53af239467cba59c000d",
      "8a038093ab7fba41b076bba69d4fe019c11cbe258c5007c7693e9597396ff558",
  };
  for (int k = 0; k < 4; ++k) EXPECT_EQ(digests[k], expected[k]) << "scenario " << k;
}

TEST(ArenaBatchTest, GathersObservationsAndStepsEveryArena) {
  const ScenarioConfig config;
  ArenaBatch batch(config, 3, 77);
  EXPECT_EQ(batch.total_agents(), 30);
  EXPECT_EQ(batch.agent_offset(2), 20);
  EXPECT_EQ(batch.arena(1).seed(), derive_seed(77, 1));
  Arena reference(config);
  reference.reset(derive_seed(77, 2));
  std::vector<float> actions(60);
  for (std::size_t k = 0; k < actions.size(); ++k) actions[k] = 0.5F * std::sin(static_cast<float>(k));
  for (int t = 0; t < 30; ++t) {
    batch.step(actions.data());
    reference.step(actions.data() + 40);
  }
  const int dim = batch.obs_dim();
  for (int k = 0; k < 3; ++k) {
    EXPECT_TRUE(std::equal(batch.arena(k).observations(),
                           batch.arena(k).observations() + 10 * dim,
                           batch.observations() + batch.agent_offset(k) * dim));
  }
  EXPECT_TRUE(std::equal(reference.observations(), reference.observations() + 10 * dim,
                         batch.observations() + 20 * dim));
  batch.reset(0, 1234);
  EXPECT_EQ(batch.arena(0).step_count(), 0);
  EXPECT_TRUE(std::equal(batch.arena(0).observations(), batch.arena(0).observations() + 10 * dim,
                         batch.observations()));
}

}  // namespace
}  // namespace mact::common
