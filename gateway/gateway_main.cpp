// mact_gateway: drives real (or emulated) E-puck2 robots with a policy from
// mocap poses (gateway/gateway_service.h; the lab guide is docs/LAB.md).
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <csignal>
#include <iostream>

#include "common/dds/dds_error.h"
#include "common/dds/profiles.h"
#include "common/util/config_error.h"
#include "gateway/gateway_service.h"

namespace {
mact::gateway::GatewayService* g_service = nullptr;
void on_signal(int) {
  if (g_service) g_service->stop();
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"mact_gateway: mocap poses -> the simulator's observation builder -> a policy -> wheel commands\n"
               "for E-puck2 robots (mact/wheel_cmd, ROS 2 cmd_vel, E-puck2 Wi-Fi), behind a safety layer\n"
               "(stale-pose timeout, e-stop, geofence, clamps). Stops every robot on SIGINT/SIGTERM."};
  std::string config_path = "deploy/configs/gateway.yaml";
  std::string robots_file;
  std::string policy;
  std::string source;
  std::int64_t domain = -1;
  app.add_option("-c,--config", config_path, "gateway YAML")->capture_default_str();
  app.add_option("--robots", robots_file, "override: robots list file (e.g. the lab emulator's robots_out)");
  app.add_option("--policy", policy, "override: policy.spec, NAME[=FILE] (apf, orca, go_to_goal, mact=policy.bin)");
  app.add_option("--policy-source", source, "override: policy.source (file, promoted, live)")
      ->check(CLI::IsMember({"file", "promoted", "live"}));
  app.add_option("--domain", domain, "override: DDS domain id");
  CLI11_PARSE(app, argc, argv);
  try {
    mact::gateway::GatewayConfig config = mact::gateway::load_gateway_config(config_path);
    if (!robots_file.empty()) {
      config.robots = mact::gateway::load_robots_file(robots_file);
      config.scenario.agents.num_agents = static_cast<int>(config.robots.size());
    }
    if (!policy.empty()) config.policy.spec = policy;
    if (source == "file") config.policy.source = mact::gateway::PolicySource::kFile;
    if (source == "promoted") config.policy.source = mact::gateway::PolicySource::kPromoted;
    if (source == "live") config.policy.source = mact::gateway::PolicySource::kLive;
    if (domain >= 0) config.domain = static_cast<std::uint32_t>(domain);
    config.validate();
    mact::common::dds::load_profiles(mact::common::dds::default_profiles_path());
    mact::gateway::GatewayService service(config);
    g_service = &service;
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    service.run();
    g_service = nullptr;
  } catch (const mact::common::ConfigError& e) {
    std::cerr << "mact_gateway: " << e.what() << std::endl;
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "mact_gateway: error: " << e.what() << std::endl;
    return 1;
  }
  return 0;
}
