// The lab emulator's config, its DDS-free core (LabCore) and its file
// outputs. The DDS edge and the real-time loop are in lab_emulator_dds.cpp.
#include "gateway/emulator/lab_emulator.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>

#include "common/check.h"
#include "common/dds/topics.h"
#include "common/util/config_error.h"

namespace mact::gateway {
namespace {

// A coordinate for robots_out: micrometres, trailing zeros trimmed, at
// least one decimal ("0.85", "-0.425", "0.0"), never "-0.0".
std::string coordinate(double value) {
  double rounded = std::round(value * 1e6) / 1e6;
  if (rounded == 0.0) rounded = 0.0;  // -0.0 -> 0.0
  std::string text = fmt::format("{:.6f}", rounded);
  while (text.size() > 1 && text.back() == '0' && text[text.size() - 2] != '.') text.pop_back();
  return text;
}

const LabEmulatorConfig& validated(const LabEmulatorConfig& config) {
  config.validate();
  return config;
}

}  // namespace

const char* to_string(MocapOutput output) {
  switch (output) {
    case MocapOutput::kMact: return "mact";
    case MocapOutput::kRos2: return "ros2";
    case MocapOutput::kBoth: return "both";
  }
  return "?";
}

MocapOutput parse_mocap_output(const std::string& text, const std::string& field) {
  if (text == "mact") return MocapOutput::kMact;
  if (text == "ros2") return MocapOutput::kRos2;
  if (text == "both") return MocapOutput::kBoth;
  throw common::ConfigError(field + " = '" + text + "': must be 'mact', 'ros2' or 'both'");
}

int LabEmulatorConfig::num_robots() const { return robots > 0 ? robots : scenario.agents.num_agents; }

std::string LabEmulatorConfig::body_name(int robot) const { return body_prefix + std::to_string(robot); }

common::ScenarioConfig LabEmulatorConfig::simulation_scenario() const {
  common::ScenarioConfig s = scenario;
  s.agents.num_agents = num_robots();
  s.starts.jitter = start_jitter;
  s.episode.dt = 1.0 / physics_rate;
  s.episode.arrival_mode = common::ArrivalMode::kContinue;
  s.episode.free_running = true;
  return s;
}

void LabEmulatorConfig::validate() const {
  const std::string& c = source;
  common::require(robots >= 0 && robots <= 64, c, "robots", robots, "in [0, 64] (0: the scenario's N)");
  common::require_in_range(c, "physics_rate", physics_rate, 10.0, 1000.0);
  mocap.validate(c);
  common::require(mocap.rate <= physics_rate, c, "mocap_rate", mocap.rate,
                  "at most physics_rate (frames are captured on physics steps)");
  const int n = num_robots();
  common::require(domain <= 232, c, "domain", domain, "in [0, 232]");
  common::require(tcp_base_port >= 0 && tcp_base_port + n - 1 <= 65535, c, "tcp_base_port", tcp_base_port,
                  "in [0, 65535 - (robots - 1)] (0: any free port)");
  common::require_in_range(c, "metrics_period", metrics_period, 0.05, 3600.0);
  common::require_non_negative(c, "max_seconds", max_seconds);
  for (std::size_t k = 0; k < hide.size(); ++k) {
    const std::string item = c + ".hide[" + std::to_string(k) + "]";
    common::require(hide[k].robot >= 0 && hide[k].robot < n, item, "id", hide[k].robot,
                    "a robot id in [0, " + std::to_string(n - 1) + "]");
    common::require_non_negative(item, "after", hide[k].after);
  }
  if (body_prefix.empty()) throw common::ConfigError(c + ".body_prefix: must not be empty");
  if (frame_id.empty()) throw common::ConfigError(c + ".frame_id: must not be empty");
  try {
    const common::ScenarioConfig s = simulation_scenario();
    s.validate();
  } catch (const common::ConfigError& e) {
    throw common::ConfigError(c + ": scenario (" + scenario_source + ", " + std::to_string(n) + " robots): " +
                              e.what());
  }
  // Every topic name, so that a bad prefix fails here and not once DDS is up.
  try {
    common::dds::topic_name(topic_prefix, common::dds::kMocapTopic);
    for (int i = 0; i < n; ++i) {
      common::dds::ros2_topic_name(ros2_prefix + "/" + body_name(i) + "/", "pose");
      common::dds::ros2_topic_name(cmd_vel_prefix + body_name(i) + "/", "cmd_vel");
    }
  } catch (const common::ConfigError& e) {
    throw common::ConfigError(c + " (topic_prefix, ros2_prefix, body_prefix or cmd_vel_prefix): " + e.what());
  }
}

HideRule parse_hide_rule(const std::string& text, const std::string& what) {
  const std::size_t at = text.find('@');
  HideRule rule;
  bool ok = at != std::string::npos && at > 0 && at + 1 < text.size();
  if (ok) {
    try {
      std::size_t used = 0;
      const std::string id = text.substr(0, at);
      const int robot = std::stoi(id, &used);
      ok = used == id.size();
      const std::string seconds = text.substr(at + 1);
      const double after = std::stod(seconds, &used);
      ok = ok && used == seconds.size() && std::isfinite(after);
      rule.robot = robot;
      rule.after = after;
    } catch (const std::exception&) {
      ok = false;
    }
  }
  if (!ok) throw common::ConfigError(what + " = '" + text + "': must be ID@SECONDS, e.g. 1@5.5");
  return rule;
}

LabEmulatorConfig lab_emulator_config_from_yaml(const YAML::Node& node, const std::string& context) {
  LabEmulatorConfig config;
  config.source = context;
  common::FieldReader reader(node, context);
  const YAML::Node scenario = reader.raw("scenario");
  if (!scenario || scenario.IsNull()) {
    config.scenario = common::load_scenario_config(config.scenario_source);
  } else if (scenario.IsScalar()) {
    config.scenario_source = scenario.Scalar();
    config.scenario = common::load_scenario_config(config.scenario_source);
  } else if (scenario.IsMap()) {
    config.scenario_source = context + ".scenario";
    config.scenario = common::scenario_config_from_yaml(scenario, config.scenario_source);
  } else {
    throw common::ConfigError(context + ".scenario: expected a scenario file path or a mapping of scenario keys");
  }
  reader.read("robots", config.robots);
  reader.read("seed", config.seed);
  reader.read("start_jitter", config.start_jitter);
  reader.read("physics_rate", config.physics_rate);
  reader.read("mocap_rate", config.mocap.rate);
  reader.read("noise", config.mocap.noise);
  reader.read("yaw_noise", config.mocap.yaw_noise);
  reader.read("latency", config.mocap.latency);
  reader.read("drop", config.mocap.drop);
  std::string output = to_string(config.mocap_output);
  reader.read("mocap_output", output);
  config.mocap_output = parse_mocap_output(output, context + ".mocap_output");
  reader.read("ros2_prefix", config.ros2_prefix);
  reader.read("body_prefix", config.body_prefix);
  reader.read("frame_id", config.frame_id);
  reader.read("cmd_vel_prefix", config.cmd_vel_prefix);
  reader.read("domain", config.domain);
  reader.read("topic_prefix", config.topic_prefix);
  reader.read("tcp_base_port", config.tcp_base_port);
  reader.read("stop_on_link_loss", config.stop_on_link_loss);
  reader.read("robots_out", config.robots_out);
  reader.read("metrics_out", config.metrics_out);
  reader.read("metrics_period", config.metrics_period);
  const YAML::Node hide = reader.raw("hide");
  if (hide && !hide.IsNull()) {
    if (!hide.IsSequence()) throw common::ConfigError(context + ".hide: expected a list of {id, after} or \"ID@SECONDS\"");
    for (std::size_t k = 0; k < hide.size(); ++k) {
      const std::string item = context + ".hide[" + std::to_string(k) + "]";
      if (hide[k].IsScalar()) {
        config.hide.push_back(parse_hide_rule(hide[k].Scalar(), item));
        continue;
      }
      common::FieldReader entry(hide[k], item);
      HideRule rule;
      if (!entry.has("id") || !entry.has("after")) throw common::ConfigError(item + ": needs both id and after");
      entry.read("id", rule.robot);
      entry.read("after", rule.after);
      entry.finish();
      config.hide.push_back(rule);
    }
  }
  reader.finish();
  return config;
}

LabEmulatorConfig load_lab_emulator_config(const std::string& path) {
  return lab_emulator_config_from_yaml(common::load_yaml_file(path), path);
}

std::string metrics_csv(const std::vector<RobotStatus>& rows) {
  std::string text =
      "id,x,y,yaw,left,right,arrived,arrival_time,danger_steps,steps_before_arrival,collisions,min_clearance,"
      "commands,connected\n";
  for (const RobotStatus& r : rows) {
    text += fmt::format("{},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{},{:.4f},{},{},{},{:.6f},{},{}\n", r.id, r.x, r.y,
                        r.yaw, r.left, r.right, r.arrived ? 1 : 0, r.arrival_time, r.danger_steps,
                        r.steps_before_arrival, r.collisions, r.min_clearance, r.commands, r.connected ? 1 : 0);
  }
  return text;
}

void write_text_atomically(const std::string& path, const std::string& text) {
  const std::string temporary = path + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw common::ConfigError(path + ": cannot open '" + temporary + "' for writing");
    out << text;
    out.flush();
    if (!out) throw common::ConfigError(path + ": write failed");
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    std::remove(temporary.c_str());
    throw common::ConfigError(path + ": cannot rename '" + temporary + "' into place");
  }
}

