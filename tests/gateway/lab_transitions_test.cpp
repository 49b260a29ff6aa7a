#include "gateway/lab_transitions.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "common/replay/continuous_buffer.h"
#include "common/sim/reward.h"
#include "common/util/config_error.h"

namespace mact::gateway {
namespace {

constexpr int kObsDim = 4;
constexpr double kArrival = 0.03;
constexpr std::uint32_t kIncarnation = 77;

// One robot at one control step, by hand.
struct Robot {
  common::Vec2 position;
  common::Vec2 goal{0.5, 0.0};
  std::uint8_t reasons = kStopNone;
  bool observed = true;  // an observation row was built (fresh pose, a policy)
  bool has_position = true;
  common::WheelSpeeds speeds{0.07, 0.07};
  std::uint64_t version = 0;
};

// Feeds LabTransitions one control step at a time; observation rows are
// (robot, call, x, y), so every row is distinct and traceable.
class Lab {
 public:
  explicit Lab(int robots, int chunk_length = 50, common::ScenarioConfig scenario = {})
      : scenario_(std::move(scenario)), lab_(config(chunk_length), kIncarnation, scenario_, kArrival, kObsDim, robots),
        rows_(static_cast<std::size_t>(robots), std::vector<float>(kObsDim)) {}

  static LabTransitionsConfig config(int chunk_length) {
    LabTransitionsConfig c;
    c.publish = true;
    c.actor_id = 1000;
    c.chunk_length = chunk_length;
    return c;
  }

  // One control step; ready chunks move to chunks().
  void step(const std::vector<Robot>& robots) {
    std::vector<LabRobotStep> steps(robots.size());
    for (std::size_t i = 0; i < robots.size(); ++i) {
      const Robot& r = robots[i];
      rows_[i] = {static_cast<float>(i), static_cast<float>(calls_), static_cast<float>(r.position.x),
                  static_cast<float>(r.position.y)};
      LabRobotStep& s = steps[i];
      if (r.observed) s.obs = rows_[i];
      s.has_position = r.has_position;
      s.position = r.position;
      s.goal = r.goal;
      s.reasons = r.reasons;
      s.speeds = r.reasons == kStopNone ? r.speeds : common::WheelSpeeds{};
      s.policy_version = r.version;
    }
    lab_.record(steps);
    ++calls_;
    take();
  }
  void finish() {
    lab_.finish();
    take();
  }
  // The observation row of `robot` at control step `call`, as step() made it.
  static std::vector<float> row(int robot, int call, common::Vec2 p) {
    return {static_cast<float>(robot), static_cast<float>(call), static_cast<float>(p.x), static_cast<float>(p.y)};
  }

  const std::vector<common::TransitionChunk>& chunks() const { return chunks_; }
  const LabTransitions& lab() const { return lab_; }
  const common::ScenarioConfig& scenario() const { return scenario_; }

 private:
  void take() {
    for (const common::TransitionChunk& c : lab_.ready()) chunks_.push_back(c);
    lab_.clear_ready();
  }

