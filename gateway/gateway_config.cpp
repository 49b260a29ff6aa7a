#include "gateway/gateway_config.h"

#include <arpa/inet.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "common/util/config_error.h"
#include "common/util/yaml_fields.h"

namespace mact::gateway {
namespace {

PolicySource parse_policy_source(const std::string& text, const std::string& field) {
  if (text == "file") return PolicySource::kFile;
  if (text == "promoted") return PolicySource::kPromoted;
  if (text == "live") return PolicySource::kLive;
  throw common::ConfigError(field + " = '" + text + "': must be file, promoted or live");
}

MocapInput parse_mocap_input(const std::string& text, const std::string& field) {
  if (text == "mact") return MocapInput::kMact;
  if (text == "ros2") return MocapInput::kRos2;
  throw common::ConfigError(field + " = '" + text + "': must be mact or ros2");
}

common::Vec2 read_point(common::FieldReader& reader, const std::string& key) {
  std::vector<double> xy;
  reader.read(key, xy);
  if (xy.size() != 2 || !std::isfinite(xy[0]) || !std::isfinite(xy[1])) {
    throw common::ConfigError(reader.context() + "." + key + ": must be [x, y] in metres");
  }
  return {xy[0], xy[1]};
}

std::vector<RobotConfig> read_robots(const YAML::Node& list, const std::string& context) {
  if (!list || !list.IsSequence()) throw common::ConfigError(context + ": must be a list of robots");
  std::vector<RobotConfig> robots;
  for (std::size_t i = 0; i < list.size(); ++i) {
    common::FieldReader r(list[i], context + "[" + std::to_string(i) + "]");
    RobotConfig robot;
    if (!r.has("id") || !r.has("goal")) throw common::ConfigError(r.context() + ": needs id and goal");
    r.read("id", robot.id);
    robot.body = "epuck_" + std::to_string(robot.id);
    r.read("body", robot.body);
    robot.goal = read_point(r, "goal");
    std::vector<double> start;  // written by the emulator, informational
    r.read("start", start);
    r.read("tcp", robot.tcp);
    r.finish();
    robots.push_back(robot);
  }
  return robots;
}

}  // namespace

const char* to_string(PolicySource source) {
  switch (source) {
    case PolicySource::kFile: return "file";
    case PolicySource::kPromoted: return "promoted";
    case PolicySource::kLive: return "live";
  }
  return "?";
}

void parse_tcp_address(const std::string& text, const std::string& field, std::string& host, int& port) {
  const auto colon = text.rfind(':');
  in_addr addr{};
  bool ok = colon != std::string::npos && colon > 0 && colon + 1 < text.size();
  if (ok) {
    host = text.substr(0, colon);
    ok = inet_pton(AF_INET, host.c_str(), &addr) == 1;
    const std::string digits = text.substr(colon + 1);
    ok = ok && digits.size() <= 5 && digits.find_first_not_of("0123456789") == std::string::npos;
    if (ok) {
      port = std::stoi(digits);
      ok = port >= 1 && port <= 65535;
    }
  }
  if (!ok) throw common::ConfigError(field + " = '" + text + "': must be a numeric IPv4 address and port, a.b.c.d:port");
}

void GatewayConfig::validate() const {
  scenario.validate();
  const std::string context = "gateway";
  if (robots.empty() || robots.size() > 64) {
    throw common::ConfigError(context + ".robots: " + std::to_string(robots.size()) + " robots, must be 1..64");
  }
  std::set<std::uint32_t> ids;
  std::set<std::string> bodies;
  const double h = scenario.arena.half_size;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const RobotConfig& r = robots[i];
    const std::string where = context + ".robots[" + std::to_string(i) + "]";
    if (!ids.insert(r.id).second) throw common::ConfigError(where + ".id = " + std::to_string(r.id) + ": used twice");
    if (r.body.empty()) throw common::ConfigError(where + ".body: empty");
    if (!bodies.insert(r.body).second) throw common::ConfigError(where + ".body = '" + r.body + "': used twice");
    if (std::abs(r.goal.x) >= h || std::abs(r.goal.y) >= h) {
      throw common::ConfigError(where + ".goal: outside the walls at +-" + std::to_string(h) + " m");
    }
    if (!r.tcp.empty()) {
      std::string host;
      int port = 0;
      parse_tcp_address(r.tcp, where + ".tcp", host, port);
    }
  }
  if (policy.source == PolicySource::kFile && policy.spec.empty()) {
    throw common::ConfigError(context + ".policy.spec: empty (source file needs NAME[=FILE])");
  }
  mocap.frame.validate(context + ".mocap.frame");
  mocap.estimator.validate(context + ".mocap.estimator");
  if (mocap.input == MocapInput::kRos2 && mocap.ros2_prefix.empty()) {
    throw common::ConfigError(context + ".mocap.ros2_prefix: empty");
  }
  outputs.epuck.validate(context + ".outputs.epuck");
  outputs.link.validate(context + ".outputs.link");
  safety.validate(context + ".safety");
  transitions.validate(context + ".transitions");
  if (!(control_period >= 0.0 && control_period <= 1.0)) {
    throw common::ConfigError(context + ".control_period = " + std::to_string(control_period) +
                              ": must be in [0, 1] s (0: the scenario's dt)");
  }
  common::require_in_range(context, "domain", domain, 0, 232);
  common::require_positive(context, "status_period", status_period);
}

