// mact_watchdog: a guard beside the gateway for robots that keep their last
// wheel speed when commands stop (the E-puck2 firmware has no command
// watchdog). It watches mact/wheel_cmd; when a robot that was commanded gets
// no command for --timeout seconds (the gateway was killed, hung, or lost
// its DDS link), it connects to that robot's E-puck2 Wi-Fi port itself and
// sends zero speeds, then lets go of the connection (an E-puck2 serves one
// client) and re-arms when commands come back.
// Run it as its own process (ideally on the robots' network host), never
// inside the gateway.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <iostream>
#include <map>
#include <memory>

#include "common/dds/endpoint.h"
#include "common/dds/participant.h"
#include "common/dds/profiles.h"
#include "common/dds/topics.h"
#include "common/util/config_error.h"
#include "gateway/epuck_link.h"
#include "gateway/epuck_protocol.h"
#include "gateway/gateway_config.h"
#include "idl/wheel_cmdPubSubTypes.h"

namespace {
std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop.store(true); }
}  // namespace

int main(int argc, char** argv) {
  namespace dds = mact::common::dds;
  namespace gw = mact::gateway;
  CLI::App app{"mact_watchdog: stops E-puck2 robots whose commands on mact/wheel_cmd stop (a killed or hung\n"
               "gateway): after --timeout s without a command it connects to the robot's Wi-Fi port and sends\n"
               "zero speeds until commands return. Robots without a tcp address are only reported."};
  std::string robots_file;
  double timeout = 0.3;
  std::uint32_t domain = 0;
  std::string prefix = std::string(dds::kDefaultTopicPrefix);
  app.add_option("--robots", robots_file, "robots list (gateway.yaml's robots, or a robots file)")->required();
  app.add_option("--timeout", timeout, "seconds without a command before a robot is stopped")->capture_default_str();
  app.add_option("--domain", domain, "DDS domain id")->capture_default_str();
  app.add_option("--topic-prefix", prefix, "topic prefix")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    if (!(timeout > 0.0 && timeout <= 10.0)) throw mact::common::ConfigError("--timeout: must be in (0, 10] s");
    std::vector<gw::RobotConfig> robots = gw::load_robots_file(robots_file);
    dds::load_profiles(dds::default_profiles_path());
    dds::Participant participant(domain);
    dds::Reader<mact::msg::WheelCmdPubSubType> reader(participant, dds::topic_name(prefix, dds::kWheelCmdTopic),
                                                      dds::kWheelCmdQos.reader);
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    using Clock = std::chrono::steady_clock;
    const auto origin = Clock::now();
    auto now_s = [&] { return std::chrono::duration<double>(Clock::now() - origin).count(); };
    struct Watch {
      gw::RobotConfig robot;
      double last_command = -1.0;  // < 0: never commanded
      std::unique_ptr<gw::EpuckLink> link;  // set while the watchdog holds the robot
    };
    std::map<std::uint32_t, Watch> watches;
    for (const gw::RobotConfig& r : robots) watches[r.id].robot = r;
    spdlog::info("mact_watchdog: watching {} robots on {} (timeout {:.0f} ms), domain {}", watches.size(),
                 dds::topic_name(prefix, dds::kWheelCmdTopic), timeout * 1e3, domain);
    const gw::EpuckPacket zero = gw::encode(gw::EpuckCommand{});
    mact::msg::WheelCmd cmd;
    std::uint64_t interventions = 0;
    while (!g_stop.load()) {
      reader.wait_for_data(std::chrono::milliseconds(20));
      const double t = now_s();
      while (reader.take(cmd)) {
        auto it = watches.find(cmd.robot_id());
        if (it == watches.end()) continue;
        Watch& w = it->second;
        w.last_command = t;
        if (w.link) {
          w.link.reset();  // commands are back: hand the robot back to the gateway
          spdlog::info("mact_watchdog: robot {}: commands are back", w.robot.id);
        }
      }
      for (auto& [id, w] : watches) {
        if (w.last_command < 0.0 || t - w.last_command <= timeout) continue;
        if (!w.link) {
          ++interventions;
          spdlog::warn("mact_watchdog: robot {}: no command for {:.0f} ms: stopping it{}", id,
                       (t - w.last_command) * 1e3, w.robot.tcp.empty() ? " (no tcp address: CANNOT)" : "");
          if (w.robot.tcp.empty()) {
            w.last_command = -1.0;  // report once
            continue;
          }
          std::string host;
          int port = 0;
          gw::parse_tcp_address(w.robot.tcp, "robot " + std::to_string(id) + " tcp", host, port);
          w.link = std::make_unique<gw::EpuckLink>(host, port);
        }
        w.link->send(zero, t);  // non-blocking; repeated every loop until delivered
        if (w.link->packets_sent() >= 3) {
          // Stopped: let go of the connection (an E-puck2 serves one client,
          // and a restarted gateway needs it) and re-arm on the next command.
          spdlog::info("mact_watchdog: robot {}: zero speeds delivered to {}", id, w.link->endpoint());
          w.link.reset();
          w.last_command = -1.0;
        }
      }
    }
    spdlog::info("mact_watchdog: done: {} interventions", interventions);
  } catch (const mact::common::ConfigError& e) {
    std::cerr << "mact_watchdog: " << e.what() << std::endl;
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "mact_watchdog: error: " << e.what() << std::endl;
    return 1;
  }
  return 0;
}
