#pragma once
/// Velocities of one robot from its motion-capture pose stream: the policy's
/// observation needs v, omega, vx, vy (common::AgentKinematics), mocap gives
/// only poses.
///
/// Method: a least-squares line fitted to x(t), y(t) and the unwrapped yaw(t)
/// over the poses of the last `window` seconds, evaluated at the newest
/// sample. The slopes are vx, vy, omega; the fitted values at the newest time
/// are the position and heading (less noisy than the raw pose: about 0.6 of
/// its noise at 10 samples); v is (vx, vy) projected on the heading. Dropped
/// frames and timestamp jitter need nothing special (the fit uses the real
/// stamps); yaw is unwrapped across +-pi sample to sample.
///
/// A line reports the velocity of the window's middle, so it lags by about
/// window / 2 (60 ms at the default): on a circle at v = 0.1 m/s,
/// omega = 1.5 rad/s the world velocity (vx, vy) is off by
/// v * omega * window / 2 = 0.009 m/s (v and omega are not: the velocity
/// turns, its length and the yaw rate stay), and after an instant stop v
/// reaches 0 one window later. The default window is the measured trade-off between
/// that lag and the noise (see VelocityEstimatorConfig::window).
///
///   VelocityEstimator estimator;                  // one per robot
///   estimator.add({stamp, x, y, yaw});            // every mocap frame
///   if (auto k = estimator.estimate()) ...        // at each control step
///
/// Allocation-free after construction (a fixed ring of max_samples poses);
/// an estimate costs O(samples in the window). Not thread-safe.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/sim/types.h"

namespace mact::gateway {

/// One pose of a robot: t seconds (any monotonic origin), x, y metres, yaw radians (any range).
struct PoseSample {
  double t = 0.0;
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
};

struct VelocityEstimatorConfig {
  /// Seconds of poses fitted, > 0. Measured in the brief's worst sampling
  /// (100 Hz, 10% dropped frames, +-10% interval and +-0.5 ms stamp jitter,
  /// 1 mm / 0.01 rad noise; three seeds of the tracks in
  /// tests/gateway/velocity_estimator_test.cpp, WindowTradesNoiseForLag),
  /// RMS against the truth:
  ///
  ///   window  v (line)  omega (line)  |v_xy| (circle)  v 40-60 ms after a stop
  ///   0.06 s  0.023     0.23          0.034            0.027
  ///   0.08 s  0.015     0.15          0.023            0.037
  ///   0.10 s  0.011     0.11          0.017            0.051
  ///   0.12 s  0.0087    0.086         0.015            0.062
  ///   0.14 s  0.0071    0.070         0.014            0.071
  ///   0.16 s  0.0059    0.059         0.014            0.075
  ///
  /// 0.12 s is the shortest window that keeps v within 0.01 m/s and omega
  /// within 0.1 rad/s RMS there (7% of v_max = 0.14 m/s); it lags 60 ms,
  /// under two control steps of 0.032 s. Longer windows buy little on a
  /// curve (the lag bias grows as the noise falls) and stop later.
  double window = 0.12;
  /// Fewer samples in the window than this: velocities 0, pose = the newest
  /// raw one. >= 2.
  int min_samples = 3;
  /// Samples spanning less time than this: velocities 0 as well (a line
  /// through a few milliseconds turns millimetres of noise into m/s).
  /// Seconds, in [0, window].
  double min_span = 0.02;
  /// After a silence longer than this (seconds, > 0) the fit restarts from
  /// the new pose (no velocity across a gap).
  double max_gap = 0.1;
  /// Ring capacity: at most this many of the newest poses are fitted even
  /// when more fall inside the window (0.12 s at 360 Hz is 44). In [2, 4096].
  int max_samples = 64;

  /// Throws ConfigError naming `context`.field.
  void validate(const std::string& context) const;
};

class VelocityEstimator {
 public:
  /// Validates `config` (context "velocity_estimator").
  explicit VelocityEstimator(const VelocityEstimatorConfig& config = {});

  /// Adds a pose. A sample not newer than the newest one, or with a
  /// non-finite field, is ignored and gives false.
  bool add(const PoseSample& pose);
  /// The kinematics at the newest sample's time; nullopt before the first
  /// pose. Does not age: compare last_time() with the clock for staleness.
  std::optional<common::AgentKinematics> estimate() const;
  /// Stamp of the newest sample, seconds; -infinity before the first pose.
  double last_time() const;
  /// Poses currently in the fit.
  int num_samples() const { return count_; }
  /// Samples refused by add() (not newer, or non-finite) since construction.
  std::uint64_t rejected() const { return rejected_; }
  /// Fit restarts after a gap longer than max_gap, since construction.
  std::uint64_t restarts() const { return restarts_; }
  /// Forgets every pose (counters stay).
  void reset();

  const VelocityEstimatorConfig& config() const { return config_; }

 private:
  /// A stored pose with its yaw unwrapped against the previous sample.
  struct Sample {
    double t = 0.0;
    double x = 0.0;
    double y = 0.0;
    double yaw = 0.0;
  };
  const Sample& at(int k) const;  // k = 0: oldest in the ring

  VelocityEstimatorConfig config_;
  std::vector<Sample> ring_;
  int head_ = 0;   // index of the oldest sample
  int count_ = 0;
  double last_raw_yaw_ = 0.0;
  std::uint64_t rejected_ = 0;
  std::uint64_t restarts_ = 0;
};

}  // namespace mact::gateway
