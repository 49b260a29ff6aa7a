#include "gateway/safety.h"

#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/util/config_error.h"

namespace mact::gateway {
namespace {

constexpr double kDt = 0.032;  // control step, seconds
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

/// A robot at (0.2, -0.1) with a fresh pose, its goal far away, asking (left, right).
SafetyInput driving(double now, double left, double right) {
  SafetyInput in;
  in.now = now;
  in.pose_time = now - 0.01;
  in.position = {0.2, -0.1};
  in.goal = {-0.6, 0.5};
  in.desired = {left, right};
  return in;
}

void expect_speeds(const SafetyOutput& out, double left, double right) {
  EXPECT_NEAR(out.speeds.left, left, 1e-12);
  EXPECT_NEAR(out.speeds.right, right, 1e-12);
}

void expect_stopped(const SafetyOutput& out, std::uint8_t reasons) {
  EXPECT_EQ(out.speeds.left, 0.0);
  EXPECT_EQ(out.speeds.right, 0.0);
  EXPECT_EQ(out.reasons, reasons) << describe_stop_reasons(out.reasons);
}

TEST(SafetyTest, ConfigIsValidated) {
  SafetyConfig c;
  EXPECT_NO_THROW(c.validate("safety"));
  c.stale_pose_timeout = 0.0;
  EXPECT_THROW(c.validate("safety"), common::ConfigError);
  c = {};
  c.max_wheel_speed = kNan;
  EXPECT_THROW(c.validate("safety"), common::ConfigError);
  c = {};
  c.arrival_radius = -0.01;
  try {
    c.validate("gw.yaml:safety");
    FAIL();
  } catch (const common::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("gw.yaml:safety.arrival_radius"), std::string::npos);
  }
  c = {};
  c.arrival_radius = 0.0;
  EXPECT_NO_THROW(c.validate("safety")) << "0: arrival never stops";
  c.geofence_half_size = -1.0;
  EXPECT_THROW(SafetyLayer(c, 2), common::ConfigError);
}

TEST(SafetyTest, DescribesStopReasons) {
  EXPECT_EQ(describe_stop_reasons(kStopNone), "");
  EXPECT_EQ(describe_stop_reasons(kStopStalePose | kStopEStop), "stale pose, e-stop");
  EXPECT_EQ(describe_stop_reasons(0xFF),
            "no pose, stale pose, e-stop, geofence, arrived, no policy, shutdown, bad command");
}

TEST(SafetyTest, NoPoseYetStops) {
  SafetyLayer safety({}, 1);
  SafetyInput in = driving(5.0, 0.1, 0.1);
  in.pose_time = -std::numeric_limits<double>::infinity();
  expect_stopped(safety.filter(0, in, kDt), kStopNoPose);
  in.pose_time = kNan;
  expect_stopped(safety.filter(0, in, kDt), kStopNoPose);
}

TEST(SafetyTest, AccelerationIsClampedToTwoMetresPerSecondSquared) {
  SafetyLayer safety({}, 1);
  // 2 m/s^2 * 0.032 s = 0.064 m/s per step and wheel.
  double now = 10.0;
  expect_speeds(safety.filter(0, driving(now, 0.14, 0.03), kDt), 0.064, 0.03);
  expect_speeds(safety.filter(0, driving(now += kDt, 0.14, 0.03), kDt), 0.128, 0.03);
  expect_speeds(safety.filter(0, driving(now += kDt, 0.14, 0.03), kDt), 0.14, 0.03);
  // Full reversal: 0.14 -> -0.14 in 0.064 m/s steps.
  expect_speeds(safety.filter(0, driving(now += kDt, -0.14, 0.03), kDt), 0.076, 0.03);
  expect_speeds(safety.filter(0, driving(now += kDt, -0.14, 0.03), kDt), 0.012, 0.03);
  expect_speeds(safety.filter(0, driving(now += kDt, -0.14, 0.03), kDt), -0.052, 0.03);
  expect_speeds(safety.filter(0, driving(now += kDt, -0.14, 0.03), kDt), -0.116, 0.03);
  expect_speeds(safety.filter(0, driving(now += kDt, -0.14, 0.03), kDt), -0.14, 0.03);
  // A half step: 0.032 m/s.
  expect_speeds(safety.filter(0, driving(now += kDt, -0.14, 0.1), 0.016), -0.14, 0.062);
  // An all-zero command goes out at once.
  const SafetyOutput zero = safety.filter(0, driving(now += kDt, 0.0, 0.0), kDt);
  expect_stopped(zero, kStopNone);
  // A stalled loop (1 s) counts as max_acceleration_dt = 0.1 s: 0.2 m/s,
  // clamped to 0.14.
  expect_speeds(safety.filter(0, driving(now += 1.0, 0.14, 0.05), 1.0), 0.14, 0.05);
  expect_speeds(safety.filter(0, driving(now += 1.0, -0.14, -0.14), 1.0), -0.06, -0.14);
  // dt NaN or negative: no change allowed.
  expect_speeds(safety.filter(0, driving(now += kDt, 0.1, 0.1), kNan), -0.06, -0.14);
  expect_speeds(safety.filter(0, driving(now += kDt, 0.1, 0.1), -0.5), -0.06, -0.14);
  EXPECT_EQ(safety.last_output(0).right, -0.14);
}

TEST(SafetyTest, SpeedIsClampedOnEachWheel) {
  SafetyConfig config;
  config.max_wheel_acceleration = 100.0;  // no ramp in the way
  SafetyLayer safety(config, 1);
  expect_speeds(safety.filter(0, driving(1.0, 0.3, -0.3), kDt), 0.14, -0.14);
  expect_speeds(safety.filter(0, driving(1.0 + kDt, 0.2, 0.1), kDt), 0.14, 0.1);
  config.max_wheel_speed = 0.05;
  SafetyLayer slow(config, 1);
  expect_speeds(slow.filter(0, driving(1.0, 0.14, -0.02), kDt), 0.05, -0.02);
}

TEST(SafetyTest, NonFiniteCommandsStopAndAreCounted) {
  SafetyLayer safety({}, 1);
  expect_speeds(safety.filter(0, driving(1.0, 0.1, 0.1), kDt), 0.064, 0.064);
  expect_stopped(safety.filter(0, driving(1.032, kNan, 0.1), kDt), kStopBadCommand);
  expect_stopped(safety.filter(0, driving(1.064, 0.1, std::numeric_limits<double>::infinity()),
                               kDt),
                 kStopBadCommand);
  EXPECT_EQ(safety.bad_commands(0), 2u);
  // And from 0 again.
  expect_speeds(safety.filter(0, driving(1.096, 0.1, 0.1), kDt), 0.064, 0.064);
}

TEST(SafetyTest, StalePoseStopsAtOnceAndFreshPosesRampUpAgain) {
  SafetyLayer safety({}, 2);
  const double pose_time = 20.0;
  SafetyInput in = driving(pose_time, 0.1, 0.1);
  in.pose_time = pose_time;
  expect_speeds(safety.filter(0, in, kDt), 0.064, 0.064);
  in.now = pose_time + 0.10;
  expect_speeds(safety.filter(0, in, kDt), 0.1, 0.1);
  in.now = pose_time + 0.15;
  expect_speeds(safety.filter(0, in, kDt), 0.1, 0.1);  // 0.15 s old: not yet stale
  in.now = pose_time + 0.151;
  expect_stopped(safety.filter(0, in, kDt), kStopStalePose);
  in.now = pose_time + 0.5;
  expect_stopped(safety.filter(0, in, kDt), kStopStalePose);
  in.now = kNan;
  expect_stopped(safety.filter(0, in, kDt), kStopStalePose);
  // Fresh again: from 0, not from the 0.1 m/s before the stop.
  in.now = pose_time + 0.6;
  in.pose_time = pose_time + 0.59;
  expect_speeds(safety.filter(0, in, kDt), 0.064, 0.064);
  expect_speeds(safety.filter(0, in, kDt), 0.1, 0.1);
  // Robot 1 was never touched.
  EXPECT_EQ(safety.last_output(1), common::WheelSpeeds{});
}

TEST(SafetyTest, EStopHoldsUntilEverySourceReleases) {
  EStopLatch latch;
  EXPECT_FALSE(latch.active());
  latch.apply("panel", true);
  latch.apply("operator_laptop", true);
  EXPECT_TRUE(latch.active());
  EXPECT_EQ(latch.active_sources(), (std::vector<std::string>{"operator_laptop", "panel"}));

  SafetyLayer safety({}, 1);
  double now = 3.0;
  SafetyInput in = driving(now, 0.1, 0.1);
  expect_speeds(safety.filter(0, in, kDt), 0.064, 0.064);
  in = driving(now += kDt, 0.1, 0.1);
  in.estop = latch.active();
  expect_stopped(safety.filter(0, in, kDt), kStopEStop);

  latch.apply("panel", false);
  EXPECT_TRUE(latch.active()) << "the laptop still holds its stop";
  EXPECT_EQ(latch.active_sources(), std::vector<std::string>{"operator_laptop"});
  in = driving(now += kDt, 0.1, 0.1);
  in.estop = latch.active();
  expect_stopped(safety.filter(0, in, kDt), kStopEStop);

  latch.apply("someone_else", false);  // never set a stop: nothing changes
  latch.apply("panel", false);         // released twice: nothing changes
  EXPECT_TRUE(latch.active());
  EXPECT_EQ(latch.active_sources(), std::vector<std::string>{"operator_laptop"});

  latch.apply("operator_laptop", true);  // set twice, released once
  latch.apply("operator_laptop", false);
  EXPECT_FALSE(latch.active());
  EXPECT_TRUE(latch.active_sources().empty());
  in = driving(now += kDt, 0.1, 0.1);
  in.estop = latch.active();
  expect_speeds(safety.filter(0, in, kDt), 0.064, 0.064);  // moves, ramping from 0
}

TEST(SafetyTest, GeofenceIsLatched) {
  SafetyLayer safety({}, 2);
  SafetyInput in = driving(1.0, 0.1, 0.1);
  in.position = {0.97, -0.97};  // on the fence: inside
  expect_speeds(safety.filter(0, in, kDt), 0.064, 0.064);
  in.position = {0.971, 0.0};
  expect_stopped(safety.filter(0, in, kDt), kStopGeofence);
  EXPECT_TRUE(safety.fenced(0));
  EXPECT_FALSE(safety.fenced(1));
  in.position = {0.5, 0.0};  // carried back in
  expect_stopped(safety.filter(0, in, kDt), kStopGeofence);
  expect_speeds(safety.filter(1, in, kDt), 0.064, 0.064);  // the other robot drives
  safety.clear_latches(0);
  EXPECT_FALSE(safety.fenced(0));
  expect_speeds(safety.filter(0, in, kDt), 0.064, 0.064);
  in.position = {0.0, -0.98};
  expect_stopped(safety.filter(0, in, kDt), kStopGeofence);
  safety.clear_latches(0);
  in.position = {kNan, 0.0};
  expect_stopped(safety.filter(0, in, kDt), kStopGeofence);  // a NaN position is outside
  // Still outside when cleared: latched again at once.
  safety.clear_latches(0);
  expect_stopped(safety.filter(0, in, kDt), kStopGeofence);
}

TEST(SafetyTest, ArrivalIsLatched) {
  SafetyLayer safety({}, 1);
  SafetyInput in = driving(1.0, 0.1, 0.1);
  in.goal = {0.5, 0.5};
  in.position = {0.5, 0.53};  // 0.03 m: not inside
  expect_speeds(safety.filter(0, in, kDt), 0.064, 0.064);
  in.position = {0.52, 0.52};  // 0.0283 m
  expect_stopped(safety.filter(0, in, kDt), kStopArrived);
  EXPECT_TRUE(safety.arrived(0));
  in.position = {0.4, 0.5};  // pushed 0.1 m away by a neighbour
  expect_stopped(safety.filter(0, in, kDt), kStopArrived);  // stays stopped
  safety.clear_latches(0);
  EXPECT_FALSE(safety.arrived(0));
  expect_speeds(safety.filter(0, in, kDt), 0.064, 0.064);

  SafetyConfig never;
  never.arrival_radius = 0.0;
  SafetyLayer no_arrival(never, 1);
  in.position = in.goal;
  expect_speeds(no_arrival.filter(0, in, kDt), 0.064, 0.064);
}

TEST(SafetyTest, ShutdownAndNoPolicyStopAndCombine) {
  SafetyLayer safety({}, 1);
  SafetyInput in = driving(1.0, 0.1, 0.1);
  expect_speeds(safety.filter(0, in, kDt), 0.064, 0.064);
  in.shutdown = true;
  expect_stopped(safety.filter(0, in, kDt), kStopShutdown);
  in.shutdown = false;
  in.have_policy = false;
  expect_stopped(safety.filter(0, in, kDt), kStopNoPolicy);
  in.shutdown = true;
  in.estop = true;
  in.now = in.pose_time + 1.0;
  const SafetyOutput out = safety.filter(0, in, kDt);
  expect_stopped(out, kStopShutdown | kStopEStop | kStopNoPolicy | kStopStalePose);
  EXPECT_EQ(describe_stop_reasons(out.reasons), "stale pose, e-stop, no policy, shutdown");
}

}  // namespace
}  // namespace mact::gateway
