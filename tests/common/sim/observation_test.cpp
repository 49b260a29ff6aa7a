#include "common/sim/observation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

namespace mact::common {
namespace {

struct Scene {
  ScenarioConfig config;
  ObservationSpec spec = make_observation_spec(config);
  std::vector<NeighbourState> agents;
  std::vector<Obstacle> obstacles;
  std::vector<float> out = std::vector<float>(static_cast<std::size_t>(spec.dim()), -7.0F);

  void build(const AgentKinematics& self, Vec2 goal) {
    ObservationInput input;
    input.self = self;
    input.goal = goal;
    input.agents = agents;
    input.obstacles = obstacles;
    input.arena_half_size = 1.0;
    build_observation(spec, input, out.data());
  }
  float neighbour(int slot, int feature) const {
    return out[static_cast<std::size_t>(spec.neighbour_offset() + 5 * slot + feature)];
  }
  float obstacle(int slot, int feature) const {
    return out[static_cast<std::size_t>(spec.obstacle_offset() + 3 * slot + feature)];
  }
};

NeighbourState agent_at(double x, double y, double vx = 0.0, double vy = 0.0) {
  NeighbourState n;
  n.kinematics.x = x;
  n.kinematics.y = y;
  n.kinematics.vx = vx;
  n.kinematics.vy = vy;
  return n;
}

TEST(ObservationTest, DefaultDimAndLayout) {
  const ObservationSpec spec = make_observation_spec(ScenarioConfig{});
  EXPECT_EQ(spec.dim(), 6 + 6 + 5 * 6 + 3 * 3 + 4);
  EXPECT_EQ(spec.neighbour_offset(), 12);
  EXPECT_EQ(spec.obstacle_offset(), 42);
  EXPECT_EQ(spec.wall_offset(), 51);
}

TEST(ObservationTest, NeighbourAt039IsSeenAt041IsNot) {
  Scene scene;
  scene.agents = {agent_at(0.39, 0.0)};
  scene.build({}, {0.5, 0.0});
  EXPECT_EQ(scene.neighbour(0, 4), 1.0F);
  EXPECT_NEAR(scene.neighbour(0, 0), 0.39 / 0.4, 1e-6);
  EXPECT_NEAR(scene.neighbour(0, 1), 0.0, 1e-6);
  scene.agents = {agent_at(0.0, -0.41)};
  scene.build({}, {0.5, 0.0});
  for (int f = 0; f < 5; ++f) EXPECT_EQ(scene.neighbour(0, f), 0.0F) << f;
}

TEST(ObservationTest, ObstacleAt039IsSeenAt041IsNot) {
  Scene scene;
  scene.obstacles = {{0.0, 0.39, 0.1}};
  scene.build({}, {0.5, 0.0});
  EXPECT_EQ(scene.obstacle(0, 2), 1.0F);
  EXPECT_NEAR(scene.obstacle(0, 1), 0.39 / 0.4, 1e-6);
  scene.obstacles = {{-0.41, 0.0, 0.1}};
  scene.build({}, {0.5, 0.0});
  for (int f = 0; f < 3; ++f) EXPECT_EQ(scene.obstacle(0, f), 0.0F) << f;
}

TEST(ObservationTest, RobotFrameAndNearestFirst) {
  Scene scene;
  // Robot at (0.1, 0.2) facing +y: world +y is robot +x, world +x is robot -y.
  AgentKinematics self;
  self.x = 0.1;
  self.y = 0.2;
  self.heading = std::numbers::pi / 2;
  self.v = 0.07;
  self.omega = -1.0;
  self.vx = 0.0;
  self.vy = 0.07;
  scene.agents = {agent_at(0.1 + 0.3, 0.2), agent_at(0.1, 0.2 + 0.1, 0.0, -0.07)};
  scene.build(self, {0.1, 0.7});
  const ObservationSpec& spec = scene.spec;
  // Goal straight ahead 0.5 m.
  EXPECT_NEAR(scene.out[0], 0.5, 1e-6);
  EXPECT_NEAR(scene.out[1], 0.0, 1e-6);
  EXPECT_NEAR(scene.out[2], 0.5, 1e-6);
  EXPECT_NEAR(scene.out[3], 1.0, 1e-6);
  EXPECT_NEAR(scene.out[4], 0.0, 1e-6);
  EXPECT_NEAR(scene.out[5], 1.0, 1e-6);
  // Self.
  EXPECT_NEAR(scene.out[6], 0.1, 1e-6);
  EXPECT_NEAR(scene.out[7], 0.2, 1e-6);
  EXPECT_NEAR(scene.out[8], 0.0, 1e-6);
  EXPECT_NEAR(scene.out[9], 1.0, 1e-6);
  EXPECT_NEAR(scene.out[10], 0.5, 1e-6);
  EXPECT_NEAR(scene.out[11], -1.0 / spec.turn_rate_scale, 1e-6);
  // Nearest neighbour first: the one 0.1 m ahead, closing at 0.14 m/s.
  EXPECT_NEAR(scene.neighbour(0, 0), 0.25, 1e-6);
  EXPECT_NEAR(scene.neighbour(0, 1), 0.0, 1e-6);
  EXPECT_NEAR(scene.neighbour(0, 2), -0.5, 1e-6);
  EXPECT_NEAR(scene.neighbour(0, 3), 0.0, 1e-6);
  // Second: 0.3 m to world +x = robot right (-y).
  EXPECT_NEAR(scene.neighbour(1, 0), 0.0, 1e-6);
  EXPECT_NEAR(scene.neighbour(1, 1), -0.75, 1e-6);
  // Relative velocity (0, -0.07) world = (-0.07, 0) robot frame.
  EXPECT_NEAR(scene.neighbour(1, 2), -0.25, 1e-6);
  EXPECT_NEAR(scene.neighbour(1, 3), 0.0, 1e-6);
  EXPECT_EQ(scene.neighbour(2, 4), 0.0F);
  // Walls: +x at 0.9 -> clipped 1; -x at 1.1 -> 1; +y at 0.8 -> 1; -y 1.2 -> 1.
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(scene.out[static_cast<std::size_t>(spec.wall_offset() + k)], 1.0, 1e-6);
  }
}

TEST(ObservationTest, GoalDirectionStaysUnitNearTheGoalAndWallsClip) {
  Scene scene;
  AgentKinematics self;
  self.x = 0.9;
  self.y = -0.75;
  scene.build(self, {0.9, -0.751});  // 1 mm to the robot's right
  EXPECT_NEAR(scene.out[3], 0.0, 1e-5);
  EXPECT_NEAR(scene.out[4], -1.0, 1e-5);
  EXPECT_NEAR(scene.out[5], 0.001 / 0.2, 1e-6);
  const int w = scene.spec.wall_offset();
  EXPECT_NEAR(scene.out[static_cast<std::size_t>(w + 0)], 0.1 / 0.4, 1e-6);
  EXPECT_NEAR(scene.out[static_cast<std::size_t>(w + 1)], 1.0, 1e-6);
  EXPECT_NEAR(scene.out[static_cast<std::size_t>(w + 2)], 1.0, 1e-6);
  EXPECT_NEAR(scene.out[static_cast<std::size_t>(w + 3)], 0.25 / 0.4, 1e-6);
}

TEST(ObservationTest, KeepsOnlyKNearestAndSkipsSelf) {
  Scene scene;
  for (int j = 0; j < 9; ++j) scene.agents.push_back(agent_at(0.03 * (9 - j), 0.0));
  ObservationInput input;
  input.agents = scene.agents;
  input.self = scene.agents[8].kinematics;  // at (0.03, 0)
  input.self_index = 8;
  input.goal = {0.5, 0.0};
  build_observation(scene.spec, input, scene.out.data());
  for (int k = 0; k < 6; ++k) {
    EXPECT_EQ(scene.neighbour(k, 4), 1.0F);
    EXPECT_NEAR(scene.neighbour(k, 0), 0.03 * (k + 1) / 0.4, 1e-6) << k;
  }
}

TEST(ObservationTest, SlotJumpLimitsTellAChangeOfOccupantFromMotion) {
  Scene scene;
  const std::vector<float> limits = slot_jump_limits(scene.spec, 0.25F);
  ASSERT_EQ(limits.size(), scene.out.size());
  int limited = 0;
  for (float l : limits) limited += std::isfinite(l) ? 1 : 0;
  EXPECT_EQ(limited, 3 * (scene.spec.max_neighbours + scene.spec.max_obstacles));
  const AgentKinematics self{};  // at the origin, heading along x
  auto observe = [&](std::vector<NeighbourState> agents) {
    scene.agents = std::move(agents);
    scene.build(self, {0.5, 0.0});
    return scene.out;
  };
  auto same_objects = [&](const std::vector<float>& a, const std::vector<float>& b) {
    for (std::size_t j = 0; j < a.size(); ++j) {
      if (std::abs(a[j] - b[j]) > limits[j]) return false;
    }
    return true;
  };
  scene.obstacles = {Obstacle{0.0, 0.3, 0.11}};
  const auto before = observe({agent_at(0.20, 0.0), agent_at(0.0, -0.21)});
  // Both neighbours move 1 cm and turn their velocity: the same objects.
  EXPECT_TRUE(same_objects(before, observe({agent_at(0.21, 0.0, 0.14, 0.0), agent_at(0.0, -0.22, 0.0, 0.14)})));
  // The nearer one moves 2 cm away: slot 0 now holds the other neighbour.
  EXPECT_FALSE(same_objects(before, observe({agent_at(0.22, 0.0), agent_at(0.0, -0.21)})));
  // A third neighbour enters the range: a presence flag changes.
  EXPECT_FALSE(same_objects(before, observe({agent_at(0.20, 0.0), agent_at(0.0, -0.21), agent_at(-0.39, 0.0)})));
}

TEST(ObservationTest, EveryFieldChangesTheHash) {
  const ObservationSpec base = make_observation_spec(ScenarioConfig{});
  const std::vector<std::function<void(ObservationSpec&)>> changes = {
      [](ObservationSpec& s) { s.version += 1; },
      [](ObservationSpec& s) { s.max_neighbours += 1; },
      [](ObservationSpec& s) { s.max_obstacles += 1; },
      [](ObservationSpec& s) { s.perception_range += 0.01; },
      [](ObservationSpec& s) { s.goal_scale *= 2.0; },
      [](ObservationSpec& s) { s.goal_distance_clip += 0.5; },
      [](ObservationSpec& s) { s.near_goal_radius += 0.05; },
      [](ObservationSpec& s) { s.position_scale *= 1.5; },
      [](ObservationSpec& s) { s.speed_scale *= 1.5; },
      [](ObservationSpec& s) { s.turn_rate_scale *= 1.5; },
      [](ObservationSpec& s) { s.relative_speed_scale *= 1.5; },
  };
  EXPECT_EQ(base.hash(), make_observation_spec(ScenarioConfig{}).hash());
  for (std::size_t k = 0; k < changes.size(); ++k) {
    ObservationSpec changed = base;
    changes[k](changed);
    EXPECT_NE(changed.hash(), base.hash()) << "field change " << k;
  }
  ScenarioConfig other;
  other.observation.max_neighbours = 4;
  EXPECT_NE(make_observation_spec(other).hash(), base.hash());
}

// The radius feature (observation.obstacle_radius): 4 floats per obstacle
// slot, cylinders ranked and perceived by their surface.
struct RadiusScene : Scene {
  RadiusScene() {
    config.observation.obstacle_radius = true;
    spec = make_observation_spec(config);
    out.assign(static_cast<std::size_t>(spec.dim()), -7.0F);
  }
  float obstacle(int slot, int feature) const {
    return out[static_cast<std::size_t>(spec.obstacle_offset() + 4 * slot + feature)];
  }
};

TEST(ObservationTest, RadiusFeatureAddsOneFloatPerObstacleSlot) {
  const RadiusScene scene;
  EXPECT_EQ(scene.spec.obstacle_features(), 4);
  EXPECT_EQ(scene.spec.dim(), 6 + 6 + 5 * 6 + 4 * 3 + 4);
  EXPECT_EQ(scene.spec.obstacle_offset(), 42);
  EXPECT_EQ(scene.spec.wall_offset(), 54);
  EXPECT_NE(scene.spec.hash(), make_observation_spec(ScenarioConfig{}).hash());
}

TEST(ObservationTest, RadiusFeatureRanksCylindersBySurface) {
  RadiusScene scene;
  // Centre 0.30 m away, radius 0.14 (surface 0.16 m); centre 0.25 m, radius 0.05
  // (surface 0.20 m); centre 0.52 m, radius 0.14 (surface 0.38 m: seen, though
  // its centre is out of range); centre 0.56, radius 0.14 (surface 0.42: not).
  scene.obstacles = {{0.25, 0.0, 0.05}, {0.0, 0.30, 0.14}, {-0.52, 0.0, 0.14}, {0.0, -0.56, 0.14}};
  scene.build({}, {0.5, 0.0});
  EXPECT_NEAR(scene.obstacle(0, 1), 0.30 / 0.4, 1e-6);  // the large one first
  EXPECT_NEAR(scene.obstacle(0, 2), 0.14 / 0.4, 1e-6);
  EXPECT_EQ(scene.obstacle(0, 3), 1.0F);
  EXPECT_NEAR(scene.obstacle(1, 0), 0.25 / 0.4, 1e-6);
  EXPECT_NEAR(scene.obstacle(1, 2), 0.05 / 0.4, 1e-6);
  EXPECT_NEAR(scene.obstacle(2, 0), -0.52 / 0.4, 1e-6);
  EXPECT_EQ(scene.obstacle(2, 3), 1.0F);
  // Without the feature: the small one first (nearest centre), the far one unseen.
  Scene plain;
  plain.obstacles = scene.obstacles;
  plain.build({}, {0.5, 0.0});
  EXPECT_NEAR(plain.obstacle(0, 0), 0.25 / 0.4, 1e-6);
  EXPECT_NEAR(plain.obstacle(1, 1), 0.30 / 0.4, 1e-6);
  EXPECT_EQ(plain.obstacle(2, 2), 0.0F);
}

TEST(ObservationTest, RadiusFeatureSlotLimitsRefuseAnotherCylinder) {
  RadiusScene scene;
  const std::vector<float> limits = slot_jump_limits(scene.spec, 0.25F);
  ASSERT_EQ(limits.size(), scene.out.size());
  for (int m = 0; m < scene.spec.max_obstacles; ++m) {
    const auto first = static_cast<std::size_t>(scene.spec.obstacle_offset() + 4 * m);
    EXPECT_EQ(limits[first], 0.25F);
    EXPECT_EQ(limits[first + 2], 0.0F);  // the radius: any change is another cylinder
    EXPECT_EQ(limits[first + 3], 0.5F);  // presence
  }
  // Two cylinders at the same place, 2 mm apart in radius: not the same object.
  scene.obstacles = {{0.0, 0.3, 0.100}};
  scene.build({}, {0.5, 0.0});
  const std::vector<float> before = scene.out;
  scene.obstacles = {{0.0, 0.3, 0.102}};
  scene.build({}, {0.5, 0.0});
  int jumped = 0;
  for (std::size_t j = 0; j < before.size(); ++j) jumped += std::abs(before[j] - scene.out[j]) > limits[j] ? 1 : 0;
  EXPECT_EQ(jumped, 1);
}

}  // namespace
}  // namespace mact::common
