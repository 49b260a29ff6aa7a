#pragma once
/// The gateway's configuration (deploy/configs/gateway.yaml, every key
/// documented there): the lab's scenario (robot physics, observation spec,
/// arena walls and the obstacle map), the robots (mocap body, goal, Wi-Fi
/// address), where poses come from and in which frame, which policy drives,
/// the outputs, the safety limits and whether the robots' transitions feed a
/// learner (transitions, lab_transitions.h).
///
///   GatewayConfig config = load_gateway_config("deploy/configs/gateway.yaml");
///   if (!robots_file.empty()) config.robots = load_robots_file(robots_file);
///   config.validate();

#include <cstdint>
#include <string>
#include <vector>

#include "common/sim/scenario_config.h"
#include "common/sim/types.h"
#include "gateway/epuck_link.h"
#include "gateway/epuck_protocol.h"
#include "gateway/lab_transitions.h"
#include "gateway/mocap_frame.h"
#include "gateway/safety.h"
#include "gateway/velocity_estimator.h"

namespace mact::gateway {

struct RobotConfig {
  std::uint32_t id = 0;    ///< robot id: mact/mocap id, mact/wheel_cmd robot_id
  std::string body;        ///< mocap body name (ROS 2 input topic rt/<prefix>/<body>/pose, cmd_vel rt/<body>/cmd_vel)
  common::Vec2 goal;       ///< arena frame, metres
  std::string tcp;         ///< E-puck2 Wi-Fi "a.b.c.d:port" (port 1000 on a real robot); empty: none
};

/// Which learned policy drives the robots.
enum class PolicySource {
  kFile,      ///< the pinned `policy.spec`, never swapped
  kPromoted,  ///< start from `policy.spec` (or stopped if empty); swap to each mact/promoted_policy
  kLive,      ///< follow the training policy on mact/policy (explicit opt-in)
};
const char* to_string(PolicySource source);

struct PolicyConfig {
  PolicySource source = PolicySource::kFile;
  /// "NAME[=FILE]": apf, orca, go_to_goal, or e.g. mact=docs/results/long/10_mact_s1/policy.bin.
  std::string spec;
};

enum class MocapInput {
  kMact,  ///< mact/mocap (MocapPose, id = robot id)
  kRos2,  ///< rt/<ros2_prefix>/<body>/pose (geometry_msgs PoseStamped), as vrpn_mocap publishes
};

struct MocapConfig {
  MocapInput input = MocapInput::kMact;
  std::string ros2_prefix = "vrpn_mocap";
  MocapFrameTransform frame;
  VelocityEstimatorConfig estimator;
};

struct OutputsConfig {
  bool wheel_cmd = true;   ///< mact/wheel_cmd
  bool cmd_vel = false;    ///< ROS 2 rt/<body>/cmd_vel (geometry_msgs Twist), for the e-puck ROS 2 driver
  bool tcp = true;         ///< E-puck2 Wi-Fi to each robot with a `tcp` address
  EpuckConfig epuck;
  EpuckLinkConfig link;
};

struct GatewayConfig {
  std::string scenario_path = "deploy/configs/scenario_10.yaml";
  /// The lab: arena walls, the obstacle map (arena.obstacles), robot radius,
  /// v_max, axle, arrival radius, the observation spec. num_agents is set to
  /// the number of robots.
  common::ScenarioConfig scenario;
  std::string baselines_path = "deploy/configs/baselines.yaml";  ///< APF/ORCA parameters
  std::vector<RobotConfig> robots;
  PolicyConfig policy;
  MocapConfig mocap;
  OutputsConfig outputs;
  SafetyConfig safety;
  /// The robots' transitions on mact/transitions (off by default).
  LabTransitionsConfig transitions;
  /// Seconds between control steps; 0 = the scenario's dt (the policy's training step).
  double control_period = 0.0;
  std::uint32_t domain = 0;
  std::string topic_prefix = "mact/";
  /// Seconds between status lines (robots moving/stopped and why, latency).
  double status_period = 2.0;

  /// control_period, or the scenario's dt when it is 0.
  double period() const { return control_period > 0.0 ? control_period : scenario.episode.dt; }
  /// Throws ConfigError naming the field: robots (1..64, unique ids and bodies,
  /// goals inside the walls, tcp addresses "a.b.c.d:port"), every section
  /// (transitions: actor_id >= 1, chunk_length in [1, 10000]).
  void validate() const;
};

/// Reads a gateway YAML strictly (unknown keys throw ConfigError naming them);
/// `scenario` and `robots_file` paths are taken as written (relative to the
/// working directory, as every MACT config). Validates.
GatewayConfig load_gateway_config(const std::string& path);

/// The `robots:` list of a YAML file (the lab emulator's robots_out, or a
/// lab's own robots file). Throws ConfigError naming the file and field.
std::vector<RobotConfig> load_robots_file(const std::string& path);

/// Splits "a.b.c.d:port"; throws ConfigError naming `field` otherwise.
void parse_tcp_address(const std::string& text, const std::string& field, std::string& host, int& port);

}  // namespace mact::gateway