LabCore::LabCore(const LabEmulatorConfig& config)
    : config_(validated(config)),
      arena_(config_.simulation_scenario()),
      dt_(arena_.config().episode.dt),
      sampler_(config_.mocap, config_.hide, common::derive_seed(config_.seed, 1)) {
  epuck_.wheel_radius = arena_.config().agents.wheel_radius;
  epuck_.validate("lab_emulator.epuck");
  max_wheel_speed_ = steps_to_speed(kFirmwareMaxSteps, epuck_);
  arena_.reset(config_.seed);
  const int n = arena_.num_agents();
  const auto un = static_cast<std::size_t>(n);
  servers_.reserve(un);
  for (int i = 0; i < n; ++i) servers_.emplace_back(config_.tcp_base_port == 0 ? 0 : config_.tcp_base_port + i);
  wheels_.assign(un, common::WheelSpeeds{});
  commands_.assign(un, 0);
  min_clearance_.assign(un, std::numeric_limits<double>::infinity());
  actions_.assign(un * common::Arena::kActionDim, 0.0F);
  truth_.assign(un, BodyPose{});
  update_clearances();
}

double LabCore::time() const { return static_cast<double>(steps_) * dt_; }

int LabCore::tcp_port(int robot) const {
  MACT_CHECK(robot >= 0 && robot < num_robots()) << "robot " << robot;
  return servers_[static_cast<std::size_t>(robot)].port();
}

