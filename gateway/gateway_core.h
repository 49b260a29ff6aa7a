#pragma once
/// The gateway's control step, without DDS or sockets (gateway_service.h
/// wires it to them): mocap poses of every robot -> velocity estimates -> the
/// simulator's own observation builder (neighbours = the other tracked
/// robots, obstacles = the lab map) -> the policy -> the simulator's safety
/// filter when the lab's scenario turns it on (safety_filter.enabled: no
/// action may drive a robot into a danger state) -> the simulator's own
/// action-to-wheel mapping -> the safety layer -> one command per robot.
///
///   GatewayCore core(config);
///   core.set_policy(make_policy(...), 0, why);
///   core.on_pose(robot, capture_time, x, y, yaw, received);   // as poses arrive
///   for (const RobotCommand& c : core.step(now)) send(c);     // every control period
///   for (const RobotCommand& c : core.stop_all(now)) send(c); // at exit
///   core.lab_steps(steps);  lab_transitions.record(steps);   // after a step, when recording
///
/// A policy is swapped between steps (set_policy), never during one; one
/// whose observation-spec hash differs from the lab's is refused and the
/// running one stays. Times are seconds: `capture_time` on the mocap's clock
/// (for velocities), `received` and `now` on one monotonic clock (for
/// staleness), so clock offsets between hosts do not matter.

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "common/nn/matrix.h"
#include "common/policy/policy.h"
#include "common/sim/observation.h"
#include "common/sim/safety_filter.h"
#include "common/sim/wheels.h"
#include "gateway/gateway_config.h"
#include "gateway/lab_transitions.h"
#include "gateway/safety.h"
#include "gateway/velocity_estimator.h"

namespace mact::gateway {

struct RobotCommand {
  std::uint32_t robot_id = 0;
  common::WheelSpeeds speeds;        ///< what goes to the wheels, m/s
  std::uint8_t reasons = kStopNone;  ///< why zero (StopReason bits); kStopNone: the policy's command
  std::uint64_t policy_version = 0;
  std::uint64_t step = 0;            ///< control step, consecutive from 1
};

struct GatewayCounters {
  std::uint64_t steps = 0;
  std::uint64_t poses = 0;
  std::uint64_t poses_ignored = 0;     ///< unknown robot, not newer, non-finite
  std::uint64_t policies_applied = 0;
  std::uint64_t policies_refused = 0;
  /// Robot-steps whose action the safety filter changed (scenario key
  /// safety_filter.enabled; common/sim/safety_filter.h).
  std::uint64_t actions_filtered = 0;
};

class GatewayCore {
 public:
  /// `config` validated. Without a policy every robot stays stopped (kStopNoPolicy).
  explicit GatewayCore(const GatewayConfig& config);

  int num_robots() const { return static_cast<int>(robots_.size()); }
  const RobotConfig& robot(int index) const { return config_.robots[static_cast<std::size_t>(index)]; }
  std::optional<int> robot_by_id(std::uint32_t id) const;
  std::optional<int> robot_by_body(const std::string& body) const;
  const common::ObservationSpec& obs_spec() const { return spec_; }

  /// A pose in the mocap's frame (the configured transform is applied here).
  /// False when ignored (not newer than the last, non-finite).
  bool on_pose(int robot, double capture_time, double x, double y, double yaw, double received);
  /// One mact/estop sample.
  void on_estop(const std::string& source, bool active);

  /// Installs `policy` (with its version: 0 for a pinned file) for the next
  /// step. Refused (false, `why` says why) when its observation-spec hash is
  /// non-zero and differs from the lab's; the running policy stays.
  bool set_policy(std::unique_ptr<common::Policy> policy, std::uint64_t version, std::string& why);
  bool has_policy() const { return policy_ != nullptr; }
  std::uint64_t policy_version() const { return policy_version_; }
  std::string policy_name() const;

  /// One control step at `now`.
  const std::vector<RobotCommand>& step(double now);
  /// Zero for every robot (kStopShutdown): at exit, on a signal.
  const std::vector<RobotCommand>& stop_all();
  /// The commands of the last step() or stop_all().
  const std::vector<RobotCommand>& last_commands() const { return commands_; }
  /// The observation row (obs_spec().dim() floats) the last step() fed the
  /// policy for `robot`; empty when it built none (no fresh pose, no policy)
  /// and after stop_all(). Valid until the next step().
  std::span<const float> observation(int robot) const;
  /// What LabTransitions::record() needs of the last step() (or stop_all()),
  /// one entry per robot: its observation row, the position the step used
  /// (the estimate; where last seen when stale), goal, stop reasons, the
  /// speeds sent and the policy version. `out` is resized to num_robots().
  void lab_steps(std::vector<LabRobotStep>& out) const;

  /// The arena-frame kinematics estimated for a robot (nullopt: no pose yet).
  std::optional<common::AgentKinematics> kinematics(int robot) const;
  /// Monotonic time of the robot's newest pose (-infinity: none).
  double last_pose_received(int robot) const;
  const EStopLatch& estop() const { return estop_; }
  const SafetyLayer& safety() const { return safety_; }
  const GatewayCounters& counters() const { return counters_; }

 private:
  /// The safety filter over the actions of `acting` (rows of actions_) into
  /// filtered_actions_ (index = neighbours_).
  void apply_safety_filter(const std::vector<int>& acting);

  struct Robot {
    VelocityEstimator estimator;
    double received = -1e300;
    double last_command_time = -1e300;
  };

  GatewayConfig config_;
  common::ObservationSpec spec_;
  std::vector<Robot> robots_;
  SafetyLayer safety_;
  EStopLatch estop_;
  std::unique_ptr<common::Policy> policy_;
  std::uint64_t policy_version_ = 0;
  GatewayCounters counters_;
  // Per-step scratch (sized once).
  std::vector<common::NeighbourState> neighbours_;
  std::vector<int> acting_;
  std::vector<int> known_index_;  // robot -> index in neighbours_ (-1: no pose yet)
  std::vector<int> obs_row_;      // robot -> row of obs_ in the last step (-1: none)
  common::RowMatrix obs_;
  common::RowMatrix actions_;
  // The safety filter's view (index = neighbours_) and its filtered actions.
  std::vector<common::SafetyRobot> safety_robots_;
  std::vector<float> filtered_actions_;
  std::vector<RobotCommand> commands_;
};

}  // namespace mact::gateway
