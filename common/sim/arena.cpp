#include "common/sim/arena.h"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <span>
#include <utility>

#include "common/check.h"
#include "common/sim/layout.h"
#include "common/sim/reward.h"
#include "common/sim/safety_filter.h"
#include "common/sim/wheels.h"
#include "common/util/rng.h"

namespace mact::common {

namespace {

// Box2D 2.4 is tuned for bodies of 0.1-10 m and keeps contacts about
// b2_linearSlop (5 mm) deep, which is an eighth of an E-puck2's radius. The
// world is simulated in decimetres instead, so slop and skin shrink tenfold
// in metres.
constexpr double kWorldScale = 10.0;

double wrap_angle(double a) {
  a = std::remainder(a, 2.0 * std::numbers::pi);
  return a;
}

b2Vec2 to_world(double x, double y) {
  return b2Vec2(static_cast<float>(x * kWorldScale), static_cast<float>(y * kWorldScale));
}

}  // namespace

struct Arena::Impl {
  explicit Impl(const ScenarioConfig& c) : config(c), spec(make_observation_spec(c)) {
    config.validate();
    const int n = config.agents.num_agents;
    const auto un = static_cast<std::size_t>(n);
    // bodies and positions hold the episode's robots (episode_agents); every
    // other per-agent vector all num_agents slots.
    bodies.assign(un, nullptr);
    agents.assign(un, NeighbourState{});
    positions.assign(un, Vec2{});
    starts.assign(un, Vec2{});
    goals.assign(un, Vec2{});
    goal_distance.assign(un, 0.0);
    active.assign(un, 1);
    arrived.assign(un, 0);
    observations.assign(un * static_cast<std::size_t>(spec.dim()), 0.0F);
    result.reward.assign(un, 0.0F);
    result.terminal.assign(un, 0);
    result.truncated.assign(un, 0);
    result.active_before.assign(un, 0);
    result.danger.assign(un, 0);
    result.danger_kinds.assign(un, 0);
    result.collisions.assign(un, 0);
    result.arrived.assign(un, 0);
    if (!config.arena.random.enabled) obstacles = config.arena.obstacles;
  }

  void build_world() {
    world = std::make_unique<b2World>(b2Vec2(0.0F, 0.0F));
    // Velocities are set every step; sleeping would only add state.
    world->SetAllowSleeping(false);
    // Continuous collision (dynamic vs static) stops a robot at first contact
    // with a wall or cylinder; without it a robot driving in at v_max sinks up
    // to v_max*dt = 4.5 mm into it before the contact is found.
    world->SetContinuousPhysics(true);

    const double h = config.arena.half_size;
    b2BodyDef static_def;
    static_def.type = b2_staticBody;
    b2Body* walls = world->CreateBody(&static_def);
    // Box2D 2.4 chains collide on the right of each edge only: clockwise order
    // puts the solid side inward.
    const b2Vec2 corners[4] = {to_world(-h, h), to_world(h, h), to_world(h, -h),
                               to_world(-h, -h)};
    b2ChainShape chain;
    chain.CreateLoop(corners, 4);
    b2FixtureDef wall_fixture;
    wall_fixture.shape = &chain;
    wall_fixture.friction = 0.0F;
    walls->CreateFixture(&wall_fixture);

    b2Body* cylinders = world->CreateBody(&static_def);
    for (const Obstacle& o : obstacles) {
      b2CircleShape circle;
      circle.m_p = to_world(o.x, o.y);
      circle.m_radius = static_cast<float>(o.radius * kWorldScale);
      b2FixtureDef fixture;
      fixture.shape = &circle;
      fixture.friction = 0.0F;
      cylinders->CreateFixture(&fixture);
    }

    b2CircleShape body_shape;
    body_shape.m_radius = static_cast<float>(config.agents.radius * kWorldScale);
    b2FixtureDef body_fixture;
    body_fixture.shape = &body_shape;
    body_fixture.density = 1.0F;
    body_fixture.friction = 0.0F;
    body_fixture.restitution = 0.0F;
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      b2BodyDef def;
      def.type = b2_dynamicBody;
      def.position = to_world(starts[i].x, starts[i].y);
      def.angle = static_cast<float>(agents[i].kinematics.heading);
      bodies[i] = world->CreateBody(&def);
      bodies[i]->CreateFixture(&body_fixture);
    }
  }

