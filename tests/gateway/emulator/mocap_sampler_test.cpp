#include "gateway/emulator/mocap_sampler.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "common/util/config_error.h"

namespace mact::gateway {
namespace {

constexpr double kPhysicsRate = 240.0;

std::vector<BodyPose> bodies(int n) {
  std::vector<BodyPose> truth;
  for (int i = 0; i < n; ++i) truth.push_back({i, 0.1 * i, -0.2 * i, 3.1 - 0.5 * i});
  return truth;
}

// Steps a sampler as the emulator does (capture when due, release every
// step) at the physics steps t = k / kPhysicsRate, k = 0 .. steps - 1; returns
// the released frames and, in `release_times`, when each was released.
std::vector<MocapFrame> run(MocapSampler& sampler, const std::vector<BodyPose>& truth, int steps,
                            std::vector<double>* release_times = nullptr) {
  std::vector<MocapFrame> frames;
  for (int k = 0; k < steps; ++k) {
    const double t = k / kPhysicsRate;
    if (sampler.capture_due(t)) sampler.capture(t, 1'000'000'000LL * k, truth);
    sampler.release(t, frames);
    if (release_times) release_times->resize(frames.size(), t);
  }
  return frames;
}

struct Moments {
  double mean = 0.0;
  double sd = 0.0;
};

Moments moments(const std::vector<double>& v) {
  Moments m;
  for (double x : v) m.mean += x;
  m.mean /= static_cast<double>(v.size());
  for (double x : v) m.sd += (x - m.mean) * (x - m.mean);
  m.sd = std::sqrt(m.sd / static_cast<double>(v.size() - 1));
  return m;
}

TEST(MocapSamplerTest, NoiseHasTheConfiguredStandardDeviation) {
  MocapSimConfig config;
  config.noise = 0.002;
  config.yaw_noise = 0.03;
  config.drop = 0.0;
  config.latency = 0.0;
  MocapSampler sampler(config, {}, 7);
  const std::vector<BodyPose> truth = bodies(4);
  const std::vector<MocapFrame> frames = run(sampler, truth, 48000);  // 200 s: 24,000 frames
  ASSERT_EQ(frames.size(), 24000u);
  std::vector<double> dx, dy, dyaw;
  for (const MocapFrame& f : frames) {
    ASSERT_EQ(f.poses.size(), 4u);
    for (const BodyPose& p : f.poses) {
      const BodyPose& t = truth[static_cast<std::size_t>(p.id)];
      dx.push_back(p.x - t.x);
      dy.push_back(p.y - t.y);
      // Body 0 sits at yaw 3.1: noise wraps across +-pi; the error is the wrapped difference.
      dyaw.push_back(std::remainder(p.yaw - t.yaw, 2.0 * std::numbers::pi));
      ASSERT_LE(std::abs(p.yaw), std::numbers::pi);
    }
  }
  const Moments mx = moments(dx), my = moments(dy), myaw = moments(dyaw);
  EXPECT_NEAR(mx.sd, 0.002, 0.0002);
  EXPECT_NEAR(my.sd, 0.002, 0.0002);
  EXPECT_NEAR(myaw.sd, 0.03, 0.003);
  // Unbiased: means within 4 standard errors of 0 (96,000 samples each).
  EXPECT_LT(std::abs(mx.mean), 4 * 0.002 / std::sqrt(96000.0));
  EXPECT_LT(std::abs(my.mean), 4 * 0.002 / std::sqrt(96000.0));
  EXPECT_LT(std::abs(myaw.mean), 4 * 0.03 / std::sqrt(96000.0));
}

TEST(MocapSamplerTest, ZeroNoiseReportsTheTruth) {
  MocapSimConfig config;
  config.noise = 0.0;
  config.yaw_noise = 0.0;
  config.drop = 0.0;
  MocapSampler sampler(config, {}, 7);
  const std::vector<BodyPose> truth = bodies(3);
  for (const MocapFrame& f : run(sampler, truth, 240)) {
    for (const BodyPose& p : f.poses) {
      EXPECT_EQ(p.x, truth[static_cast<std::size_t>(p.id)].x);
      EXPECT_EQ(p.y, truth[static_cast<std::size_t>(p.id)].y);
      EXPECT_NEAR(p.yaw, truth[static_cast<std::size_t>(p.id)].yaw, 1e-15);
    }
  }
}

TEST(MocapSamplerTest, DropFractionIsTheConfiguredProbability) {
  MocapSimConfig config;
  config.drop = 0.1;
  config.latency = 0.0;  // every frame captured is released at once
  MocapSampler sampler(config, {}, 11);
  const std::vector<MocapFrame> frames = run(sampler, bodies(4), 48000);
  std::size_t seen = 0;
  for (const MocapFrame& f : frames) seen += f.poses.size();
  const double offered = 4.0 * static_cast<double>(frames.size());  // 96,000
  const double dropped = (offered - static_cast<double>(seen)) / offered;
  // Binomial sd of the fraction: sqrt(0.1 * 0.9 / 96000) = 0.00097; 5 sd.
  EXPECT_NEAR(dropped, 0.1, 0.005);
  EXPECT_EQ(sampler.counters().poses_dropped, static_cast<std::uint64_t>(offered) - seen);
  EXPECT_EQ(sampler.counters().poses, seen);

  config.drop = 0.0;
  MocapSampler none(config, {}, 11);
  for (const MocapFrame& f : run(none, bodies(4), 2400)) EXPECT_EQ(f.poses.size(), 4u);
  config.drop = 1.0;
  MocapSampler all(config, {}, 11);
  const std::vector<MocapFrame> empty = run(all, bodies(4), 2400);
  EXPECT_EQ(empty.size(), 1200u);
  for (const MocapFrame& f : empty) EXPECT_TRUE(f.poses.empty());
}

TEST(MocapSamplerTest, FramesAreReleasedOneLatencyAfterCaptureAtTheRate) {
  MocapSimConfig config;
  config.latency = 0.05;
  config.rate = 100.0;  // not a divisor of the physics rate: slots fall between steps
  MocapSampler sampler(config, {}, 3);
  std::vector<double> released_at;
  const std::vector<MocapFrame> frames = run(sampler, bodies(2), 2400, &released_at);  // 10 s
  // Slots 0 .. 999 at k / 100 s, each captured at the first step at or after it.
  EXPECT_EQ(sampler.counters().frames, 1000u);
  ASSERT_EQ(frames.size() + sampler.queued(), 1000u);
  EXPECT_EQ(sampler.queued(), 5u);  // captured in the last 0.05 s, still waiting
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const double slot = static_cast<double>(k) / 100.0;
    EXPECT_GE(frames[k].capture_time, slot - 1e-9) << k;
    EXPECT_LT(frames[k].capture_time, slot + 1.0 / kPhysicsRate) << k;
    const double delay = released_at[k] - frames[k].capture_time;
    EXPECT_GE(delay, 0.05 - 1e-9) << k;
    EXPECT_LT(delay, 0.05 + 1.0 / kPhysicsRate) << k;
    if (k > 0) {
      EXPECT_GT(frames[k].stamp_ns, frames[k - 1].stamp_ns);
    }
  }
}

TEST(MocapSamplerTest, ZeroLatencyReleasesAtCapture) {
  MocapSimConfig config;
  config.latency = 0.0;
  MocapSampler sampler(config, {}, 3);
  std::vector<double> released_at;
  const std::vector<MocapFrame> frames = run(sampler, bodies(1), 480, &released_at);
  ASSERT_EQ(frames.size(), 240u);  // 120 Hz of a 240 Hz step: every other step
  for (std::size_t k = 0; k < frames.size(); ++k) EXPECT_EQ(released_at[k], frames[k].capture_time);
  EXPECT_EQ(sampler.queued(), 0u);
}

TEST(MocapSamplerTest, LateCallerSkipsMissedSlotsInsteadOfBunchingThem) {
  MocapSimConfig config;
  MocapSampler sampler(config, {}, 3);
  ASSERT_TRUE(sampler.capture_due(0.0));
  sampler.capture(0.0, 0, bodies(1));
  EXPECT_FALSE(sampler.capture_due(0.5 / 120.0));
  EXPECT_TRUE(sampler.capture_due(1.0 / 120.0));
  sampler.capture(1.0, 0, bodies(1));  // a second late: slots 2..119 are gone
  EXPECT_FALSE(sampler.capture_due(1.0 + 0.5 / 120.0));
  EXPECT_TRUE(sampler.capture_due(1.0 + 1.0 / 120.0));
  EXPECT_EQ(sampler.counters().frames, 2u);
}

TEST(MocapSamplerTest, HiddenBodyStopsAtItsTimeAndOthersAreUntouched) {
  MocapSimConfig config;
  config.drop = 0.0;
  MocapSampler plain(config, {}, 5);
  MocapSampler hiding(config, {{1, 0.5}}, 5);
  const std::vector<MocapFrame> a = run(plain, bodies(3), 480);
  const std::vector<MocapFrame> b = run(hiding, bodies(3), 480);
  ASSERT_EQ(a.size(), b.size());
  int frames_with_1 = 0;
  for (std::size_t k = 0; k < b.size(); ++k) {
    const bool before = b[k].capture_time < 0.5 - 1e-9;
    bool has_1 = false;
    for (const BodyPose& p : b[k].poses) has_1 = has_1 || p.id == 1;
    EXPECT_EQ(has_1, before) << "frame at " << b[k].capture_time;
    frames_with_1 += has_1 ? 1 : 0;
    // Bodies 0 and 2 get exactly the same noisy poses with or without the hide rule.
    for (const BodyPose& p : b[k].poses) {
      for (const BodyPose& q : a[k].poses) {
        if (q.id == p.id) {
          EXPECT_EQ(p.x, q.x);
          EXPECT_EQ(p.yaw, q.yaw);
        }
      }
    }
  }
  EXPECT_EQ(frames_with_1, 60);  // 0.5 s at 120 Hz
  EXPECT_TRUE(hiding.hidden(1, 0.5));
  EXPECT_FALSE(hiding.hidden(1, 0.49));
  EXPECT_FALSE(hiding.hidden(0, 100.0));
  EXPECT_EQ(hiding.counters().poses_hidden, 240u - 60u);
}

TEST(MocapSamplerTest, SameSeedSameFramesOtherSeedOtherNoise) {
  const MocapSimConfig config;
  MocapSampler a(config, {}, 9), b(config, {}, 9), c(config, {}, 10);
  const std::vector<MocapFrame> fa = run(a, bodies(3), 240), fb = run(b, bodies(3), 240), fc = run(c, bodies(3), 240);
  ASSERT_EQ(fa.size(), fb.size());
  bool differs = false;
  for (std::size_t k = 0; k < fa.size(); ++k) {
    ASSERT_EQ(fa[k].poses.size(), fb[k].poses.size());
    for (std::size_t j = 0; j < fa[k].poses.size(); ++j) EXPECT_EQ(fa[k].poses[j].x, fb[k].poses[j].x);
    if (!fc[k].poses.empty() && !fa[k].poses.empty() && fc[k].poses[0].x != fa[k].poses[0].x) differs = true;
  }
  EXPECT_TRUE(differs);
}

TEST(MocapSamplerTest, ConfigIsValidated) {
  MocapSimConfig config;
  config.rate = 0.5;
  EXPECT_THROW(MocapSampler(config, {}, 1), common::ConfigError);
  config = MocapSimConfig{};
  config.drop = 1.5;
  try {
    config.validate("lab.yaml");
    FAIL();
  } catch (const common::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("lab.yaml.drop"), std::string::npos) << e.what();
  }
  config = MocapSimConfig{};
  config.noise = std::nan("");
  EXPECT_THROW(config.validate("x"), common::ConfigError);
}

}  // namespace
}  // namespace mact::gateway
