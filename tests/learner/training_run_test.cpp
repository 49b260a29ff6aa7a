// TrainingRun's wall clock on a resumed learner: it continues from the kept
// curve's last wall_seconds, so a resumed run's curve never steps back.

#include "learner/training_run.h"

#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <string>
#include <thread>

#include "learner/learning_curve.h"
#include "tests/common/process/process_test_util.h"

namespace mact::learner {
namespace {

using process::testing::ScratchDir;

void write_curve(const std::string& dir, double last_wall_seconds) {
  CurveWriter curve(dir + "/curve.csv");
  CurvePoint p;
  p.env_steps = 1000;
  p.wall_seconds = 12.5;
  curve.write(p);
  p.env_steps = 2000;
  p.wall_seconds = last_wall_seconds;
  curve.write(p);
}

TEST(TrainingRunTest, ResumedRunContinuesTheCurvesWallClock) {
  ScratchDir dir("mact_training_run");
  write_curve(dir.path().string(), 4000.0);
  const TrainingRun resumed(dir.path().string(), 2, 1, 1, 10.0, /*append_curve=*/true);
  EXPECT_GE(resumed.seconds(), 4000.0);
  EXPECT_LT(resumed.seconds(), 4000.0 + 3600.0);
  ASSERT_EQ(read_curve(dir.file("curve.csv")).size(), 2u);  // the kept rows

  // A fresh run (no append) starts at 0 and truncates the curve.
  const TrainingRun fresh(dir.path().string(), 2, 1, 1, 10.0);
  EXPECT_LT(fresh.seconds(), 3600.0);
  EXPECT_TRUE(read_curve(dir.file("curve.csv")).empty());
}

TEST(TrainingRunTest, UnreadableCurveStartsTheClockAtZero) {
  ScratchDir dir("mact_training_run");
  write_curve(dir.path().string(), 4000.0);
  std::ofstream(dir.file("curve.csv"), std::ios::app) << "2500,not-a-number\n";  // a torn last row
  const TrainingRun resumed(dir.path().string(), 2, 1, 1, 10.0, /*append_curve=*/true);
  EXPECT_LT(resumed.seconds(), 3600.0);
}

// A learner that starts from a checkpoint holding 299,008 earlier updates
// (a second stage) printed "30404 updates/s" on its first progress line: the
// rate counted the loaded updates. With start_counts() only this run's count.
TEST(TrainingRunTest, FirstProgressRatesCountOnlyThisRunsWork) {
  ScratchDir dir("mact_training_run");
  TrainingRun run(dir.path().string(), 2, 1, 1, /*progress_seconds=*/0.0);
  run.start_counts(1000, 299008);
  std::this_thread::sleep_for(std::chrono::milliseconds(2));
  double steps_per_second = 0.0;
  double updates_per_second = 0.0;
  ASSERT_TRUE(run.progress_due(1050, 299108, steps_per_second, updates_per_second));
  ASSERT_GT(steps_per_second, 0.0);
  // 100 updates against 50 env steps over the same interval (without
  // start_counts: 299,108 against 1,050).
  EXPECT_NEAR(updates_per_second / steps_per_second, 2.0, 1e-9);

  // The next interval counts from the previous call.
  std::this_thread::sleep_for(std::chrono::milliseconds(2));
  ASSERT_TRUE(run.progress_due(1060, 299138, steps_per_second, updates_per_second));
  EXPECT_NEAR(updates_per_second / steps_per_second, 3.0, 1e-9);
}

}  // namespace
}  // namespace mact::learner