  void reset(std::uint64_t new_seed) {
    seed = new_seed;
    Rng rng(new_seed);
    StartsAndGoals drawn;
    if (config.arena.random.enabled) {
      RandomLayout layout = draw_random_layout(config, rng);
      obstacles = std::move(layout.obstacles);
      start_layout = layout.kind;
      drawn = std::move(layout.agents);
    } else {
      drawn = draw_circle_starts(config, rng);
    }
    const int n = static_cast<int>(drawn.starts.size());
    const auto un = static_cast<std::size_t>(n);
    bodies.assign(un, nullptr);
    positions.assign(un, Vec2{});
    std::fill(observations.begin(), observations.end(), 0.0F);
    for (std::size_t i = un; i < agents.size(); ++i) {
      // Sitting this episode out: at the centre, at rest, inactive, never observed.
      agents[i] = NeighbourState{};
      starts[i] = goals[i] = Vec2{};
      goal_distance[i] = 0.0;
      active[i] = 0;
      arrived[i] = 0;
    }
    for (int i = 0; i < n; ++i) {
      const auto ui = static_cast<std::size_t>(i);
      const double heading_offset = drawn.heading_offsets[ui];
      starts[ui] = drawn.starts[ui];
      goals[ui] = drawn.goals[ui];
      // Positions as Box2D stores them (float), so that observation 0 and the
      // first step start from the same numbers.
      const b2Vec2 p = to_world(starts[ui].x, starts[ui].y);
      starts[ui] = {p.x / kWorldScale, p.y / kWorldScale};
      const double heading = wrap_angle(
          std::atan2(goals[ui].y - starts[ui].y, goals[ui].x - starts[ui].x) + heading_offset);
      AgentKinematics& k = agents[ui].kinematics;
      k = AgentKinematics{};
      k.x = starts[ui].x;
      k.y = starts[ui].y;
      k.heading = static_cast<float>(heading);
      agents[ui].arrived = false;
      positions[ui] = starts[ui];
      goal_distance[ui] = std::hypot(goals[ui].x - k.x, goals[ui].y - k.y);
      active[ui] = 1;
      arrived[ui] = 0;
    }
    build_world();
    std::fill(result.reward.begin(), result.reward.end(), 0.0F);
    std::fill(result.terminal.begin(), result.terminal.end(), 0);
    std::fill(result.truncated.begin(), result.truncated.end(), 0);
    std::fill(result.active_before.begin(), result.active_before.end(), 0);
    std::fill(result.danger.begin(), result.danger.end(), 0);
    std::fill(result.danger_kinds.begin(), result.danger_kinds.end(), 0);
    std::fill(result.collisions.begin(), result.collisions.end(), 0);
    std::fill(result.arrived.begin(), result.arrived.end(), 0);
    step_count = 0;
    filtered_steps = 0;
    done = false;
    any_truncated = false;
    reset_called = true;
    recorder.begin(std::span(starts).first(un), std::span(goals).first(un), config.agents.v_max,
                   config.episode.dt);
    build_observations();
  }

