#include "actor/step_pacer.h"

#include <gtest/gtest.h>

#include <vector>

namespace mact::actor {
namespace {

using Clock = StepPacer::Clock;
using std::chrono::milliseconds;
constexpr milliseconds kStall{50};  // service.pace_stall's default

// Steps a pacer takes after one new version, at the version's instant.
int steps_until_blocked(StepPacer& pacer, Clock::time_point now) {
  int steps = 0;
  while (pacer.may_step(now) && steps < 1000) {
    pacer.stepped();
    ++steps;
  }
  return steps;
}

TEST(StepPacerTest, OffStepsFreely) {
  StepPacer pacer(0.0, 2, kStall);
  const Clock::time_point t0{};
  pacer.on_policy(t0);
  EXPECT_FALSE(pacer.enabled());
  EXPECT_EQ(steps_until_blocked(pacer, t0), 1000);
}

TEST(StepPacerTest, EachVersionBuysItsEnvStepsAndAFractionCarriesOver) {
  // 5 env steps per version, 2 arenas: 2 steps (4 env steps, 1 left), then 3 (6), so 5 on the mean.
  StepPacer pacer(5.0, 2, kStall);
  Clock::time_point t{};
  int total = 0;
  std::vector<int> per_version;
  for (int v = 0; v < 10; ++v) {
    t += milliseconds(10);
    pacer.on_policy(t);
    per_version.push_back(steps_until_blocked(pacer, t));
    total += per_version.back();
  }
  EXPECT_EQ(per_version[0], 2);
  EXPECT_EQ(per_version[1], 3);
  EXPECT_EQ(total * 2, 10 * 5) << "env steps = versions x per-version credit (no fraction left after an even count)";
}

TEST(StepPacerTest, AnActorThatWaitedDoesNotBurst) {
  // Versions it did not use (it was busy elsewhere) leave at most one version's worth plus a step.
  StepPacer pacer(6.0, 2, kStall);
  Clock::time_point t{};
  for (int v = 0; v < 20; ++v) {
    t += milliseconds(1);
    pacer.on_policy(t);
  }
  EXPECT_DOUBLE_EQ(pacer.credit(), 8.0);
  EXPECT_EQ(steps_until_blocked(pacer, t), 4);
}

TEST(StepPacerTest, BeforeAnyVersionAndAfterAStallItStepsOn) {
  StepPacer pacer(4.0, 2, milliseconds(50));
  Clock::time_point t{};
  EXPECT_EQ(steps_until_blocked(pacer, t), 1000) << "no version yet: nothing to pace by";
  pacer.on_policy(t);
  EXPECT_EQ(steps_until_blocked(pacer, t), 2);
  EXPECT_FALSE(pacer.may_step(t + milliseconds(49)));
  // The learner publishes nothing while it cannot update (waiting for data):
  // a 50 ms silence lets the actor step, as unpaced, until the next version.
  EXPECT_TRUE(pacer.may_step(t + milliseconds(50)));
  pacer.stepped();
  EXPECT_DOUBLE_EQ(pacer.credit(), 0.0);
  EXPECT_TRUE(pacer.may_step(t + milliseconds(60)));
  pacer.on_policy(t + milliseconds(70));
  EXPECT_EQ(steps_until_blocked(pacer, t + milliseconds(70)), 2);
  EXPECT_FALSE(pacer.may_step(t + milliseconds(71)));
}

TEST(StepPacerTest, ACreditBelowOneStepAccumulatesOverVersions) {
  // 1 env step per version, 4 arenas: one step per 4 versions.
  StepPacer pacer(1.0, 4, kStall);
  Clock::time_point t{};
  std::vector<int> steps;
  for (int v = 0; v < 8; ++v) {
    t += milliseconds(1);
    pacer.on_policy(t);
    steps.push_back(steps_until_blocked(pacer, t));
  }
  EXPECT_EQ(steps, (std::vector<int>{0, 0, 0, 1, 0, 0, 0, 1}));
}

}  // namespace
}  // namespace mact::actor
