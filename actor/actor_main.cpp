// mact_actor: one actor process of the MACT service (actor/actor_service.h).
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <csignal>
#include <iostream>

#include "actor/actor_service.h"
#include "common/dds/dds_error.h"
#include "common/dds/profiles.h"
#include "common/util/config_error.h"

namespace {
mact::actor::ActorService* g_service = nullptr;
void on_signal(int) {
  if (g_service) g_service->stop();
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"mact_actor: steps training arenas with the newest policy from mact/policy and publishes\n"
               "transition chunks (mact/transitions), episodes and stats. Reads the actor's keys of a\n"
               "training config (the same file the learner reads)."};
  std::string config_path = "deploy/configs/reference_10.yaml";
  std::uint32_t actor_id = 1;
  std::int64_t incarnation = -1;
  std::int64_t domain = -1;
  std::int64_t max_env_steps = 0;
  std::int64_t num_arenas = -1;
  std::int64_t chunk_length = -1;
  std::int64_t seed = -1;
  bool ros2_names = false;
  bool synthetic = false;
  app.add_option("-c,--config", config_path, "training YAML, one stage (a staged file such as train_10.yaml runs through mact_launch or mact_train)")->capture_default_str();
  app.add_option("--actor-id", actor_id, "this actor's id, unique on the domain (>= 1)")->capture_default_str();
  app.add_option("--incarnation", incarnation, "override: incarnation (default: from the clock, grows on restart)");
  app.add_option("--domain", domain, "override: DDS domain id (service.domain)");
  app.add_option("-s,--seed", seed, "override: run seed (seed, >= 0); each actor derives its own from it and its id");
  app.add_option("--arenas", num_arenas, "override: arenas (num_arenas)");
  app.add_option("--chunk-length", chunk_length, "override: steps per chunk (service.chunk_length)");
  app.add_flag("--synthetic", synthetic, "benchmark: resend pre-built chunks instead of stepping the arenas");
  app.add_flag("--ros2-names", ros2_names, "override: also publish episodes and stats under ROS 2 names");
  app.add_option("--max-env-steps", max_env_steps, "stop after this many env steps (0: until SIGINT/SIGTERM)")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    mact::actor::ActorServiceConfig config = mact::actor::load_actor_config(config_path);
    if (actor_id == 0) throw mact::common::ConfigError("--actor-id = 0: must be >= 1");
    config.rollout.actor_id = actor_id;
    config.rollout.incarnation = incarnation >= 0 ? static_cast<std::uint32_t>(incarnation)
                                                  : mact::actor::clock_incarnation();
    if (domain >= 0) config.service.domain = static_cast<std::uint32_t>(domain);
    if (seed >= 0) config.base_seed = static_cast<std::uint64_t>(seed);
    if (num_arenas > 0) config.rollout.num_arenas = static_cast<int>(num_arenas);
    if (chunk_length > 0) config.rollout.chunk_length = static_cast<int>(chunk_length);
    config.max_env_steps = max_env_steps;
    if (ros2_names) config.service.ros2_names = true;
    config.synthetic = synthetic;
    config.validate();
    mact::common::dds::load_profiles(mact::common::dds::default_profiles_path());
    mact::actor::ActorService service(config);
    g_service = &service;
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    service.run();
    g_service = nullptr;
  } catch (const mact::common::ConfigError& e) {
    std::cerr << "mact_actor: " << e.what() << std::endl;
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "mact_actor: error: " << e.what() << std::endl;
    return 1;
  }
  return 0;
}
