// mact_estop: sets or releases one source's emergency stop on mact/estop.
// Every gateway on the domain stops all its robots while any source's stop
// is set; only the same source releases its own stop (the topic is keyed by
// source). Exit codes: 0 acknowledged by at least one gateway, 3 none
// acknowledged within --wait, 2 bad arguments, 1 DDS error.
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
#include "common/util/config_error.h"
#include "gateway/deliver.h"
#include "idl/estopPubSubTypes.h"

namespace {
std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop.store(true); }
}  // namespace

int main(int argc, char** argv) {
  namespace dds = mact::common::dds;
  CLI::App app{"mact_estop: sets (--stop) or releases (--release) one source's emergency stop on mact/estop.\n"
               "While any source's stop is set every gateway holds all its robots at zero speed; a stop is\n"
               "released only by the source that set it. With --hold the stop stays published for gateways\n"
               "that start later, until Ctrl-C (which does not release it)."};
  std::string source;
  std::string reason = "operator";
  bool stop = false;
  bool release = false;
  bool hold = false;
  double wait = 3.0;
  std::uint32_t domain = 0;
  std::string prefix = std::string(dds::kDefaultTopicPrefix);
  app.add_option("--source", source, "who stops (a name of your own: operator, host, process)")->required();
  auto* stop_flag = app.add_flag("--stop", stop, "set this source's stop");
  app.add_flag("--release", release, "release this source's stop")->excludes(stop_flag);
  app.add_option("--reason", reason, "why (logged by every gateway)")->capture_default_str();
  app.add_flag("--hold", hold, "keep publishing until Ctrl-C (for gateways that start later)");
  app.add_option("--wait", wait, "seconds to wait for gateways to acknowledge")->capture_default_str();
  app.add_option("--domain", domain, "DDS domain id")->capture_default_str();
  app.add_option("--topic-prefix", prefix, "topic prefix")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  if (stop == release) {
    std::cerr << "mact_estop: give --stop or --release" << std::endl;
    return 2;
  }
  try {
    dds::load_profiles(dds::default_profiles_path());
    dds::Participant participant(domain);
    dds::Writer<mact::msg::EStopPubSubType> writer(participant, dds::topic_name(prefix, dds::kEStopTopic),
                                                   dds::kEStopQos.writer);
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    const auto timeout = std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::duration<double>(wait));
    mact::msg::EStop msg;
    msg.source(source);
    msg.active(stop);
    msg.reason(reason);
    const mact::gateway::Delivery d = mact::gateway::deliver(writer, msg, timeout);
    if (!d.ok()) {
      spdlog::error("mact_estop: {} by '{}' acknowledged by {} of {} readers on domain {} within {} s",
                    stop ? "stop" : "release", source, d.acknowledged ? d.readers : 0, d.readers, domain, wait);
    } else {
      spdlog::info("mact_estop: {} by '{}' acknowledged by {} reader(s) on domain {}", stop ? "stop" : "release",
                   source, d.readers, domain);
    }
    if (hold) mact::gateway::hold_until(g_stop);
    return d.ok() ? 0 : 3;
  } catch (const mact::common::ConfigError& e) {
    std::cerr << "mact_estop: " << e.what() << std::endl;
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "mact_estop: error: " << e.what() << std::endl;
    return 1;
  }
}