  void set_actions(const float* actions) {
    MACT_CHECK(reset_called) << "Arena::step before reset";
    MACT_CHECK(!done) << "Arena::step on a finished episode (reset first)";
    const double v_max = config.agents.v_max;
    const double axle = config.agents.axle_length;
    if (config.safety_filter.enabled) actions = filter(actions);
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      b2Body* body = bodies[i];
      if (!active[i]) continue;  // Arrived agents are static bodies.
      const float left_raw = actions[2 * i];
      const float right_raw = actions[2 * i + 1];
      MACT_CHECK(std::isfinite(left_raw) && std::isfinite(right_raw))
          << "agent " << i << " action (" << left_raw << ", " << right_raw << ") is not finite";
      const BodyTwist twist = wheels_to_twist(action_to_wheel_speeds(actions + 2 * i, v_max), axle);
      const double v = twist.v;
      const double omega = twist.omega;
      const double angle = body->GetAngle();
      body->SetLinearVelocity(b2Vec2(static_cast<float>(v * std::cos(angle) * kWorldScale),
                                     static_cast<float>(v * std::sin(angle) * kWorldScale)));
      body->SetAngularVelocity(static_cast<float>(omega));
    }
  }

  /// The safety filter's version of `actions` (in filtered_actions), from the
  /// bodies' poses as Box2D holds them.
  const float* filter(const float* actions) {
    const std::size_t n = bodies.size();
    filtered_actions.assign(actions, actions + 2 * n);
    safety_robots.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const b2Vec2 p = bodies[i]->GetPosition();
      safety_robots[i] = {p.x / kWorldScale, p.y / kWorldScale, bodies[i]->GetAngle(), active[i] != 0};
    }
    const SafetyScene scene{safety_robots, obstacles, config.arena.half_size, config.episode.dt};
    filtered_steps += filter_actions(config, scene, filtered_actions.data());
    return filtered_actions.data();
  }

  void advance() {
    MACT_CHECK(reset_called) << "Arena::advance before reset";
    MACT_CHECK(!done) << "Arena::advance on a finished episode (reset first)";
    world->Step(static_cast<float>(config.episode.dt), config.physics.velocity_iterations,
                config.physics.position_iterations);
    ++step_count;

    const std::size_t n = bodies.size();
    for (std::size_t i = 0; i < n; ++i) {
      const b2Body* body = bodies[i];
      const b2Vec2 p = body->GetPosition();
      const b2Vec2 vel = body->GetLinearVelocity();
      const double angle = body->GetAngle();
      AgentKinematics& k = agents[i].kinematics;
      k.x = p.x / kWorldScale;
      k.y = p.y / kWorldScale;
      k.heading = wrap_angle(angle);
      k.vx = vel.x / kWorldScale;
      k.vy = vel.y / kWorldScale;
      k.v = k.vx * std::cos(angle) + k.vy * std::sin(angle);
      k.omega = body->GetAngularVelocity();
      positions[i] = {k.x, k.y};
    }

    const double arrival_radius = config.episode.arrival_radius;
    const bool stop_mode = config.episode.arrival_mode == ArrivalMode::kStop;
    bool all_arrived = true;
    for (std::size_t i = 0; i < n; ++i) {
      const bool acted = active[i] != 0;
      result.active_before[i] = acted ? 1 : 0;
      result.terminal[i] = 0;
      result.truncated[i] = 0;
      if (!acted) {
        result.reward[i] = 0.0F;
        result.danger[i] = 0;
        result.danger_kinds[i] = 0;
        result.collisions[i] = 0;
        result.arrived[i] = arrived[i];
        continue;
      }
      const double previous = goal_distance[i];
      const double d = std::hypot(goals[i].x - positions[i].x, goals[i].y - positions[i].y);
      goal_distance[i] = d;
      const CollisionCounts counts = count_collisions_by_kind(config, obstacles, positions, static_cast<int>(i));
      const int collisions = counts.total();
      result.collisions[i] = collisions;
      result.danger[i] = collisions > 0 ? 1 : 0;
      result.danger_kinds[i] = danger_kinds(counts);
      const bool arrives = d < arrival_radius && !arrived[i];
      result.reward[i] = static_cast<float>(
          compute_reward(config.reward, arrival_radius,
                         {previous, d, collisions, counts.proximity,
                          arrives && stop_mode && config.episode.arrival_terminal}));
      if (arrives) {
        arrived[i] = 1;
        agents[i].arrived = true;
        if (stop_mode) {
          active[i] = 0;
          // The arrived robot stays where it is as an obstacle.
          bodies[i]->SetType(b2_staticBody);
          AgentKinematics& k = agents[i].kinematics;
          k.v = k.omega = k.vx = k.vy = 0.0;
          if (config.episode.arrival_terminal) {
            result.terminal[i] = 1;
          } else {
            result.truncated[i] = 1;
          }
        }
      }
      result.arrived[i] = arrived[i];
    }
    for (std::size_t i = 0; i < n; ++i) all_arrived = all_arrived && arrived[i];
    done = !config.episode.free_running && (all_arrived || step_count >= config.episode.max_steps);
    if (done) {
      for (std::size_t i = 0; i < n; ++i) {
        if (result.active_before[i] && !result.terminal[i]) result.truncated[i] = 1;
      }
    }
    for (std::size_t i = 0; i < n; ++i) any_truncated = any_truncated || result.truncated[i];
    recorder.record_step(positions, std::span(result.active_before).first(n),
                         std::span(result.danger_kinds).first(n), std::span(result.arrived).first(n),
                         std::span(result.reward).first(n));
    build_observations();
  }

  void build_observations() {
    const int dim = spec.dim();
    ObservationInput input;
    input.agents = std::span(agents).first(bodies.size());
    input.obstacles = obstacles;
    input.arena_half_size = config.arena.half_size;
    // The rows of agents sitting the episode out stay zero (reset()).
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      input.self = agents[i].kinematics;
      input.goal = goals[i];
      input.self_index = static_cast<int>(i);
      build_observation(spec, input, observations.data() + i * static_cast<std::size_t>(dim));
    }
  }

  ScenarioConfig config;
  ObservationSpec spec;
  std::unique_ptr<b2World> world;
  std::vector<b2Body*> bodies;
  std::vector<NeighbourState> agents;
  std::vector<Vec2> positions;
  std::vector<Vec2> starts;
  std::vector<Vec2> goals;
  std::vector<double> goal_distance;
  std::vector<std::uint8_t> active;
  std::vector<std::uint8_t> arrived;
  std::vector<float> observations;
  StepResult result;
  // The episode's cylinders: config.arena.obstacles, or the random draw.
  std::vector<Obstacle> obstacles;
  // The safety filter's scratch (config.safety_filter.enabled) and its count of
  // changed actions this episode.
  std::vector<float> filtered_actions;
  std::vector<SafetyRobot> safety_robots;
  int filtered_steps = 0;
  StartLayout start_layout = StartLayout::kCircle;
  EpisodeRecorder recorder;
  std::uint64_t seed = 0;
  int step_count = 0;
  bool done = false;
  bool any_truncated = false;
  bool reset_called = false;
};

