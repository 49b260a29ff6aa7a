#include "learner/stats_clock.h"

#include <gtest/gtest.h>

#include <vector>

namespace mact::learner {
namespace {

using Due = StatsClock::Due;
using std::chrono::milliseconds;

// The samples of `seconds` of a learner loop that looks every millisecond.
std::vector<Due> samples(double stats_period, double count_period, int ms) {
  const StatsClock::Clock::time_point start{};
  StatsClock clock(stats_period, count_period, start);
  std::vector<Due> out;
  for (int t = 1; t <= ms; ++t) {
    const Due due = clock.next(start + milliseconds(t));
    if (due != Due::kNone) out.push_back(due);
  }
  return out;
}

int count(const std::vector<Due>& v, Due d) {
  int n = 0;
  for (Due x : v) n += x == d ? 1 : 0;
  return n;
}

TEST(StatsClockTest, OnlyPeriodicSamplesWithoutAnUpdateCountPeriod) {
  const std::vector<Due> v = samples(1.0, 0.0, 3000);
  EXPECT_EQ(count(v, Due::kPeriodic), 3);
  EXPECT_EQ(count(v, Due::kCount), 0);
}

TEST(StatsClockTest, UpdateCountSamplesFillTheGapsBetweenPeriodicOnes) {
  // A second of 10 ms count samples: 99 extra, the 100th is the periodic one.
  const std::vector<Due> v = samples(1.0, 0.01, 1000);
  EXPECT_EQ(count(v, Due::kPeriodic), 1);
  EXPECT_EQ(count(v, Due::kCount), 99);
  EXPECT_EQ(v.back(), Due::kPeriodic);
  // A count period longer than the stats period adds nothing.
  EXPECT_EQ(count(samples(0.1, 0.5, 1000), Due::kCount), 0);
  EXPECT_EQ(count(samples(0.1, 0.5, 1000), Due::kPeriodic), 10);
}

TEST(StatsClockTest, APeriodicSampleRestartsTheCountPeriod) {
  const StatsClock::Clock::time_point start{};
  StatsClock clock(0.05, 0.02, start);
  EXPECT_EQ(clock.next(start + milliseconds(20)), Due::kCount);
  EXPECT_EQ(clock.next(start + milliseconds(30)), Due::kNone);
  EXPECT_EQ(clock.next(start + milliseconds(50)), Due::kPeriodic);
  EXPECT_EQ(clock.next(start + milliseconds(60)), Due::kNone);
  EXPECT_EQ(clock.next(start + milliseconds(70)), Due::kCount);
}

TEST(StatsClockTest, APeriodicSampleClosesTheWindowSinceTheLastOne) {
  const StatsClock::Clock::time_point start{};
  StatsClock clock(1.0, 0.01, start);
  EXPECT_EQ(clock.window_seconds(), 0.0);
  EXPECT_EQ(clock.next(start + milliseconds(500)), Due::kCount);
  EXPECT_EQ(clock.window_seconds(), 0.0) << "a count sample closes no window";
  EXPECT_EQ(clock.next(start + milliseconds(1200)), Due::kPeriodic);
  EXPECT_DOUBLE_EQ(clock.window_seconds(), 1.2);
  EXPECT_EQ(clock.next(start + milliseconds(2300)), Due::kPeriodic);
  EXPECT_DOUBLE_EQ(clock.window_seconds(), 1.1);
  clock.close_window(start + milliseconds(2400));  // the learner's last sample, before the period
  EXPECT_DOUBLE_EQ(clock.window_seconds(), 0.1);
  EXPECT_EQ(clock.next(start + milliseconds(2410)), Due::kCount) << "the count period restarts there";
}

}  // namespace
}  // namespace mact::learner
