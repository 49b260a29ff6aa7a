#pragma once
/// The lab emulator: N simulated E-puck2 robots in the Box2D arena, presented
/// exactly as a lab presents real ones, for tests and demos without hardware:
/// motion-capture poses out (mact/mocap and/or ROS 2 PoseStamped as
/// vrpn_mocap publishes them), wheel commands in (the E-puck2 Wi-Fi TCP
/// protocol per robot, mact/wheel_cmd, ROS 2 cmd_vel). Like real robots the
/// simulated ones never stop on their own: every robot drives at its last
/// commanded wheel speeds, through its goal, forever (the arena free-running).
///
///   LabEmulatorConfig config = load_lab_emulator_config("deploy/configs/lab_emulator.yaml");
///   config.validate();
///   LabEmulator emulator(config);   // binds the TCP ports
///   emulator.run();                 // DDS + the real-time loop, until stop() (signal-safe)
///
/// LabCore is everything but DDS and the clock (the arena, the TCP servers,
/// the command handling, the mocap sampler, the metrics), stepped by the
/// caller: the unit tests drive it directly.
///
///   LabCore core(config);
///   core.step(stamp_ns);             // polls every TCP port, one physics step, mocap capture
///   core.command_wheels(1, 0.05, 0.05);
///   core.release_frames(frames);     // frames whose latency has passed
///
/// Robot i is arena agent i: MocapPose.id, WheelCmd.robot_id, the TCP port
/// tcp_base_port + i and the body name body_prefix + i all use the same i.

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "common/sim/arena.h"
#include "common/sim/scenario_config.h"
#include "common/sim/wheels.h"
#include "common/util/yaml_fields.h"
#include "gateway/emulator/epuck_tcp_server.h"
#include "gateway/emulator/mocap_sampler.h"
#include "gateway/epuck_protocol.h"

namespace mact::gateway {

/// Which mocap topics the emulator publishes.
enum class MocapOutput {
  kMact,  ///< mact/mocap (MocapPose)
  kRos2,  ///< rt/<ros2_prefix>/<body>/pose (geometry_msgs PoseStamped), one topic per robot
  kBoth,
};
/// "mact" / "ros2" / "both".
const char* to_string(MocapOutput output);
/// Parses "mact" / "ros2" / "both"; throws ConfigError naming `field` otherwise.
MocapOutput parse_mocap_output(const std::string& text, const std::string& field);

struct LabEmulatorConfig {
  /// Names the config in error messages (the loader sets the file path).
  std::string source = "lab_emulator";
  /// Where the scenario came from (a file, or "<config>.scenario" when inline); for messages.
  std::string scenario_source = "deploy/configs/scenario_10.yaml";
  /// The scenario as read (arena, robots, danger, arrival radius); the
  /// simulation runs simulation_scenario(), derived from it.
  common::ScenarioConfig scenario;
  /// Robots N; 0: the scenario's agents.num_agents. In [0, 64].
  int robots = 0;
  /// Arena::reset seed (starts, goals; jitter if on) and the mocap noise stream.
  std::uint64_t seed = 1;
  /// Start/goal jitter (overrides the scenario's starts.jitter); off: the
  /// symmetric circle crossing, every robot facing its goal.
  bool start_jitter = false;
  /// Physics steps per second (the arena's dt = 1 / physics_rate), Hz, in
  /// [10, 1000] and >= mocap.rate. Paced in real time.
  double physics_rate = 240.0;
  MocapSimConfig mocap;
  MocapOutput mocap_output = MocapOutput::kMact;
  /// ROS 2 poses go to rt/<ros2_prefix>/<body>/pose (vrpn_mocap's names).
  std::string ros2_prefix = "vrpn_mocap";
  /// Body (rigid body / tracker) name of robot i: body_prefix + i.
  std::string body_prefix = "epuck_";
  /// header.frame_id of the ROS 2 poses.
  std::string frame_id = "world";
  /// ROS 2 velocity commands come from rt/<cmd_vel_prefix><body>/cmd_vel.
  std::string cmd_vel_prefix;
  /// DDS domain id, in [0, 232].
  std::uint32_t domain = 0;
  /// mact/ topics are <topic_prefix>mocap and <topic_prefix>wheel_cmd.
  std::string topic_prefix = "mact/";
  /// Robot i listens on 127.0.0.1:(tcp_base_port + i); 0: any free port for
  /// each (written to robots_out). In [0, 65535 - (N - 1)].
  int tcp_base_port = 41000;
  /// false (a real E-puck2, no watchdog): a robot whose TCP client goes away
  /// keeps its last speed. true: its wheels are zeroed (a link guard).
  bool stop_on_link_loss = false;
  /// Robots whose poses stop being published from a time on (an occluded marker).
  std::vector<HideRule> hide;
  /// The robots file (ids, bodies, starts, goals, TCP endpoints), written once
  /// at start, atomically; empty: none.
  std::string robots_out;
  /// The per-robot metrics CSV, rewritten atomically every metrics_period and
  /// at exit; empty: none.
  std::string metrics_out;
  /// Seconds between metrics_out rewrites, in [0.05, 3600].
  double metrics_period = 0.5;
  /// Stop after this many simulated seconds (0: until stop()); >= 0. Command line only.
  double max_seconds = 0.0;

