// mact_promote: promotes a policy for the robots on mact/promoted_policy, on
// purpose: a policy file, or the training policy live on mact/policy now.
// Gateways with policy.source = promoted swap to it between two control
// steps (one whose observation spec differs from their lab's is refused and
// the running one stays). Exit codes: 0 acknowledged by at least one
// gateway, 3 none within --wait, 2 bad arguments or file, 1 DDS error.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <iostream>

#include "common/dds/endpoint.h"
#include "common/dds/messages.h"
#include "common/dds/participant.h"
#include "common/dds/profiles.h"
#include "common/dds/topics.h"
#include "common/nn/gaussian_policy.h"
#include "common/sim/observation.h"
#include "common/sim/scenario_config.h"
#include "common/util/config_error.h"
#include "gateway/deliver.h"
#include "idl/policyPubSubTypes.h"

namespace {
std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop.store(true); }
}  // namespace

int main(int argc, char** argv) {
  namespace dds = mact::common::dds;
  CLI::App app{"mact_promote: promotes a policy for the robots on mact/promoted_policy: a policy file (checked\n"
               "against the lab's scenario first) or the training policy live on mact/policy now. Gateways with\n"
               "policy.source = promoted swap to it between two control steps. With --hold it stays published\n"
               "for gateways that start later, until Ctrl-C."};
  std::string file;
  bool live = false;
  std::string scenario_path = "deploy/configs/scenario_10.yaml";
  std::uint64_t version = 0;
  std::uint64_t min_version = 1;
  bool hold = false;
  double wait = 5.0;
  std::uint32_t domain = 0;
  std::string prefix = std::string(dds::kDefaultTopicPrefix);
  auto* file_opt = app.add_option("--file", file, "a policy file (policy.bin from mact_train / mact_learner)");
  app.add_flag("--live", live, "promote the newest policy on mact/policy")->excludes(file_opt);
  app.add_option("--scenario", scenario_path, "the lab's scenario (the file's observation spec must match)")
      ->capture_default_str();
  app.add_option("--version", version, "version to give a promoted file (default: seconds since the Unix epoch)");
  app.add_option("--min-version", min_version, "--live: wait for at least this training version")
      ->capture_default_str();
  app.add_flag("--hold", hold, "keep publishing until Ctrl-C (for gateways that start later)");
  app.add_option("--wait", wait, "seconds to wait for a policy (--live) and for gateways to acknowledge")
      ->capture_default_str();
  app.add_option("--domain", domain, "DDS domain id")->capture_default_str();
  app.add_option("--topic-prefix", prefix, "topic prefix")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  if (file.empty() == !live) {
    std::cerr << "mact_promote: give --file FILE or --live" << std::endl;
    return 2;
  }
  try {
    const auto timeout = std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::duration<double>(wait));
    mact::msg::Policy msg;
    std::optional<mact::common::GaussianPolicy> network;
    if (!file.empty()) {
      const mact::common::ScenarioConfig scenario = mact::common::load_scenario_config(scenario_path);
      network = mact::common::GaussianPolicy::load(file, mact::common::make_observation_spec(scenario).hash());
      if (version == 0) version = static_cast<std::uint64_t>(dds::now_ns() / 1000000000);
    }
    dds::load_profiles(dds::default_profiles_path());
    dds::Participant participant(domain);
    if (network) {
      dds::to_msg(*network, version, 0, msg);
    } else {
      dds::Reader<mact::msg::PolicyPubSubType> reader(participant, dds::topic_name(prefix, dds::kPolicyTopic),
                                                      dds::kPolicyQos.reader);
      const auto deadline = std::chrono::steady_clock::now() + timeout;
      bool got = false;
      while (!g_stop.load() && std::chrono::steady_clock::now() < deadline) {
        if (reader.wait_for_data(std::chrono::milliseconds(100))) {
          while (reader.take(msg)) got = msg.version() >= min_version;
          if (got) break;
        }
      }
      if (!got) {
        spdlog::error("mact_promote: no policy of version >= {} on {} within {} s", min_version,
                      dds::topic_name(prefix, dds::kPolicyTopic), wait);
        return 3;
      }
    }
    dds::Writer<mact::msg::PolicyPubSubType> writer(participant, dds::topic_name(prefix, dds::kPromotedPolicyTopic),
                                                    dds::kPolicyQos.writer);
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    const mact::gateway::Delivery d = mact::gateway::deliver(writer, msg, timeout);
    if (!d.ok()) {
      spdlog::error("mact_promote: version {} ({}) acknowledged by no gateway on domain {} within {} s", msg.version(),
                    live ? "live" : file, domain, wait);
    } else {
      spdlog::info("mact_promote: version {} ({}, obs-spec hash {}) acknowledged by {} gateway(s) on domain {}",
                   msg.version(), live ? "live" : file, msg.obs_spec_hash(), d.readers, domain);
    }
    if (hold) mact::gateway::hold_until(g_stop);
    return d.ok() ? 0 : 3;
  } catch (const mact::common::ConfigError& e) {
    std::cerr << "mact_promote: " << e.what() << std::endl;
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "mact_promote: error: " << e.what() << std::endl;
    return 1;
  }
}