bool LabCore::command_wheels(std::int64_t robot, double left, double right) {
  if (robot < 0 || robot >= num_robots() || !std::isfinite(left) || !std::isfinite(right)) {
    ++counters_.commands_refused;
    return false;
  }
  const auto i = static_cast<std::size_t>(robot);
  wheels_[i] = {std::clamp(left, -max_wheel_speed_, max_wheel_speed_),
                std::clamp(right, -max_wheel_speed_, max_wheel_speed_)};
  ++commands_[i];
  return true;
}

bool LabCore::command_twist(std::int64_t robot, double v, double omega) {
  if (!std::isfinite(v) || !std::isfinite(omega)) {
    ++counters_.commands_refused;
    return false;
  }
  const common::WheelSpeeds w = common::twist_to_wheels({v, omega}, arena_.config().agents.axle_length);
  return command_wheels(robot, w.left, w.right);
}

void LabCore::step(std::int64_t stamp_ns) {
  const int n = num_robots();
  for (int i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    const EpuckLinkEvents events = servers_[ui].service();
    if (events.newest) {
      // The firmware clamps to its limit; EpuckConfig's default is that limit.
      const int limit = epuck_.max_steps_per_second;
      const int left = std::clamp<int>(events.newest->left_steps, -limit, limit);
      const int right = std::clamp<int>(events.newest->right_steps, -limit, limit);
      wheels_[ui] = {steps_to_speed(left, epuck_), steps_to_speed(right, epuck_)};
      commands_[ui] += static_cast<std::uint64_t>(events.packets);
    }
    if (events.bad_header) ++counters_.bad_headers;
    if (events.link_lost) {
      ++counters_.links_lost;
      if (config_.stop_on_link_loss) wheels_[ui] = common::WheelSpeeds{};
    }
  }
  // The arena takes actions (wheel speed / v_max, clamped to [-1, 1]).
  const double v_max = arena_.config().agents.v_max;
  for (std::size_t i = 0; i < wheels_.size(); ++i) {
    actions_[2 * i] = common::wheel_speed_to_action(wheels_[i].left, v_max);
    actions_[2 * i + 1] = common::wheel_speed_to_action(wheels_[i].right, v_max);
  }
  arena_.step(actions_.data());
  ++steps_;
  update_clearances();

  const double t = time();
  if (sampler_.capture_due(t)) {
    for (int i = 0; i < n; ++i) {
      const common::AgentKinematics& k = arena_.agent_kinematics(i);
      truth_[static_cast<std::size_t>(i)] = {i, k.x, k.y, k.heading};
    }
    sampler_.capture(t, stamp_ns, truth_);
  }
}