  /// N: robots, or the scenario's when robots is 0.
  int num_robots() const;
  /// body_prefix + robot.
  std::string body_name(int robot) const;
  /// The scenario the arena runs: N robots, start_jitter, dt = 1 / physics_rate,
  /// arrival mode continue, free running.
  common::ScenarioConfig simulation_scenario() const;
  /// Throws ConfigError naming the field and value (including the derived
  /// scenario and every topic name).
  void validate() const;
};

/// Reads a lab emulator YAML strictly (unknown keys are errors naming them).
/// `scenario` is a scenario file path or an inline mapping of the scenario
/// keys. Does not validate (the caller applies command-line overrides first).
LabEmulatorConfig load_lab_emulator_config(const std::string& path);
/// Same, from a parsed node; `context` names the source in messages.
LabEmulatorConfig lab_emulator_config_from_yaml(const YAML::Node& node, const std::string& context);
/// Parses "ID@SECONDS" (e.g. "1@5.5"); throws ConfigError naming `what` otherwise.
HideRule parse_hide_rule(const std::string& text, const std::string& what);

/// One robot's row of metrics_out.
struct RobotStatus {
  int id = 0;
  double x = 0.0;    ///< true position, metres
  double y = 0.0;    ///< true position, metres
  double yaw = 0.0;  ///< true heading, radians
  double left = 0.0;   ///< wheel speed in force, m/s
  double right = 0.0;  ///< wheel speed in force, m/s
  /// Ever within the scenario's arrival radius of its goal.
  bool arrived = false;
  /// Simulated seconds from the start to the first arrival; -1 if never.
  double arrival_time = -1.0;
  /// Physics steps before (and including) the first arrival, and of those the
  /// ones in a danger state (the arena's definition); entries into danger.
  int steps_before_arrival = 0;
  int danger_steps = 0;
  int collisions = 0;
  /// Smallest gap seen (over the whole run) between this robot's body and
  /// another robot's body or a cylinder's surface, metres (walls not counted;
  /// infinity, "inf" in the CSV, for a lone robot in an arena without cylinders).
  double min_clearance = 0.0;
  /// Commands received (TCP packets, wheel_cmd and cmd_vel samples).
  std::uint64_t commands = 0;
  /// A TCP client is connected now.
  bool connected = false;
};

/// The metrics CSV: a header line
/// `id,x,y,yaw,left,right,arrived,arrival_time,danger_steps,steps_before_arrival,collisions,min_clearance,commands,connected`
/// and one row per robot (booleans as 0/1).
std::string metrics_csv(const std::vector<RobotStatus>& rows);
/// Writes `text` to `path` + ".tmp", then renames it over `path`; throws
/// ConfigError naming the file on failure.
void write_text_atomically(const std::string& path, const std::string& text);

struct LabCounters {
  std::uint64_t commands_refused = 0;  ///< non-finite speeds or an unknown robot id
  std::uint64_t bad_headers = 0;       ///< TCP packets refused (summed over robots)
  std::uint64_t links_lost = 0;        ///< TCP clients gone (summed over robots)
};

class LabCore {
 public:
  /// Validates `config` (ConfigError), resets the arena with config.seed and
  /// listens on every robot's TCP port (ConfigError when one cannot be bound).
  explicit LabCore(const LabEmulatorConfig& config);

