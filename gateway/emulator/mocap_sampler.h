#pragma once
/// The motion-capture side of the lab emulator: samples the simulated robots'
/// true poses at the mocap rate and reports them as a real system does:
/// Gaussian noise on x, y and yaw, a body missing from a frame with
/// probability `drop`, bodies hidden from a given time on (an occluded
/// marker: the robot keeps moving, its poses stop), and every frame released
/// `latency` seconds after its capture. Plain C++ (no DDS): the emulator
/// publishes the released frames; the tests measure the statistics.
///
///   MocapSampler sampler(config, hide_rules, seed);
///   // every physics step, at simulated time t (seconds since start):
///   if (sampler.capture_due(t)) sampler.capture(t, stamp_ns, true_poses);
///   frames.clear();
///   sampler.release(t, frames);   // the frames captured at or before t - latency
///
/// Captures happen on physics steps, so a frame is captured at the first step
/// at or after its slot (k / rate) and released at the first step at or after
/// capture + latency: both quantised to the physics step.

#include <cstdint>
#include <deque>
#include <span>
#include <string>
#include <vector>

#include "common/util/rng.h"

namespace mact::gateway {

struct MocapSimConfig {
  /// Frames per second, in [1, 1000].
  double rate = 120.0;
  /// Gaussian standard deviation on x and y (each), metres, in [0, 0.1].
  double noise = 0.001;
  /// Gaussian standard deviation on yaw, radians, in [0, 1].
  double yaw_noise = 0.01;
  /// Capture to publish, seconds, in [0, 1].
  double latency = 0.01;
  /// Probability that a body's pose is missing from a frame, in [0, 1].
  double drop = 0.01;

  /// Throws ConfigError naming `context`.field.
  void validate(const std::string& context) const;
};

/// Robot `robot`'s poses are not reported from `after` seconds after the start on.
struct HideRule {
  int robot = 0;
  /// Seconds since the start, >= 0.
  double after = 0.0;
};

/// A rigid body's pose in the arena frame.
struct BodyPose {
  int id = 0;
  double x = 0.0;    ///< metres
  double y = 0.0;    ///< metres
  double yaw = 0.0;  ///< radians, counter-clockwise from +x, in [-pi, pi]
};

/// One mocap frame: the bodies seen (not dropped, not hidden), noisy.
struct MocapFrame {
  /// Simulated seconds since the start at capture.
  double capture_time = 0.0;
  /// System clock at capture, ns since the Unix epoch.
  std::int64_t stamp_ns = 0;
  std::vector<BodyPose> poses;
};

struct MocapCounters {
  std::uint64_t frames = 0;         ///< frames captured
  std::uint64_t poses = 0;          ///< poses reported (in captured frames)
  std::uint64_t poses_dropped = 0;  ///< missing by `drop`
  std::uint64_t poses_hidden = 0;   ///< missing by a hide rule
};

class MocapSampler {
 public:
  /// Validates `config` (ConfigError); `seed` fixes the noise and drops.
  MocapSampler(const MocapSimConfig& config, std::vector<HideRule> hide, std::uint64_t seed);

  /// True when the next frame slot has come at simulated time `time` (seconds).
  bool capture_due(double time) const;
  /// Captures a frame of `truth` at `time` (noise, drops, hide rules) and
  /// queues it; the next slot is the first after `time` (slots missed by a
  /// late caller are skipped, not captured twice).
  void capture(double time, std::int64_t stamp_ns, std::span<const BodyPose> truth);
  /// Moves every queued frame with capture_time + latency <= `time` to the
  /// end of `out`, oldest first; returns how many.
  std::size_t release(double time, std::vector<MocapFrame>& out);

  /// Is `robot` hidden at `time` by a hide rule?
  bool hidden(int robot, double time) const;
  /// Frames captured and not released yet.
  std::size_t queued() const { return queue_.size(); }
  const MocapCounters& counters() const { return counters_; }
  const MocapSimConfig& config() const { return config_; }

 private:
  double standard_normal();

  MocapSimConfig config_;
  std::vector<HideRule> hide_;
  common::Rng rng_;
  // Box-Muller makes two normals at a time; the second waits here.
  double spare_normal_ = 0.0;
  bool has_spare_ = false;
  // Slot k is at k / rate; the next one not captured yet.
  std::int64_t next_slot_ = 0;
  std::deque<MocapFrame> queue_;
  MocapCounters counters_;
};

}  // namespace mact::gateway