std::size_t LabCore::release_frames(std::vector<MocapFrame>& out) { return sampler_.release(time(), out); }

void LabCore::update_clearances() {
  const int n = num_robots();
  const double radius = arena_.config().agents.radius;
  for (int i = 0; i < n; ++i) {
    const common::AgentKinematics& a = arena_.agent_kinematics(i);
    double& clearance = min_clearance_[static_cast<std::size_t>(i)];
    for (int j = 0; j < n; ++j) {
      if (j == i) continue;
      const common::AgentKinematics& b = arena_.agent_kinematics(j);
      clearance = std::min(clearance, std::hypot(a.x - b.x, a.y - b.y) - 2.0 * radius);
    }
    for (const common::Obstacle& o : arena_.obstacles()) {
      clearance = std::min(clearance, std::hypot(a.x - o.x, a.y - o.y) - o.radius - radius);
    }
  }
}

common::WheelSpeeds LabCore::wheels(int robot) const {
  MACT_CHECK(robot >= 0 && robot < num_robots()) << "robot " << robot;
  return wheels_[static_cast<std::size_t>(robot)];
}

bool LabCore::connected(int robot) const {
  MACT_CHECK(robot >= 0 && robot < num_robots()) << "robot " << robot;
  return servers_[static_cast<std::size_t>(robot)].connected();
}

std::vector<RobotStatus> LabCore::status() const {
  const common::EpisodeMetrics metrics = arena_.metrics();
  std::vector<RobotStatus> rows(static_cast<std::size_t>(num_robots()));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const int id = static_cast<int>(i);
    const common::AgentKinematics& k = arena_.agent_kinematics(id);
    const common::AgentMetrics& m = metrics.agents[i];
    RobotStatus& r = rows[i];
    r.id = id;
    r.x = k.x;
    r.y = k.y;
    r.yaw = k.heading;
    r.left = wheels_[i].left;
    r.right = wheels_[i].right;
    r.arrived = m.arrived;
    r.arrival_time = m.arrived ? m.steps_to_arrival * dt_ : -1.0;
    r.steps_before_arrival = m.steps_before_arrival;
    r.danger_steps = m.danger_steps;
    r.collisions = m.collisions;
    r.min_clearance = min_clearance_[i];
    r.commands = commands_[i];
    r.connected = servers_[i].connected();
  }
  return rows;
}

std::string LabCore::robots_yaml() const {
  std::string text = "# written by mact_lab_emulator\nrobots:\n";
  for (int i = 0; i < num_robots(); ++i) {
    const common::Vec2 goal = arena_.goal(i);
    const common::Vec2 start = arena_.start(i);
    text += fmt::format("  - id: {}\n    body: {}\n    goal: [{}, {}]\n    start: [{}, {}]\n    tcp: \"127.0.0.1:{}\"\n",
                        i, config_.body_name(i), coordinate(goal.x), coordinate(goal.y), coordinate(start.x),
                        coordinate(start.y), tcp_port(i));
  }
  return text;
}

std::string LabCore::summary() const {
  const std::vector<RobotStatus> rows = status();
  int arrived = 0;
  long long danger = 0, before = 0, collisions = 0;
  std::uint64_t commands = 0;
  double clearance = std::numeric_limits<double>::infinity();
  for (const RobotStatus& r : rows) {
    arrived += r.arrived ? 1 : 0;
    danger += r.danger_steps;
    before += r.steps_before_arrival;
    collisions += r.collisions;
    commands += r.commands;
    clearance = std::min(clearance, r.min_clearance);
  }
  const double rate = before > 0 ? static_cast<double>(danger) / static_cast<double>(before) : 0.0;
  return fmt::format(
      "{} of {} robots arrived ({}), danger-state rate {:.4f} ({} of {} physics steps before arrival), "
      "{} collisions, min clearance {:.4f} m, {} commands ({} refused), {} bad TCP headers, {:.1f} s simulated",
      arrived, num_robots(), arrived == num_robots() ? "all arrived" : "NOT all arrived", rate, danger, before,
      collisions, clearance, commands, counters_.commands_refused, counters_.bad_headers, time());
}

}  // namespace mact::gateway
