#include "common/sim/metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace mact::common {
namespace {

// v_max 0.1 m/s, dt 1 s: 0.1 m per step at full speed.
constexpr double kVmax = 0.1;
constexpr double kDt = 1.0;

TEST(EpisodeRecorderTest, HandBuiltTrajectory) {
  const std::vector<Vec2> starts = {{0.0, 0.0}, {1.0, 0.0}};
  const std::vector<Vec2> goals = {{0.3, 0.0}, {1.0, 0.4}};
  // Agent 0: a 0.5 m detour to a 0.3 m goal, arrives at step 5, then stands.
  const std::vector<Vec2> a0 = {{0.1, 0.0}, {0.1, 0.1}, {0.2, 0.1}, {0.3, 0.1},
                                {0.3, 0.0}, {0.3, 0.0}, {0.3, 0.0}};
  const std::vector<int> d0 = {0, 1, 1, 0, 1, 1, 1};  // after arrival: not counted
  // Agent 1: 0.3 m of its 0.4 m, never arrives.
  const std::vector<Vec2> a1 = {{1.0, 0.1}, {1.0, 0.2}, {1.0, 0.2}, {1.0, 0.2},
                                {1.0, 0.3}, {1.0, 0.3}, {1.0, 0.3}};
  // DangerKind masks: obstacle, -, agent + obstacle, wall, -, -, agent.
  const std::vector<int> d1 = {2, 0, 3, 4, 0, 0, 1};

  EpisodeRecorder recorder;
  recorder.begin(starts, goals, kVmax, kDt);
  for (std::size_t t = 0; t < a0.size(); ++t) {
    const std::vector<Vec2> positions = {a0[t], a1[t]};
    const std::vector<std::uint8_t> acted = {static_cast<std::uint8_t>(t < 5 ? 1 : 0), 1};
    const std::vector<std::uint8_t> danger = {static_cast<std::uint8_t>(d0[t]),
                                              static_cast<std::uint8_t>(d1[t])};
    const std::vector<std::uint8_t> arrived = {static_cast<std::uint8_t>(t >= 4 ? 1 : 0), 0};
    const std::vector<float> rewards = {t < 5 ? 1.0F : 9.0F, -0.5F};
    recorder.record_step(positions, acted, danger, arrived, rewards);
  }
  const EpisodeMetrics m = recorder.metrics();
  ASSERT_EQ(m.agents.size(), 2U);
  const AgentMetrics& m0 = m.agents[0];
  EXPECT_TRUE(m0.arrived);
  EXPECT_EQ(m0.steps_to_arrival, 5);
  EXPECT_NEAR(m0.path_length, 0.5, 1e-12);
  EXPECT_NEAR(m0.straight_distance, 0.3, 1e-12);
  EXPECT_NEAR(m0.extra_distance, 0.2, 1e-12);
  EXPECT_EQ(m0.extra_steps, 2);  // 5 - ceil(0.3 / 0.1)
  EXPECT_EQ(m0.steps_before_arrival, 5);
  EXPECT_EQ(m0.danger_steps, 3);
  EXPECT_EQ(m0.collisions, 2);  // entries at steps 2 and 5
  EXPECT_NEAR(m0.episode_return, 5.0, 1e-9);

  const AgentMetrics& m1 = m.agents[1];
  EXPECT_FALSE(m1.arrived);
  EXPECT_EQ(m1.steps_to_arrival, -1);
  EXPECT_NEAR(m1.path_length, 0.3, 1e-12);
  EXPECT_NEAR(m1.extra_distance, -0.1, 1e-12);
  EXPECT_EQ(m1.steps_before_arrival, 7);
  EXPECT_EQ(m1.danger_steps, 4);
  EXPECT_EQ(m1.collisions, 3);  // entries at steps 1, 3 and 7
  EXPECT_EQ(m1.danger_steps_agents, 2);
  EXPECT_EQ(m1.danger_steps_obstacles, 2);
  EXPECT_EQ(m1.danger_steps_walls, 1);
  EXPECT_EQ(m0.danger_steps_agents, 3);  // d0 = 1: danger with an agent
  EXPECT_EQ(m0.danger_steps_obstacles, 0);
  EXPECT_NEAR(m1.episode_return, -3.5, 1e-9);
  EXPECT_NEAR(m1.final_goal_distance, 0.1, 1e-12);  // ends at (1, 0.3), goal (1, 0.4)
  EXPECT_NEAR(m0.final_goal_distance, 0.0, 1e-12);

  EXPECT_FALSE(m.success);
  EXPECT_EQ(m.steps, 7);
  EXPECT_EQ(m.num_arrived, 1);
  EXPECT_DOUBLE_EQ(m.last_arrival_time, -1.0);
  EXPECT_NEAR(m.danger_rate, 7.0 / 12.0, 1e-12);
  EXPECT_NEAR(m.danger_rate_agents, 5.0 / 12.0, 1e-12);  // step 3 of agent 1 counts as both
  EXPECT_NEAR(m.danger_rate_obstacles, 2.0 / 12.0, 1e-12);
  EXPECT_NEAR(m.danger_rate_walls, 1.0 / 12.0, 1e-12);
  EXPECT_EQ(m.collisions, 5);
  EXPECT_NEAR(m.mean_path_length, 0.5, 1e-12);
  EXPECT_NEAR(m.mean_extra_distance, 0.2, 1e-12);
  EXPECT_NEAR(m.mean_extra_steps, 2.0, 1e-12);
  EXPECT_NEAR(m.mean_return, 0.75, 1e-9);
}

TEST(EpisodeRecorderTest, SuccessAndLastArrivalTime) {
  const std::vector<Vec2> starts = {{0.0, 0.0}, {0.0, 1.0}};
  const std::vector<Vec2> goals = {{0.1, 0.0}, {0.25, 1.0}};
  EpisodeRecorder recorder;
  recorder.begin(starts, goals, kVmax, 0.5);  // 0.05 m per step
  const std::vector<std::uint8_t> none = {0, 0};
  const std::vector<float> zero = {0.0F, 0.0F};
  recorder.record_step(std::vector<Vec2>{{0.05, 0.0}, {0.05, 1.0}}, std::vector<std::uint8_t>{1, 1},
                       none, none, zero);
  recorder.record_step(std::vector<Vec2>{{0.1, 0.0}, {0.1, 1.0}}, std::vector<std::uint8_t>{1, 1},
                       none, std::vector<std::uint8_t>{1, 0}, zero);
  EXPECT_FALSE(recorder.metrics().success);
  for (double x : {0.15, 0.2, 0.25}) {
    recorder.record_step(std::vector<Vec2>{{0.1, 0.0}, {x, 1.0}}, std::vector<std::uint8_t>{0, 1},
                         none, std::vector<std::uint8_t>{1, x > 0.24 ? std::uint8_t{1} : std::uint8_t{0}},
                         zero);
  }
  const EpisodeMetrics m = recorder.metrics();
  EXPECT_TRUE(m.success);
  EXPECT_EQ(m.agents[0].extra_steps, 0);
  EXPECT_EQ(m.agents[1].steps_to_arrival, 5);
  EXPECT_EQ(m.agents[1].extra_steps, 0);
  EXPECT_DOUBLE_EQ(m.last_arrival_time, 2.5);
  EXPECT_DOUBLE_EQ(m.danger_rate, 0.0);
  EXPECT_EQ(m.collisions, 0);
}

}  // namespace
}  // namespace mact::common