GatewayConfig load_gateway_config(const std::string& path) {
  const YAML::Node root = common::load_yaml_file(path);
  common::FieldReader r(root, path);
  GatewayConfig config;
  r.read("scenario", config.scenario_path);
  config.scenario = common::load_scenario_config(config.scenario_path);
  r.read("baselines", config.baselines_path);
  std::string robots_file;
  r.read("robots_file", robots_file);
  if (r.has("robots")) config.robots = read_robots(r.raw("robots"), path + ":robots");
  r.raw("robots");
  if (!robots_file.empty()) {
    if (!config.robots.empty()) throw common::ConfigError(path + ": robots and robots_file both given");
    config.robots = load_robots_file(robots_file);
  }
  {
    common::FieldReader p = r.child("policy");
    std::string source = to_string(config.policy.source);
    p.read("source", source);
    config.policy.source = parse_policy_source(source, p.context() + ".source");
    p.read("spec", config.policy.spec);
    p.finish();
  }
  {
    common::FieldReader m = r.child("mocap");
    std::string input = "mact";
    m.read("input", input);
    config.mocap.input = parse_mocap_input(input, m.context() + ".input");
    m.read("ros2_prefix", config.mocap.ros2_prefix);
    if (m.has("frame")) {
      common::FieldReader f = m.child("frame");
      read_mocap_frame(f, config.mocap.frame);
    }
    m.child("frame");
    {
      common::FieldReader e = m.child("estimator");
      e.read("window", config.mocap.estimator.window);
      e.read("min_samples", config.mocap.estimator.min_samples);
      e.read("min_span", config.mocap.estimator.min_span);
      e.read("max_gap", config.mocap.estimator.max_gap);
      e.finish();
    }
    m.finish();
  }
  {
    common::FieldReader o = r.child("outputs");
    o.read("wheel_cmd", config.outputs.wheel_cmd);
    o.read("cmd_vel", config.outputs.cmd_vel);
    o.read("tcp", config.outputs.tcp);
    o.read("max_steps_per_second", config.outputs.epuck.max_steps_per_second);
    o.read("reconnect_interval", config.outputs.link.reconnect_interval);
    o.read("connect_timeout", config.outputs.link.connect_timeout);
    o.finish();
  }
  config.outputs.epuck.wheel_radius = config.scenario.agents.wheel_radius;
  config.safety.arrival_radius = config.scenario.episode.arrival_radius;
  config.safety.max_wheel_speed = config.scenario.agents.v_max;
  {
    common::FieldReader s = r.child("safety");
    s.read("stale_pose_timeout", config.safety.stale_pose_timeout);
    s.read("max_wheel_speed", config.safety.max_wheel_speed);
    s.read("max_wheel_acceleration", config.safety.max_wheel_acceleration);
    s.read("geofence_half_size", config.safety.geofence_half_size);
    s.read("arrival_radius", config.safety.arrival_radius);
    s.finish();
  }
  {
    common::FieldReader t = r.child("transitions");
    t.read("publish", config.transitions.publish);
    // Read wide, so a negative or too large id is named, not wrapped.
    std::int64_t actor_id = config.transitions.actor_id;
    t.read("actor_id", actor_id);
    common::require(actor_id >= 1 && actor_id <= 0xffffffffLL, t.context(), "actor_id",
                    static_cast<double>(actor_id), "in [1, 4294967295] (pick one no simulated actor uses)");
    config.transitions.actor_id = static_cast<std::uint32_t>(actor_id);
    t.read("chunk_length", config.transitions.chunk_length);
    t.finish();
    config.transitions.validate(t.context());
  }
  r.read("control_period", config.control_period);
  r.read("domain", config.domain);
  r.read("topic_prefix", config.topic_prefix);
  r.read("status_period", config.status_period);
  r.finish();
  if (!config.robots.empty()) config.scenario.agents.num_agents = static_cast<int>(config.robots.size());
  return config;
}

std::vector<RobotConfig> load_robots_file(const std::string& path) {
  const YAML::Node root = common::load_yaml_file(path);
  common::FieldReader r(root, path);
  if (!r.has("robots")) throw common::ConfigError(path + ": no robots list");
  std::vector<RobotConfig> robots = read_robots(r.raw("robots"), path + ":robots");
  r.finish();
  return robots;
}

}  // namespace mact::gateway
