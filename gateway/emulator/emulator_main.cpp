// mact_lab_emulator: simulated E-puck2 robots behind a real lab's interfaces
// (gateway/emulator/lab_emulator.h).
#include <CLI/CLI.hpp>

#include <csignal>
#include <iostream>

#include "common/dds/profiles.h"
#include "common/util/config_error.h"
#include "gateway/emulator/lab_emulator.h"

namespace {
mact::gateway::LabEmulator* g_emulator = nullptr;
void on_signal(int) {
  if (g_emulator) g_emulator->stop();
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"mact_lab_emulator: N simulated E-puck2 robots in the Box2D arena, presented as a lab presents\n"
               "real ones: motion-capture poses out (mact/mocap and/or ROS 2 PoseStamped on\n"
               "rt/<ros2_prefix>/<body>/pose), wheel commands in (one E-puck2 Wi-Fi TCP server per robot on\n"
               "127.0.0.1, mact/wheel_cmd, ROS 2 rt/<body>/cmd_vel). Robots drive at their last command, forever.\n"
               "Stops on SIGINT/SIGTERM (exit code 0)."};
  std::string config_path = "deploy/configs/lab_emulator.yaml";
  int robots = -1;
  std::uint64_t seed = 0;
  std::int64_t domain = -1;
  std::int64_t tcp_base_port = -1;
  std::string mocap_output;
  std::vector<std::string> hide;
  std::string robots_out;
  std::string metrics_out;
  double max_seconds = 0.0;
  bool stop_on_link_loss = false;
  app.add_option("-c,--config", config_path, "lab emulator YAML")->capture_default_str();
  app.add_option("--robots", robots, "override: robots N (e.g. 5 or 8; the scenario's N by default)");
  // Unsigned: evaluation seeds (common/rollout/evaluation.h) are above INT64_MAX.
  CLI::Option* seed_option =
      app.add_option("--seed", seed, "override: seed of the starts, goals and mocap noise (any uint64)");
  app.add_option("--domain", domain, "override: DDS domain id");
  app.add_option("--tcp-base-port", tcp_base_port, "override: robot i listens on 127.0.0.1:(P + i); 0: any free port");
  app.add_option("--mocap-output", mocap_output, "override: mact | ros2 | both");
  app.add_option("--hide", hide, "ID@SECONDS: robot ID's poses stop from SECONDS after start on (repeatable; "
                                 "added to the config's hide list)")
      ->allow_extra_args(false);
  app.add_option("--robots-out", robots_out, "override: write the robots file (YAML for the gateway) here");
  app.add_option("--metrics-out", metrics_out, "override: rewrite the per-robot metrics CSV here");
  app.add_flag("--stop-on-link-loss", stop_on_link_loss, "override: zero a robot's wheels when its TCP client goes");
  app.add_option("--max-seconds", max_seconds, "stop after this many simulated seconds (0: until SIGINT/SIGTERM)")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    mact::gateway::LabEmulatorConfig config = mact::gateway::load_lab_emulator_config(config_path);
    if (robots >= 0) {
      if (robots == 0) throw mact::common::ConfigError("--robots = 0: must be >= 1");
      config.robots = robots;
    }
    if (seed_option->count() > 0) config.seed = seed;
    if (domain >= 0) config.domain = static_cast<std::uint32_t>(domain);
    if (tcp_base_port >= 0) config.tcp_base_port = static_cast<int>(tcp_base_port);
    if (!mocap_output.empty()) config.mocap_output = mact::gateway::parse_mocap_output(mocap_output, "--mocap-output");
    for (const std::string& rule : hide) config.hide.push_back(mact::gateway::parse_hide_rule(rule, "--hide"));
    if (!robots_out.empty()) config.robots_out = robots_out;
    if (!metrics_out.empty()) config.metrics_out = metrics_out;
    if (stop_on_link_loss) config.stop_on_link_loss = true;
    config.max_seconds = max_seconds;
    config.validate();
    mact::common::dds::load_profiles(mact::common::dds::default_profiles_path());
    mact::gateway::LabEmulator emulator(config);
    g_emulator = &emulator;
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    emulator.run();
    g_emulator = nullptr;
  } catch (const mact::common::ConfigError& e) {
    std::cerr << "mact_lab_emulator: " << e.what() << std::endl;
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "mact_lab_emulator: error: " << e.what() << std::endl;
    return 1;
  }
  return 0;
}
