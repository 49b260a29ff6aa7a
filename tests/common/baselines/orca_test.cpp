#include "common/baselines/orca.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "common/baselines/vec2_ops.h"
#include "common/util/config_error.h"
#include "common/util/rng.h"
#include "tests/common/baselines/run_episode.h"

namespace mact::common {
namespace {

using namespace vec2_ops;

// How far v lies on the forbidden (right) side of the line; <= 0 when satisfied.
double violation(const OrcaLine& line, Vec2 v) { return det(line.direction, line.point - v); }

// Half-plane {v : v . normal <= offset} as an ORCA line.
OrcaLine upper_bound(Vec2 normal, double offset) {
  return {offset * normal, left_perp(normal)};
}

TEST(OrcaLinearProgramTest, TextbookCornerByHand) {
  // x <= 0.5 and y >= 0.2 inside |v| <= 1; preferred (2, 0): the optimum is
  // the corner (0.5, 0.2).
  const std::vector<OrcaLine> lines = {upper_bound({1.0, 0.0}, 0.5), upper_bound({0.0, -1.0}, -0.2)};
  Vec2 result;
  EXPECT_EQ(linear_program2(lines, 1.0, {2.0, 0.0}, false, result), lines.size());
  EXPECT_NEAR(result.x, 0.5, 1e-12);
  EXPECT_NEAR(result.y, 0.2, 1e-12);
  // Preferred velocity already feasible: returned unchanged.
  EXPECT_EQ(linear_program2(lines, 1.0, {0.1, 0.3}, false, result), lines.size());
  EXPECT_NEAR(result.x, 0.1, 1e-12);
  EXPECT_NEAR(result.y, 0.3, 1e-12);
  // Outside the speed disc and feasible: clipped onto the disc.
  EXPECT_EQ(linear_program2(lines, 1.0, {-3.0, 4.0}, false, result), lines.size());
  EXPECT_NEAR(result.x, -0.6, 1e-12);
  EXPECT_NEAR(result.y, 0.8, 1e-12);
}

TEST(OrcaLinearProgramTest, InfeasibleFallsBackToLeastViolation) {
  // x <= -0.5 and x >= 0.5 contradict each other: LP2 fails on line 1 and
  // LP3 (both soft) puts x at 0, violating each by 0.5.
  const std::vector<OrcaLine> lines = {upper_bound({1.0, 0.0}, -0.5), upper_bound({-1.0, 0.0}, -0.5)};
  Vec2 result;
  const std::size_t failed = linear_program2(lines, 1.0, {0.3, 0.0}, false, result);
  EXPECT_EQ(failed, 1U);
  std::vector<OrcaLine> projected;
  linear_program3(lines, 0, failed, 1.0, result, projected);
  EXPECT_NEAR(result.x, 0.0, 1e-9);
  EXPECT_NEAR(violation(lines[0], result), 0.5, 1e-9);
  EXPECT_NEAR(violation(lines[1], result), 0.5, 1e-9);
  // With the first line hard, it stays satisfied.
  linear_program2(lines, 1.0, {0.3, 0.0}, false, result);
  linear_program3(lines, 1, failed, 1.0, result, projected);
  EXPECT_LE(violation(lines[0], result), 1e-9);
  EXPECT_NEAR(result.x, -0.5, 1e-9);
}

TEST(OrcaLinearProgramTest, RandomFeasibleInstancesSatisfyEveryHalfPlaneOptimally) {
  Rng rng(20260425);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> angle(-3.14159265358979, 3.14159265358979);
  std::uniform_int_distribution<int> count(1, 12);
  int checked = 0;
  for (int instance = 0; instance < 2000; ++instance) {
    const double radius = 0.05 + 0.2 * (unit(rng) + 1.0);
    // A witness velocity strictly inside the disc; every line keeps it feasible.
    const double witness_angle = angle(rng);
    const double witness_radius = 0.9 * radius * 0.5 * (unit(rng) + 1.0);
    const Vec2 witness{witness_radius * std::cos(witness_angle), witness_radius * std::sin(witness_angle)};
    std::vector<OrcaLine> lines(static_cast<std::size_t>(count(rng)));
    for (OrcaLine& line : lines) {
      const double a = angle(rng);
      line.direction = {std::cos(a), std::sin(a)};
      const double inside = 0.3 * radius * 0.5 * (unit(rng) + 1.0);  // witness this far inside
      line.point = witness - inside * left_perp(line.direction) + unit(rng) * line.direction;
    }
    const Vec2 preferred{1.5 * radius * unit(rng), 1.5 * radius * unit(rng)};
    Vec2 result;
    ASSERT_EQ(linear_program2(lines, radius, preferred, false, result), lines.size())
        << "instance " << instance;
    for (const OrcaLine& line : lines) EXPECT_LE(violation(line, result), 1e-5) << instance;
    EXPECT_LE(norm(result), radius + 1e-9) << instance;
    // Optimal: no farther from the preferred velocity than the witness.
    EXPECT_LE(norm(result - preferred), norm(witness - preferred) + 1e-9) << instance;
    ++checked;
  }
  EXPECT_EQ(checked, 2000);
}

TEST(OrcaTest, HalfPlanesFollowTheReciprocalConstruction) {
  // Head-on: neighbour 0.3 m ahead closing at 0.2 m/s, combined radius 0.1 m,
  // tau 2 s: the relative velocity is inside the truncated VO (legs side).
  OrcaAgent agent;
  agent.velocity = {0.1, 0.0};
  agent.preferred_velocity = {0.1, 0.0};
  agent.radius = 0.05;
  agent.max_speed = 0.14;
  const OrcaNeighbour neighbour{{0.3, 0.0}, {-0.1, 0.0}, 0.05};
  const OrcaLine line = orca_agent_line(agent, neighbour, 2.0, 0.032);
  EXPECT_NEAR(norm(line.direction), 1.0, 1e-12);
  // The current velocity violates it (collision course)...
  EXPECT_GT(violation(line, agent.velocity), 0.0);
  // ...and the velocity ORCA picks satisfies it, inside the speed disc.
  OrcaWorkspace workspace;
  const Vec2 chosen = orca_velocity(agent, std::span(&neighbour, 1), {}, {}, OrcaParams{}, workspace);
  EXPECT_LE(violation(line, chosen), 1e-9);
  EXPECT_LE(norm(chosen), agent.max_speed + 1e-12);
  // Moving by the full u leaves the VO: the relative velocity lands on the leg,
  // i.e. parallel to a tangent of the combined disc seen from the agent.
  const Vec2 u = 2.0 * (line.point - agent.velocity);
  const Vec2 new_relative = (agent.velocity + u) - neighbour.velocity;
  const double tangent_angle = std::asin(0.1 / 0.3);
  EXPECT_NEAR(std::abs(std::atan2(new_relative.y, new_relative.x)), tangent_angle, 1e-9);
  // A static disc with the same relative velocity: the agent takes all of u,
  // so its current velocity violates the disc's line twice as much.
  OrcaAgent fast = agent;
  fast.velocity = {0.2, 0.0};
  const OrcaLine disc_line = orca_disc_line(fast, {{0.3, 0.0}, 0.05}, 2.0, 0.032);
  EXPECT_NEAR(violation(disc_line, fast.velocity), 2.0 * violation(line, agent.velocity), 1e-12);
}

TEST(OrcaTest, WallLineBoundsTheApproachSpeed) {
  OrcaAgent agent;
  agent.radius = 0.05;
  const OrcaLine line = orca_wall_line(agent, {{0.0, 1.0}, 0.15}, 1.0);
  // Reaching the wall (gap 0.1 m) in 1 s needs 0.1 m/s towards it.
  EXPECT_NEAR(violation(line, {0.3, 0.1}), 0.0, 1e-12);
  EXPECT_LT(violation(line, {0.0, 0.09}), 0.0);
  EXPECT_GT(violation(line, {0.0, 0.11}), 0.0);
}

TEST(OrcaTest, PreferredVelocityDetoursAroundBlockingDiscs) {
  const std::vector<OrcaDisc> ahead = {{{0.5, 0.0}, 0.1}};
  // Dead ahead: the tie goes right, onto the tangent of the disc inflated by 0.05 m.
  Vec2 p = around_discs({0.14, 0.0}, 1.0, ahead, 0.05);
  EXPECT_NEAR(norm(p), 0.14, 1e-12);
  EXPECT_NEAR(std::atan2(p.y, p.x), -std::asin(0.15 / 0.5), 1e-12);
  // A disc a little to the left is passed on the right, one to the right on the left.
  p = around_discs({0.14, 0.0}, 1.0, std::vector<OrcaDisc>{{{0.5, 0.05}, 0.1}}, 0.05);
  EXPECT_LT(p.y, 0.0);
  p = around_discs({0.14, 0.0}, 1.0, std::vector<OrcaDisc>{{{0.5, -0.05}, 0.1}}, 0.05);
  EXPECT_GT(p.y, 0.0);
  // Past the goal, or missed by the ray: unchanged.
  p = around_discs({0.14, 0.0}, 0.2, ahead, 0.05);
  EXPECT_EQ(p.y, 0.0);
  p = around_discs({0.14, 0.0}, 1.0, std::vector<OrcaDisc>{{{0.5, 0.3}, 0.1}}, 0.05);
  EXPECT_EQ(p.y, 0.0);
  // Roundabout rule: a disc 0.02 m right of the line (inflated radius 0.15)
  // is passed on the left without it, on the right with share 0.5 (0.02 <
  // 0.075), and on the left again when it lies outside the share (0.1 > 0.075).
  const std::vector<OrcaDisc> right_of_line = {{{0.5, -0.02}, 0.1}};
  EXPECT_GT(around_discs({0.14, 0.0}, 1.0, right_of_line, 0.05, 0.0).y, 0.0);
  EXPECT_LT(around_discs({0.14, 0.0}, 1.0, right_of_line, 0.05, 0.5).y, 0.0);
  EXPECT_GT(around_discs({0.14, 0.0}, 1.0, std::vector<OrcaDisc>{{{0.5, -0.1}, 0.1}}, 0.05, 0.5).y, 0.0);
}

TEST(OrcaTest, ConfigValidationNamesTheField) {
  OrcaConfig config;
  config.time_horizon = 0.0;
  try {
    config.validate();
    FAIL() << "no throw";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("orca.time_horizon"), std::string::npos) << e.what();
  }
  ScenarioConfig scenario;
  OrcaConfig far;
  far.neighbour_distance = 0.5;  // beyond the 0.4 m perception range
  EXPECT_THROW(OrcaPolicy(scenario, far), ConfigError);
}

ScenarioConfig empty_arena(int agents) {
  ScenarioConfig config;
  config.agents.num_agents = agents;
  config.arena.obstacles.clear();
  config.starts.jitter = false;
  return config;
}

TEST(OrcaTest, TwoAgentsHeadOnSwapWithoutDanger) {
  const ScenarioConfig config = empty_arena(2);
  OrcaPolicy policy(config);
  const auto outcome = testing::run_episode(config, policy, 1);
  const EpisodeMetrics& m = outcome.metrics;
  EXPECT_TRUE(m.success);
  EXPECT_EQ(m.danger_rate, 0.0);
  EXPECT_EQ(m.collisions, 0);
  EXPECT_GT(outcome.min_agent_distance, config.danger.agent_distance);
  std::printf("head-on: %d steps, min centre distance %.4f m, extra distance %.3f m\n", m.steps,
              outcome.min_agent_distance, m.mean_extra_distance);
}

// Evaluation seed #21 of the 5-agent scenario (mact::common::evaluation_seeds,
// base 0xE7A1'0000'0000'0000): two agents whose lines to the goal pass almost
// through the central cylinder detour it on the same (east) side from opposite
// ends, under the far-side rule, and block each other there until the step
// limit. The roundabout rule sends them round opposite sides.
TEST(OrcaTest, RoundaboutRuleSolvesTheCentralCylinderDeadlock) {
  ScenarioConfig config;
  config.agents.num_agents = 5;  // the defaults are scenario_5.yaml's
  const std::uint64_t seed = 0xE7A1'0000'0000'0000ULL + 21;
  int far_side_successes = -1;
  for (double share : {0.0, 0.5}) {
    OrcaConfig orca;
    orca.roundabout_share = share;
    OrcaPolicy policy(config, orca);
    const auto outcome = testing::run_episode(config, policy, seed);
    int arrived = 0;
    for (const auto& a : outcome.metrics.agents) arrived += a.arrived ? 1 : 0;
    std::printf("roundabout_share %.1f: %d/5 arrived, %d steps, collisions %d\n", share, arrived,
                outcome.metrics.steps, outcome.metrics.collisions);
    if (share == 0.0) {
      far_side_successes = arrived;
    } else {
      EXPECT_TRUE(outcome.metrics.success);
      EXPECT_EQ(outcome.metrics.collisions, 0);
    }
  }
  EXPECT_LT(far_side_successes, 5);  // the case really is the deadlock
}

TEST(OrcaTest, SingleAgentReachesItsGoal) {
  ScenarioConfig config = empty_arena(1);
  config.starts.jitter = true;  // any heading, so it must turn first
  OrcaPolicy policy(config);
  for (std::uint64_t seed : {1ULL, 2ULL, 3ULL}) {
    const auto outcome = testing::run_episode(config, policy, seed);
    EXPECT_TRUE(outcome.metrics.success) << seed;
    EXPECT_EQ(outcome.metrics.collisions, 0) << seed;
    // Straight 1.7 m at 0.14 m/s is ~380 steps; turning first costs a few dozen.
    EXPECT_LT(outcome.metrics.steps, 500) << seed;
  }
}

// The default 5-agent scenario on the fixed seeds derive_seed(7, 0..4), as
// measured at commit 0b000e4: every episode solved in 429-455 steps,
// danger-state rate 0 and no collision; closest approaches 0.136 m between
// agents (danger below 0.08 m) and 0.171 m to a cylinder centre (below 0.15 m).
TEST(OrcaTest, DefaultFiveAgentScenarioReport) {
  ScenarioConfig config;
  config.agents.num_agents = 5;
  OrcaPolicy policy(config);
  for (std::uint64_t e = 0; e < 5; ++e) {
    SCOPED_TRACE("seed derive_seed(7, " + std::to_string(e) + ")");
    const auto outcome = testing::run_episode(config, policy, derive_seed(7, e));
    EXPECT_TRUE(outcome.metrics.success);
    EXPECT_LT(outcome.metrics.steps, 550);
    EXPECT_EQ(outcome.metrics.danger_rate, 0.0);
    EXPECT_EQ(outcome.metrics.collisions, 0);
    EXPECT_GT(outcome.min_agent_distance, config.danger.agent_distance + 0.04);
    EXPECT_GT(outcome.min_obstacle_distance, config.danger.obstacle_distance + 0.015);
  }
}

}  // namespace
}  // namespace mact::common