Arena::Arena(const ScenarioConfig& config) : impl_(std::make_unique<Impl>(config)) {}
Arena::~Arena() = default;
Arena::Arena(Arena&&) noexcept = default;
Arena& Arena::operator=(Arena&&) noexcept = default;

void Arena::reset(std::uint64_t seed) { impl_->reset(seed); }
void Arena::step(const float* actions) {
  impl_->set_actions(actions);
  impl_->advance();
}
void Arena::set_actions(const float* actions) { impl_->set_actions(actions); }
void Arena::advance() { impl_->advance(); }

int Arena::num_agents() const { return impl_->config.agents.num_agents; }
int Arena::episode_agents() const { return static_cast<int>(impl_->bodies.size()); }
int Arena::obs_dim() const { return impl_->spec.dim(); }
const ObservationSpec& Arena::obs_spec() const { return impl_->spec; }
const ScenarioConfig& Arena::config() const { return impl_->config; }
const float* Arena::observations() const { return impl_->observations.data(); }
const StepResult& Arena::last_step() const { return impl_->result; }
bool Arena::done() const { return impl_->done; }
bool Arena::truncated() const { return impl_->done && impl_->any_truncated; }
int Arena::step_count() const { return impl_->step_count; }
std::uint64_t Arena::seed() const { return impl_->seed; }
EpisodeMetrics Arena::metrics() const {
  EpisodeMetrics m = impl_->recorder.metrics();
  m.filtered_steps = impl_->filtered_steps;
  return m;
}

const AgentKinematics& Arena::agent_kinematics(int i) const {
  MACT_CHECK(i >= 0 && i < num_agents()) << "agent " << i;
  return impl_->agents[static_cast<std::size_t>(i)].kinematics;
}
bool Arena::agent_arrived(int i) const {
  MACT_CHECK(i >= 0 && i < num_agents()) << "agent " << i;
  return impl_->arrived[static_cast<std::size_t>(i)] != 0;
}
bool Arena::agent_active(int i) const {
  MACT_CHECK(i >= 0 && i < num_agents()) << "agent " << i;
  return impl_->active[static_cast<std::size_t>(i)] != 0;
}
Vec2 Arena::goal(int i) const {
  MACT_CHECK(i >= 0 && i < num_agents()) << "agent " << i;
  return impl_->goals[static_cast<std::size_t>(i)];
}
Vec2 Arena::start(int i) const {
  MACT_CHECK(i >= 0 && i < num_agents()) << "agent " << i;
  return impl_->starts[static_cast<std::size_t>(i)];
}
const std::vector<Obstacle>& Arena::obstacles() const { return impl_->obstacles; }
StartLayout Arena::start_layout() const { return impl_->start_layout; }
double Arena::arena_half_size() const { return impl_->config.arena.half_size; }

}  // namespace mact::common