  common::ScenarioConfig scenario_;
  LabTransitions lab_;
  std::vector<std::vector<float>> rows_;
  std::vector<common::TransitionChunk> chunks_;
  int calls_ = 0;
};

std::vector<float> obs_row(const common::TransitionChunk& c, int k) {
  const auto begin = c.obs.begin() + static_cast<std::ptrdiff_t>(k) * c.obs_dim;
  return {begin, begin + c.obs_dim};
}

common::Vec2 track(int k) { return {-0.5 + 0.004 * k, 0.0}; }  // 4 mm per step toward (0.5, 0)

TEST(LabTransitionsTest, RewardsAreEq5OfTheEstimatedPositions) {
  // Robot 0 drives along y = 0 past robot 1, which stands (stale, seen at
  // (-0.46, 0.05)): within 0.08 m of it while x < -0.3976.
  Lab lab(2);
  const common::Vec2 standing{-0.46, 0.05};
  constexpr int kSteps = 40;
  for (int k = 0; k <= kSteps; ++k) {
    Robot driver{track(k)};
    if (k == kSteps) driver.reasons = kStopEStop;
    Robot other{standing};
    other.reasons = kStopStalePose;
    other.observed = false;
    lab.step({driver, other});
  }
  ASSERT_EQ(lab.chunks().size(), 1u);
  const common::TransitionChunk& c = lab.chunks()[0];
  ASSERT_EQ(c.steps(), kSteps);
  EXPECT_EQ(c.agent_id, 0u);
  int colliding = 0;
  for (int k = 0; k < kSteps; ++k) {
    const common::Vec2 before = track(k);
    const common::Vec2 after = track(k + 1);
    const std::vector<common::Vec2> positions = {after, standing};
    const int collisions = common::count_collisions(lab.scenario(), positions, 0);
    const double expected = common::compute_reward(
        lab.scenario().reward, kArrival, {std::hypot(0.5 - before.x, before.y), std::hypot(0.5 - after.x, after.y),
                                          collisions, 0.0});
    EXPECT_EQ(c.rewards[static_cast<std::size_t>(k)], static_cast<float>(expected)) << "step " << k;
    // By hand: 100 * 0.004 m of progress, -0.35 per collision.
    const bool near = std::hypot(after.x - standing.x, after.y - standing.y) < 0.08;
    colliding += near ? 1 : 0;
    EXPECT_NEAR(c.rewards[static_cast<std::size_t>(k)], near ? 0.4 - 0.35 : 0.4, 1e-5) << "step " << k;
  }
  EXPECT_EQ(colliding, 25) << "x = -0.496 .. -0.4 are within 0.08 m of (-0.46, 0.05)";
  // The executed action: 0.07 m/s on each wheel is action 0.5 at v_max 0.14.
  for (float a : c.actions) EXPECT_EQ(a, 0.5f);
  EXPECT_EQ(lab.lab().counters().transitions, static_cast<std::uint64_t>(kSteps));
}

TEST(LabTransitionsTest, ActionIsWhatTheSafetyLayerSentNotWhatThePolicyAsked) {
  Lab lab(1);
  Robot r{track(0)};
  r.speeds = {0.035, -0.14};  // e.g. ramped and clamped
  lab.step({r});
  r.position = track(1);
  r.reasons = kStopGeofence;
  lab.step({r});
  ASSERT_EQ(lab.chunks().size(), 1u);
  ASSERT_EQ(lab.chunks()[0].actions.size(), 2u);
  EXPECT_EQ(lab.chunks()[0].actions[0], 0.25f);
  EXPECT_EQ(lab.chunks()[0].actions[1], -1.0f);
}

TEST(LabTransitionsTest, ChunksOfChunkLengthConsecutiveStepsTheLastTruncatedAtAStop) {
  Lab lab(1, 10);
  // Steps 0..25 under the policy, an e-stop at step 26: 26 transitions.
  for (int k = 0; k <= 26; ++k) {
    Robot r{track(k)};
    if (k == 26) r.reasons = kStopEStop;
    lab.step({r});
    // A full chunk waits for the next transition (so the last chunk of a
    // segment always carries its end).
    if (k == 10) {
      EXPECT_EQ(lab.chunks().size(), 0u) << "10 steps complete, held";
    }
    if (k == 11) {
      EXPECT_EQ(lab.chunks().size(), 1u);
    }
  }
  const std::vector<common::TransitionChunk>& chunks = lab.chunks();
  ASSERT_EQ(chunks.size(), 3u);
  const int sizes[3] = {10, 10, 6};
  for (int j = 0; j < 3; ++j) {
    const common::TransitionChunk& c = chunks[static_cast<std::size_t>(j)];
    SCOPED_TRACE("chunk " + std::to_string(j));
    EXPECT_EQ(c.steps(), sizes[j]);
    EXPECT_EQ(c.first_step, static_cast<std::uint32_t>(10 * j));
    EXPECT_EQ(c.actor_id, 1000u);
    EXPECT_EQ(c.incarnation, kIncarnation);
    EXPECT_EQ(c.episode_id, 1u);
    EXPECT_EQ(c.obs_dim, kObsDim);
    EXPECT_EQ(c.act_dim, 2);
    EXPECT_EQ(c.truncated, j == 2);
    for (std::uint8_t t : c.terminals) EXPECT_EQ(t, 0);
    for (int k = 0; k < c.steps(); ++k) EXPECT_EQ(obs_row(c, k), Lab::row(0, 10 * j + k, track(10 * j + k)));
    // The next observation of the last step is the next step's row.
    const int next = 10 * j + c.steps();
    EXPECT_EQ(c.next_obs_last, Lab::row(0, next, track(next)));
  }
  EXPECT_EQ(lab.lab().counters().stops, 1u);
  EXPECT_EQ(lab.lab().counters().episodes, 1u);
}

TEST(LabTransitionsTest, AStaleGapEndsTheSegmentTruncatedAndANewEpisodeStarts) {
  Lab lab(1);
  // Steps 0..4 under the policy; at 5 the pose is stale (no observation:
  // step 4's outcome is unknown); 6..10 under the policy again; e-stop at 11.
  for (int k = 0; k <= 11; ++k) {
    Robot r{track(k)};
    if (k == 5) {
      r.reasons = kStopStalePose;
      r.observed = false;
    }
    if (k == 11) r.reasons = kStopEStop;
    lab.step({r});
  }
  const std::vector<common::TransitionChunk>& chunks = lab.chunks();
  ASSERT_EQ(chunks.size(), 2u);
  EXPECT_EQ(chunks[0].episode_id, 1u);
  EXPECT_EQ(chunks[0].first_step, 0u);
  EXPECT_EQ(chunks[0].steps(), 4) << "steps 0..3; step 4 dropped";
  EXPECT_TRUE(chunks[0].truncated);
  EXPECT_EQ(chunks[0].next_obs_last, Lab::row(0, 4, track(4)));
  EXPECT_EQ(chunks[1].episode_id, 2u) << "a new episode after the gap";
  EXPECT_EQ(chunks[1].first_step, 0u);
  EXPECT_EQ(chunks[1].steps(), 5);
  EXPECT_EQ(obs_row(chunks[1], 0), Lab::row(0, 6, track(6)));
  EXPECT_TRUE(chunks[1].truncated);
  EXPECT_EQ(lab.lab().counters().unknown_outcomes, 1u);
  EXPECT_EQ(lab.lab().counters().episodes, 2u);
  EXPECT_EQ(lab.lab().counters().stops, 2u);
}

TEST(LabTransitionsTest, ArrivalIsTerminalWithTheArrivalReward) {
  for (const bool arrival_terminal : {true, false}) {
    SCOPED_TRACE(arrival_terminal ? "arrival_terminal" : "arrival not terminal");
    common::ScenarioConfig scenario;
    scenario.episode.arrival_terminal = arrival_terminal;
    Lab lab(1, 50, scenario);
    // 6 cm, 4 cm, then 1.41 cm from the goal (0.5, 0): the safety layer
    // latched the arrival (radius 3 cm) at the third step.
    const common::Vec2 path[3] = {{0.44, 0.0}, {0.46, 0.0}, {0.49, 0.01}};
    for (int k = 0; k < 3; ++k) {
      Robot r{path[k]};
      if (k == 2) r.reasons = kStopArrived;
      lab.step({r});
    }
    ASSERT_EQ(lab.chunks().size(), 1u);
    const common::TransitionChunk& c = lab.chunks()[0];
    ASSERT_EQ(c.steps(), 2);
    EXPECT_EQ(c.terminals[0], 0);
    EXPECT_EQ(c.terminals[1], arrival_terminal ? 1 : 0);
    EXPECT_EQ(c.truncated, !arrival_terminal);
    EXPECT_NEAR(c.rewards[0], 100.0 * (0.06 - 0.04), 1e-5) << "outside the radius: progress only";
    // Progress 4 cm - 1.41 cm, and r_arrival = 0.05 on the arrival step.
    EXPECT_NEAR(c.rewards[1], 100.0 * (0.04 - std::hypot(0.01, 0.01)) + 0.05, 1e-5);
    EXPECT_EQ(lab.lab().counters().arrivals, 1u);
    EXPECT_EQ(lab.lab().counters().stops, 0u);
  }
}

TEST(LabTransitionsTest, AHotSwapSplitsTheChunkAndTheEpisodeGoesOn) {
  Lab lab(1);
  for (int k = 0; k <= 10; ++k) {
    Robot r{track(k)};
    r.version = k < 5 ? 0 : 3;
    if (k == 10) r.reasons = kStopShutdown;
    lab.step({r});
  }
  const std::vector<common::TransitionChunk>& chunks = lab.chunks();
  ASSERT_EQ(chunks.size(), 2u);
  EXPECT_EQ(chunks[0].policy_version, 0u);
  EXPECT_EQ(chunks[0].steps(), 5);
  EXPECT_FALSE(chunks[0].truncated);
  EXPECT_EQ(chunks[1].policy_version, 3u);
  EXPECT_EQ(chunks[1].episode_id, chunks[0].episode_id);
  EXPECT_EQ(chunks[1].first_step, 5u);
  EXPECT_EQ(obs_row(chunks[1], 0), chunks[0].next_obs_last);
  EXPECT_TRUE(chunks[1].truncated);
}

TEST(LabTransitionsTest, FinishEndsEveryOpenSegmentTruncated) {
  Lab lab(2);
  for (int k = 0; k < 4; ++k) lab.step({Robot{track(k)}, Robot{{0.0, 0.5 - 0.004 * k}}});
  EXPECT_TRUE(lab.chunks().empty());
  lab.finish();
  ASSERT_EQ(lab.chunks().size(), 2u);
  for (const common::TransitionChunk& c : lab.chunks()) {
    EXPECT_EQ(c.steps(), 3) << "the 4th step's outcome was never seen";
    EXPECT_TRUE(c.truncated);
  }
  EXPECT_EQ(lab.chunks()[1].agent_id, 1u);
  EXPECT_EQ(lab.lab().counters().unknown_outcomes, 2u);
}

// Three robots through stale gaps, e-stops, a hot swap, arrivals and a
// shutdown, cut into chunks of 7: the learner's buffer takes every chunk,
// and continues each segment across its chunks (no gap, no break).
TEST(LabTransitionsTest, TheLearnersBufferAcceptsEveryChunk) {
  Lab lab(3, 7);
  const common::Vec2 goals[3] = {{0.5, 0.0}, {-0.5, 0.3}, {0.0, -0.5}};
  common::Vec2 p[3] = {{-0.5, 0.0}, {0.5, 0.3}, {0.0, 0.5}};
  constexpr int kCalls = 400;
  for (int k = 0; k < kCalls; ++k) {
    std::vector<Robot> robots(3);
    for (int i = 0; i < 3; ++i) {
      Robot& r = robots[static_cast<std::size_t>(i)];
      const double dx = goals[i].x - p[i].x, dy = goals[i].y - p[i].y;
      const double d = std::hypot(dx, dy);
      r.position = p[i];
      r.goal = goals[i];
      r.version = k < 150 ? 0 : 12;
      if (d < kArrival) {
        r.reasons = kStopArrived;
      } else if (i == 0 && k % 60 >= 50) {
        r.reasons = kStopStalePose;
        r.observed = false;
      } else if (i == 1 && k % 45 == 44) {
        r.reasons = kStopEStop;
      }
      if (r.reasons == kStopNone && k < kCalls - 1) {
        const double v = std::min(0.004, d);  // m per step, along the goal direction
        p[i] = {p[i].x + v * dx / d, p[i].y + v * dy / d};
      }
    }
    lab.step(robots);
  }
  lab.finish();
  const LabTransitionsCounters& counters = lab.lab().counters();
  ASSERT_GT(counters.chunks, 20u);
  EXPECT_GE(counters.arrivals, 1u) << "robot 2 reaches its goal (1 m at 4 mm per step)";
  EXPECT_GE(counters.unknown_outcomes, 2u);

  common::ContinuousBufferConfig config;
  config.capacity = 100000;
  config.obs_dim = kObsDim;
  config.act_dim = 2;
  common::ContinuousTransitionBuffer buffer(config);
  int terminals = 0;
  for (const common::TransitionChunk& c : lab.chunks()) {
    EXPECT_EQ(buffer.add_chunk(c), common::ChunkStatus::kAccepted)
        << "agent " << c.agent_id << " episode " << c.episode_id << " step " << c.first_step;
    terminals += c.terminals.back();
  }
  const common::BufferCounters& b = buffer.counters();
  EXPECT_EQ(b.dropped_total(), 0u);
  EXPECT_EQ(b.chunks_accepted, counters.chunks);
  EXPECT_EQ(b.steps_accepted, counters.transitions);
  EXPECT_EQ(b.gaps, 0u);
  EXPECT_EQ(b.continuity_breaks, 0u) << "chunks of one segment continue bit for bit";
  EXPECT_EQ(terminals, static_cast<int>(counters.arrivals));
  EXPECT_EQ(buffer.size(), static_cast<std::int64_t>(counters.transitions));
}

TEST(LabTransitionsTest, ConfigIsValidatedNamingTheField) {
  auto error = [](LabTransitionsConfig c) -> std::string {
    try {
      c.validate("gateway.transitions");
    } catch (const common::ConfigError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(error(LabTransitionsConfig{}), "");
  LabTransitionsConfig c;
  c.actor_id = 0;
  EXPECT_NE(error(c).find("gateway.transitions.actor_id"), std::string::npos) << error(c);
  c = {};
  c.chunk_length = 0;
  EXPECT_NE(error(c).find("gateway.transitions.chunk_length"), std::string::npos) << error(c);
  c.chunk_length = 10001;
  EXPECT_NE(error(c).find("gateway.transitions.chunk_length"), std::string::npos) << error(c);
  c.chunk_length = 10000;
  EXPECT_EQ(error(c), "");
  EXPECT_FALSE(LabTransitionsConfig{}.publish) << "off by default";
}

}  // namespace
}  // namespace mact::gateway
