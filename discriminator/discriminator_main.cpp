// mact_discriminator: the discriminator process of the MACT service
// (discriminator/discriminator_service.h).
#include <CLI/CLI.hpp>

#include <csignal>
#include <iostream>

#include "common/dds/profiles.h"
#include "common/util/config_error.h"
#include "discriminator/discriminator_service.h"

namespace {
mact::discriminator::DiscriminatorService* g_service = nullptr;
void on_signal(int) {
  if (g_service) g_service->stop();
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"mact_discriminator: trains the energy model on mact/transitions, solves for beta\n"
               "(max beta s.t. E[energy] <= M) and publishes it on mact/beta. Reads the discriminator's\n"
               "keys of a training config (the same file the learner reads)."};
  std::string config_path = "deploy/configs/reference_10.yaml";
  std::int64_t domain = -1;
  std::int64_t seed = -1;
  double max_seconds = 0.0;
  app.add_option("-c,--config", config_path, "training YAML, one stage (a staged file such as train_10.yaml runs through mact_launch or mact_train)")->capture_default_str();
  app.add_option("--domain", domain, "override: DDS domain id (service.domain)");
  app.add_option("-s,--seed", seed, "override: run seed (seed, >= 0)");
  app.add_option("--max-seconds", max_seconds, "stop after this long (0: until SIGINT/SIGTERM)")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    mact::discriminator::DiscriminatorServiceConfig config =
        mact::discriminator::load_discriminator_config(config_path);
    if (domain >= 0) config.service.domain = static_cast<std::uint32_t>(domain);
    if (seed >= 0) config.seed = static_cast<std::uint64_t>(seed);
    config.max_seconds = max_seconds;
    config.validate();
    mact::common::dds::load_profiles(mact::common::dds::default_profiles_path());
    mact::discriminator::DiscriminatorService service(config);
    g_service = &service;
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    service.run();
    g_service = nullptr;
  } catch (const mact::common::ConfigError& e) {
    std::cerr << "mact_discriminator: " << e.what() << std::endl;
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "mact_discriminator: error: " << e.what() << std::endl;
    return 1;
  }
  return 0;
}