  int num_robots() const { return arena_.num_agents(); }
  /// Simulated seconds since the start.
  double time() const;
  /// Physics steps since the start.
  std::int64_t steps() const { return steps_; }
  /// Physics step, seconds.
  double dt() const { return dt_; }
  const LabEmulatorConfig& config() const { return config_; }
  /// The port robot `robot` listens on.
  int tcp_port(int robot) const;

  /// Sets the robot's wheel speeds (m/s, clamped to the firmware's limit,
  /// kFirmwareMaxSteps) and counts a command. False (counted as refused,
  /// nothing changed) for an unknown robot or a non-finite speed. The newest
  /// command wins; TCP packets are taken in step(), so a packet taken in a
  /// step wins over a DDS command given before that step.
  bool command_wheels(std::int64_t robot, double left, double right);
  /// A body twist (v m/s, omega rad/s; ROS 2 cmd_vel) through twist_to_wheels.
  bool command_twist(std::int64_t robot, double v, double omega);

  /// One physics step: services every robot's TCP port (newest packet wins;
  /// link loss zeroes the wheels only with stop_on_link_loss), steps the
  /// arena at the wheel speeds in force, updates clearances, and captures a
  /// mocap frame stamped `stamp_ns` (system clock, ns) when one is due.
  void step(std::int64_t stamp_ns);
  /// Appends the frames whose latency has passed to `out`, oldest first.
  std::size_t release_frames(std::vector<MocapFrame>& out);

  /// The wheel speeds in force, m/s.
  common::WheelSpeeds wheels(int robot) const;
  bool connected(int robot) const;
  /// Every robot's metrics row, now.
  std::vector<RobotStatus> status() const;
  const common::Arena& arena() const { return arena_; }
  const MocapSampler& mocap() const { return sampler_; }
  const LabCounters& counters() const { return counters_; }
  /// The robots_out text, for the gateway:
  ///   # written by mact_lab_emulator
  ///   robots:
  ///     - id: 0
  ///       body: epuck_0
  ///       goal: [-0.85, 0.0]
  ///       start: [0.85, 0.0]
  ///       tcp: "127.0.0.1:41000"
  /// (metres, to the micrometre; one entry per robot, in id order).
  std::string robots_yaml() const;
  /// A one-line summary: arrivals, danger-state rate, collisions, commands.
  std::string summary() const;

 private:
  void update_clearances();

  LabEmulatorConfig config_;
  common::Arena arena_;
  double dt_;
  double max_wheel_speed_;
  EpuckConfig epuck_;
  MocapSampler sampler_;
  std::vector<EpuckTcpServer> servers_;
  std::vector<common::WheelSpeeds> wheels_;
  std::vector<std::uint64_t> commands_;
  std::vector<double> min_clearance_;
  std::vector<float> actions_;
  std::vector<BodyPose> truth_;
  std::int64_t steps_ = 0;
  LabCounters counters_;
};

/// The process: a LabCore paced in real time, with its DDS edge.
class LabEmulator {
 public:
  /// Validates and builds the core (binds the TCP ports).
  explicit LabEmulator(const LabEmulatorConfig& config);
  ~LabEmulator();
  /// Sets up DDS (DdsError/ConfigError on failure), writes robots_out, then
  /// steps the core at physics_rate in real time (sleep_until on the steady
  /// clock) until stop() or max_seconds; writes metrics_out every
  /// metrics_period and at exit, and logs a summary. Falling behind real time
  /// is logged (at most every 5 s); more than 0.25 s behind, the backlog is
  /// dropped (simulated time then lags the wall clock by it).
  void run();
  /// Signal-safe.
  void stop() { stop_.store(true); }
  const LabCore& core() const { return *core_; }

 private:
  std::unique_ptr<LabCore> core_;
  std::atomic<bool> stop_{false};
};

}  // namespace mact::gateway
