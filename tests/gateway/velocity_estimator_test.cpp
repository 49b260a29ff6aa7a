#include "gateway/velocity_estimator.h"

#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "common/util/config_error.h"
#include "gateway/angle.h"

namespace mact::gateway {
namespace {

using common::AgentKinematics;
constexpr double kPi = std::numbers::pi;

/// The true state of a robot at time t (seconds).
using Track = std::function<AgentKinematics(double)>;

AgentKinematics moving(double x, double y, double heading, double v, double omega) {
  AgentKinematics k;
  k.x = x;
  k.y = y;
  k.heading = wrap_angle(heading);
  k.v = v;
  k.omega = omega;
  k.vx = v * std::cos(heading);
  k.vy = v * std::sin(heading);
  return k;
}

Track straight_line(double heading, double speed) {
  return [=](double t) {
    return moving(-0.5 + speed * t * std::cos(heading), -0.3 + speed * t * std::sin(heading),
                  heading, speed, 0.0);
  };
}

/// Counter-clockwise circle: radius v / omega about (0.2, 0.1).
Track circle(double speed, double omega) {
  return [=](double t) {
    const double heading = 0.3 + omega * t;
    const double radius = speed / omega;
    return moving(0.2 + radius * std::sin(heading), 0.1 - radius * std::cos(heading), heading,
                  speed, omega);
  };
}

/// Turning on the spot.
Track turn_in_place(double omega) {
  return [=](double t) { return moving(0.1, -0.2, 1.0 + omega * t, 0.0, omega); };
}

/// Cycles of 1 s standing, a 2 m/s^2 ramp to `speed`, 1 s of cruising, an
/// instant stop (the safety layer's stops are immediate). Heading fixed.
constexpr double kCycle = 2.0;
constexpr double kRampEnd = 1.0;
double start_stop_speed(double t, double speed, double acceleration) {
  const double phase = std::fmod(t, kCycle);
  if (phase < kRampEnd) return 0.0;
  return std::min(speed, acceleration * (phase - kRampEnd));
}
Track start_stop(double heading, double speed, double acceleration) {
  return [=](double t) {
    // Distance: closed form per cycle (ramp then cruise).
    const double ramp_time = speed / acceleration;
    const double per_cycle = speed * (kCycle - kRampEnd) - 0.5 * speed * ramp_time;
    const double phase = std::fmod(t, kCycle);
    double s = std::floor(t / kCycle) * per_cycle;
    if (phase > kRampEnd) {
      const double moving_time = phase - kRampEnd;
      s += moving_time < ramp_time
               ? 0.5 * acceleration * moving_time * moving_time
               : 0.5 * speed * ramp_time + speed * (moving_time - ramp_time);
    }
    return moving(0.3 + s * std::cos(heading), 0.2 + s * std::sin(heading), heading,
                  start_stop_speed(t, speed, acceleration), 0.0);
  };
}

struct Sampling {
  double rate = 110.0;             ///< Hz
  double interval_jitter = 0.1;    ///< fraction of the period, uniform +-
  double stamp_jitter = 0.0005;    ///< seconds, uniform +- (stamp vs capture time)
  double drop = 0.05;              ///< probability a frame is lost
  double position_noise = 0.001;   ///< metres, Gaussian per axis
  double yaw_noise = 0.01;         ///< radians, Gaussian
  double duration = 6.0;           ///< seconds
  std::uint64_t seed = 1;
};

struct Errors {
  double v = 0.0, omega = 0.0, velocity = 0.0, position = 0.0, heading = 0.0;  // RMS
  int count = 0;
};

/// Feeds a sampled, noisy `track` through `estimator` and measures the RMS
/// errors of each estimate (at each accepted sample after the first
/// `settle` seconds) against the truth at that sample's capture time.
/// `error_at`, if given, sees (t, estimate, truth) of every estimate.
Errors run_track(
    const Track& track, const Sampling& sampling, VelocityEstimator& estimator,
    double settle = 0.3,
    const std::function<void(double, const AgentKinematics&, const AgentKinematics&)>& error_at =
        {}) {
  std::mt19937_64 rng(sampling.seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> coin(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const double period = 1.0 / sampling.rate;
  Errors e;
  double sum_v = 0, sum_omega = 0, sum_velocity = 0, sum_position = 0, sum_heading = 0;
  for (double t = 0.0; t < sampling.duration;
       t += period * (1.0 + sampling.interval_jitter * unit(rng))) {
    const AgentKinematics truth = track(t);
    const double stamp = t + sampling.stamp_jitter * unit(rng);
    const PoseSample pose{stamp, truth.x + sampling.position_noise * gauss(rng),
                          truth.y + sampling.position_noise * gauss(rng),
                          wrap_angle(truth.heading + sampling.yaw_noise * gauss(rng))};
    if (coin(rng) < sampling.drop) continue;
    if (!estimator.add(pose) || t < settle) continue;
    const AgentKinematics k = *estimator.estimate();
    if (error_at) error_at(t, k, truth);
    sum_v += std::pow(k.v - truth.v, 2);
    sum_omega += std::pow(k.omega - truth.omega, 2);
    sum_velocity += std::pow(k.vx - truth.vx, 2) + std::pow(k.vy - truth.vy, 2);
    sum_position += std::pow(k.x - truth.x, 2) + std::pow(k.y - truth.y, 2);
    sum_heading += std::pow(wrap_angle(k.heading - truth.heading), 2);
    ++e.count;
  }
  const double n = std::max(e.count, 1);
  e.v = std::sqrt(sum_v / n);
  e.omega = std::sqrt(sum_omega / n);
  e.velocity = std::sqrt(sum_velocity / n);
  e.position = std::sqrt(sum_position / n);
  e.heading = std::sqrt(sum_heading / n);
  return e;
}

Errors run_track(const Track& track, const Sampling& sampling,
                 const VelocityEstimatorConfig& config = {}) {
  VelocityEstimator estimator(config);
  return run_track(track, sampling, estimator);
}

void print(const char* name, const Errors& e) {
  std::printf("%-34s v %.4f m/s  omega %.4f rad/s  |v_xy| %.4f m/s  pos %.5f m  heading %.4f rad"
              "  (%d)\n",
              name, e.v, e.omega, e.velocity, e.position, e.heading, e.count);
}

TEST(VelocityEstimatorTest, ConfigIsValidated) {
  VelocityEstimatorConfig c;
  EXPECT_NO_THROW(c.validate("est"));
  c.window = 0.0;
  EXPECT_THROW(c.validate("est"), common::ConfigError);
  c = {};
  c.min_samples = 1;
  EXPECT_THROW(c.validate("est"), common::ConfigError);
  c = {};
  c.min_span = c.window + 0.01;
  EXPECT_THROW(c.validate("est"), common::ConfigError);
  c = {};
  c.max_gap = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(c.validate("est"), common::ConfigError);
  c = {};
  c.max_samples = 2;
  try {
    c.validate("est");
    FAIL() << "max_samples < min_samples accepted";
  } catch (const common::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("est.max_samples"), std::string::npos) << e.what();
  }
}

TEST(VelocityEstimatorTest, NothingBeforeTheFirstPoseThenTheRawPose) {
  VelocityEstimator estimator;
  EXPECT_FALSE(estimator.estimate());
  EXPECT_EQ(estimator.last_time(), -std::numeric_limits<double>::infinity());
  ASSERT_TRUE(estimator.add({1.0, 0.2, -0.3, 3.5}));
  ASSERT_TRUE(estimator.add({1.01, 0.201, -0.3, 3.5}));
  // Two samples < min_samples = 3: the newest raw pose, no velocity.
  const AgentKinematics k = *estimator.estimate();
  EXPECT_DOUBLE_EQ(k.x, 0.201);
  EXPECT_DOUBLE_EQ(k.y, -0.3);
  EXPECT_NEAR(k.heading, 3.5 - 2.0 * kPi, 1e-12) << "wrapped to (-pi, pi]";
  EXPECT_EQ(k.v, 0.0);
  EXPECT_EQ(k.omega, 0.0);
  EXPECT_EQ(k.vx, 0.0);
  EXPECT_DOUBLE_EQ(estimator.last_time(), 1.01);
}

TEST(VelocityEstimatorTest, NoiseFreeLineAndTurnAreExact) {
  VelocityEstimator estimator;
  const Track truth = [](double t) {
    AgentKinematics k = moving(0.1 + 0.08 * t, 0.2 - 0.06 * t, std::atan2(-0.06, 0.08), 0.1, 0.0);
    k.heading = wrap_angle(std::atan2(-0.06, 0.08) + 0.7 * t);  // spinning while sliding:
    k.omega = 0.7;                                               // v is the projection
    return k;
  };
  for (int i = 0; i < 40; ++i) {
    const double t = 2.0 + 0.009 * i;
    const AgentKinematics k = truth(t);
    ASSERT_TRUE(estimator.add({t, k.x, k.y, k.heading}));
  }
  const double t_end = 2.0 + 0.009 * 39;
  const AgentKinematics expected = truth(t_end);
  const AgentKinematics k = *estimator.estimate();
  EXPECT_NEAR(k.vx, 0.08, 1e-9);
  EXPECT_NEAR(k.vy, -0.06, 1e-9);
  EXPECT_NEAR(k.omega, 0.7, 1e-9);
  EXPECT_NEAR(k.x, expected.x, 1e-12);
  EXPECT_NEAR(k.y, expected.y, 1e-12);
  EXPECT_NEAR(k.heading, expected.heading, 1e-9);
  EXPECT_NEAR(k.v, 0.08 * std::cos(k.heading) - 0.06 * std::sin(k.heading), 1e-9);
  // The window keeps 0.12 s: 14 of the 40 samples (0.117 s span).
  EXPECT_EQ(estimator.num_samples(), 14);
}

// RMS errors measured with the default config (window 0.12 s), seed 1,
// +-10% interval and +-0.5 ms stamp jitter, 1 mm / 0.01 rad noise; the bounds
// below leave 20-40% margin:
//   straight  100 Hz  1% drops: v 0.0086 omega 0.083 |v_xy| 0.0120 pos 0.00080 heading 0.0057
//   straight  120 Hz  1% drops: v 0.0075 omega 0.075 |v_xy| 0.0104 pos 0.00072 heading 0.0053
//   straight  100 Hz 10% drops: v 0.0094 omega 0.086 |v_xy| 0.0131 pos 0.00085 heading 0.0060
//   straight  120 Hz 10% drops: v 0.0082 omega 0.081 |v_xy| 0.0114 pos 0.00076 heading 0.0056
//   circle    110 Hz  1% drops: v 0.0077 omega 0.078 |v_xy| 0.0138 pos 0.00076 heading 0.0055
//   circle    110 Hz 10% drops: v 0.0084 omega 0.082 |v_xy| 0.0146 pos 0.00081 heading 0.0059
//   turn +-3 rad/s,  10% drops: v 0.0079 omega 0.084 |v_xy| 0.0119 pos 0.00079 heading 0.0059
//   straight along pi, 1% drops: v 0.0074 omega 0.078 heading 0.0055
//   start/stop, 5% drops: v 0.0193 over the track; once a window has passed a
//     step: standing |v| 0.0093 (worst 0.0275), cruising v error 0.0079
// (raw pose noise: 0.0014 m position, 0.01 rad heading.)
TEST(VelocityEstimatorTest, StraightLineAtTenCentimetresPerSecond) {
  for (const double drop : {0.01, 0.10}) {
    for (const double rate : {100.0, 120.0}) {
      Sampling s;
      s.drop = drop;
      s.rate = rate;
      const Errors e = run_track(straight_line(0.4, 0.1), s);
      print(("straight, drop " + std::to_string(drop) + ", " + std::to_string(rate) + " Hz").c_str(),
            e);
      EXPECT_GT(e.count, 500);
      EXPECT_LT(e.v, 0.012);
      EXPECT_LT(e.omega, 0.11);
      EXPECT_LT(e.velocity, 0.017);
      EXPECT_LT(e.position, 0.0011) << "the fit is less noisy than the raw 1.4 mm";
      EXPECT_LT(e.heading, 0.0075) << "the fit is less noisy than the raw 0.01 rad";
    }
  }
}

TEST(VelocityEstimatorTest, CircleAtOneAndAHalfRadiansPerSecond) {
  for (const double drop : {0.01, 0.10}) {
    Sampling s;
    s.drop = drop;
    const Errors e = run_track(circle(0.1, 1.5), s);
    print(("circle, drop " + std::to_string(drop)).c_str(), e);
    EXPECT_LT(e.v, 0.011);
    EXPECT_LT(e.omega, 0.11);
    EXPECT_LT(e.velocity, 0.019) << "lag: v omega window / 2 = 0.009 m/s on top of the noise";
    EXPECT_LT(e.position, 0.0011);
    EXPECT_LT(e.heading, 0.0075);
  }
}

TEST(VelocityEstimatorTest, TurnInPlaceAcrossPlusMinusPi) {
  for (const double omega : {3.0, -3.0}) {
    Sampling s;
    s.drop = 0.10;
    const Errors e = run_track(turn_in_place(omega), s);
    print(("turn in place, omega " + std::to_string(omega)).c_str(), e);
    EXPECT_LT(e.v, 0.011) << "no forward speed while turning on the spot";
    EXPECT_LT(e.omega, 0.11) << "3 rad/s crosses +-pi every 2.1 s: unwrapped";
    EXPECT_LT(e.heading, 0.0075);
    EXPECT_LT(e.position, 0.0011);
  }
}

TEST(VelocityEstimatorTest, HeadingAlongPiDoesNotJumpAcrossTheWrap) {
  // Raw yaw flips between about +pi and -pi from frame to frame.
  Sampling s;
  s.drop = 0.01;
  const Errors e = run_track(straight_line(kPi - 0.002, 0.1), s);
  print("straight along pi", e);
  EXPECT_LT(e.omega, 0.11);
  EXPECT_LT(e.heading, 0.0075);
  EXPECT_LT(e.v, 0.011) << "v = -0.1 if the heading were off by pi";
}

TEST(VelocityEstimatorTest, StartAndStop) {
  Sampling s;
  s.drop = 0.05;
  s.duration = 8.0;
  VelocityEstimator estimator;
  const double settled = estimator.config().window + 0.02;  // after a stop
  double sum_standing = 0.0, worst_standing = 0.0, sum_cruising = 0.0;
  int standing = 0, cruising = 0;
  const Errors e = run_track(
      start_stop(-2.0, 0.1, 2.0), s, estimator, 0.3,
      [&](double t, const AgentKinematics& k, const AgentKinematics& truth) {
        const double phase = std::fmod(t, kCycle);
        if (phase > settled && phase < kRampEnd) {
          sum_standing += k.v * k.v;
          worst_standing = std::max(worst_standing, std::abs(k.v));
          ++standing;
        } else if (phase > kRampEnd + 0.05 + settled) {  // the ramp takes 0.05 s
          sum_cruising += std::pow(k.v - truth.v, 2);
          ++cruising;
        }
      });
  const double standing_rms = std::sqrt(sum_standing / standing);
  const double cruising_rms = std::sqrt(sum_cruising / cruising);
  print("start/stop", e);
  std::printf("  once a window has passed: standing |v| RMS %.4f (worst %.4f), cruising %.4f\n",
              standing_rms, worst_standing, cruising_rms);
  EXPECT_LT(e.v, 0.025) << "over the whole track, dominated by the lag after the steps";
  EXPECT_LT(standing_rms, 0.012);
  EXPECT_LT(worst_standing, 0.04);
  EXPECT_LT(cruising_rms, 0.011);
}

TEST(VelocityEstimatorTest, OutOfOrderDuplicateAndNonFiniteSamplesAreIgnored) {
  VelocityEstimator estimator;
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(estimator.add({0.01 * i, 0.001 * i, 0.0, 0.0}));
  const AgentKinematics before = *estimator.estimate();
  EXPECT_NEAR(before.vx, 0.1, 1e-9);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(estimator.add({0.09, 0.5, 0.5, 0.0})) << "duplicate stamp";
  EXPECT_FALSE(estimator.add({0.05, 0.5, 0.5, 0.0})) << "older stamp";
  EXPECT_FALSE(estimator.add({0.10, nan, 0.0, 0.0}));
  EXPECT_FALSE(estimator.add({0.10, 0.0, inf, 0.0}));
  EXPECT_FALSE(estimator.add({0.10, 0.0, 0.0, nan}));
  EXPECT_FALSE(estimator.add({nan, 0.0, 0.0, 0.0}));
  EXPECT_EQ(estimator.rejected(), 6u);
  const AgentKinematics after = *estimator.estimate();
  EXPECT_EQ(after.vx, before.vx);
  EXPECT_EQ(after.x, before.x);
  EXPECT_DOUBLE_EQ(estimator.last_time(), 0.09);
  EXPECT_TRUE(estimator.add({0.10, 0.010, 0.0, 0.0})) << "the next good sample is taken";
  EXPECT_NEAR(estimator.estimate()->vx, 0.1, 1e-9);
}

TEST(VelocityEstimatorTest, AGapRestartsTheFit) {
  VelocityEstimator estimator;
  for (int i = 0; i < 20; ++i) ASSERT_TRUE(estimator.add({0.01 * i, 0.001 * i, 0.0, 0.0}));
  EXPECT_NEAR(estimator.estimate()->vx, 0.1, 1e-9);
  // 0.5 s of silence, and the robot reappears 0.3 m away (carried, or a
  // mocap swap): across the gap that would read as 0.6 m/s or worse.
  ASSERT_TRUE(estimator.add({0.69, 0.3, 0.0, 0.0}));
  EXPECT_EQ(estimator.restarts(), 1u);
  EXPECT_EQ(estimator.num_samples(), 1);
  AgentKinematics k = *estimator.estimate();
  EXPECT_EQ(k.vx, 0.0);
  EXPECT_DOUBLE_EQ(k.x, 0.3);
  ASSERT_TRUE(estimator.add({0.70, 0.3, 0.0, 0.0}));
  ASSERT_TRUE(estimator.add({0.71, 0.3, 0.0, 0.0}));
  k = *estimator.estimate();
  EXPECT_EQ(k.vx, 0.0) << "3 samples spanning 0.02 s: the fit starts, standing still";
  EXPECT_EQ(estimator.num_samples(), 3);
  // A gap just under max_gap does not restart.
  ASSERT_TRUE(estimator.add({0.80, 0.3, 0.0, 0.0}));
  EXPECT_EQ(estimator.restarts(), 1u);
}

TEST(VelocityEstimatorTest, FewSamplesOrAShortSpanGiveNoVelocity) {
  VelocityEstimator estimator;
  // Three samples 1 ms apart with 1 mm of noise would read as ~1 m/s.
  ASSERT_TRUE(estimator.add({1.000, 0.000, 0.0, 0.0}));
  ASSERT_TRUE(estimator.add({1.001, 0.001, 0.0, 0.0}));
  ASSERT_TRUE(estimator.add({1.002, 0.000, 0.0, 0.0}));
  EXPECT_EQ(estimator.estimate()->vx, 0.0);
  ASSERT_TRUE(estimator.add({1.020, 0.002, 0.0, 0.0}));
  EXPECT_NE(estimator.estimate()->vx, 0.0) << "span reached min_span = 0.02 s";
}

TEST(VelocityEstimatorTest, TheRingKeepsTheNewestSamples) {
  VelocityEstimatorConfig config;
  config.max_samples = 32;
  VelocityEstimator estimator(config);
  // 1 kHz: 100 samples in the window, the ring fits the newest 32.
  for (int i = 0; i < 300; ++i) {
    const double t = 0.001 * i;
    ASSERT_TRUE(estimator.add({t, 0.05 * t, -0.02 * t + 0.01 * t * t, 2.0 * t}));
  }
  EXPECT_EQ(estimator.num_samples(), 32);
  const AgentKinematics k = *estimator.estimate();
  EXPECT_NEAR(k.vx, 0.05, 1e-9);
  // A line through the last 31 ms of y = -0.02 t + 0.01 t^2: the slope at the
  // window's middle, 0.0155 s before the newest (t = 0.299).
  EXPECT_NEAR(k.vy, -0.02 + 0.02 * (0.299 - 0.0155), 1e-9);
  EXPECT_NEAR(k.omega, 2.0, 1e-9);
}

TEST(VelocityEstimatorTest, LongSpinsKeepThePrecision) {
  VelocityEstimator estimator;
  // 5 rad/s for 200 s: the unwrapped yaw passes 1000 rad (re-based on the way).
  double t = 0.0;
  for (int i = 0; i < 22000; ++i, t += 0.009) {
    ASSERT_TRUE(estimator.add({t, 0.0, 0.0, wrap_angle(5.0 * t)}));
  }
  const AgentKinematics k = *estimator.estimate();
  EXPECT_NEAR(k.omega, 5.0, 1e-6);
  EXPECT_NEAR(wrap_angle(k.heading - 5.0 * (t - 0.009)), 0.0, 1e-6);
}

TEST(VelocityEstimatorTest, ResetForgetsThePoses) {
  VelocityEstimator estimator;
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(estimator.add({0.01 * i, 0.001 * i, 0.0, 0.0}));
  estimator.reset();
  EXPECT_FALSE(estimator.estimate());
  EXPECT_EQ(estimator.last_time(), -std::numeric_limits<double>::infinity());
  EXPECT_TRUE(estimator.add({0.0, 0.0, 0.0, 0.0})) << "an older stamp is fine after reset";
}

// The window trade-off behind VelocityEstimatorConfig::window, in the worst
// sampling of the brief (100 Hz, 10% dropped frames), three seeds: noise
// falls and the lag after a stop grows with the window.
TEST(VelocityEstimatorTest, WindowTradesNoiseForLag) {
  std::vector<double> noise, lag;
  for (const double window : {0.06, 0.08, 0.10, 0.12, 0.14, 0.16}) {
    VelocityEstimatorConfig config;
    config.window = window;
    double line_v = 0.0, line_omega = 0.0, circle_velocity = 0.0, stop_sum = 0.0;
    int stop_count = 0;
    constexpr int kSeeds = 3;
    for (int seed = 1; seed <= kSeeds; ++seed) {
      Sampling s;
      s.rate = 100.0;
      s.drop = 0.10;
      s.seed = static_cast<std::uint64_t>(seed);
      const Errors line = run_track(straight_line(0.4, 0.1), s, config);
      const Errors round = run_track(circle(0.1, 1.5), s, config);
      line_v += line.v * line.v / kSeeds;
      line_omega += line.omega * line.omega / kSeeds;
      circle_velocity += round.velocity * round.velocity / kSeeds;
      VelocityEstimator estimator(config);
      s.duration = 8.0;
      run_track(start_stop(-2.0, 0.1, 2.0), s, estimator, 0.3,
                [&](double t, const AgentKinematics& k, const AgentKinematics&) {
                  const double phase = std::fmod(t, kCycle);
                  if (phase > 0.04 && phase < 0.06) {
                    stop_sum += k.v * k.v;
                    ++stop_count;
                  }
                });
    }
    const double after_stop = std::sqrt(stop_sum / stop_count);
    std::printf("window %.2f s: line v %.4f  omega %.4f  circle |v_xy| %.4f  v 40-60 ms after a "
                "stop %.4f\n",
                window, std::sqrt(line_v), std::sqrt(line_omega), std::sqrt(circle_velocity),
                after_stop);
    noise.push_back(std::sqrt(line_v));
    lag.push_back(after_stop);
  }
  for (std::size_t i = 1; i < noise.size(); ++i) {
    EXPECT_LT(noise[i], noise[i - 1]);
    EXPECT_GT(lag[i], lag[i - 1]);
  }
}

}  // namespace
}  // namespace mact::gateway
