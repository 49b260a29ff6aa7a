// cyclone_count: a Cyclone DDS reader of one MACT topic, built from the C that
// Cyclone's idlc generates from idl/episode.idl and idl/stats.idl. Counts the
// valid samples that arrive and exits 0 when --count of them arrived within
// --timeout seconds, else 1 (2 on a usage or DDS error). SIGINT/SIGTERM end it
// early (exit 1 unless the count was reached). On stdout it prints the line
// "matched" once its reader has matched a writer (write after that: a
// volatile reader gets nothing written before it matched, and Fast DDS often
// matches the reader a second before Cyclone matches the writer), and at the
// end one line
//
//   received=N id_sum=S last_stamp_ns=T matched_writers=M discovered_writers=D
//
// id_sum sums episode_id (episode), updates (learner_stats) or env_steps
// (actor_stats); last_stamp_ns is stamp_ns of the newest sample; M is the
// number of writers the reader matched; D the number of writers on the same
// topic name that discovery reported, whatever their type (D > 0 with M = 0:
// the names differ, e.g. a type name).
//
//   cyclone_count --topic mact/episodes --type episode --domain 0 --count 10 --timeout 20
//   cyclone_count --topic rt/mact/learner_stats --type learner_stats --ros2 ...
//
// --ros2 reads the ROS 2 type name (mact::msg::dds_::<Type>_). The Cyclone
// configuration is --config (default: $CYCLONEDDS_URI, else
// deploy/profiles/cyclone_loopback.xml of this source tree): loopback only.

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <dds/dds.h>

#include "cyclone/episode.h"
#include "cyclone/stats.h"

namespace {

std::atomic<bool> stop_requested{false};

void on_signal(int /*signal*/) { stop_requested.store(true); }

// What the tool needs to know of each readable type.
struct TypeEntry {
  const char* name;  // --type value
  const dds_topic_descriptor_t* descriptor;
  const char* ros2_type_name;
  bool reliable;  // the writers' reliability (DESIGN.md, "DDS contract")
  std::uint64_t (*id)(const void* sample);
  std::int64_t (*stamp_ns)(const void* sample);
};

const TypeEntry kTypes[] = {
    {"episode", &mact_msg_Episode_desc, "mact::msg::dds_::Episode_", true,
     [](const void* s) { return static_cast<const mact_msg_Episode*>(s)->episode_id; },
     [](const void* s) { return static_cast<const mact_msg_Episode*>(s)->stamp_ns; }},
    {"learner_stats", &mact_msg_LearnerStats_desc, "mact::msg::dds_::LearnerStats_", false,
     [](const void* s) { return static_cast<const mact_msg_LearnerStats*>(s)->updates; },
     [](const void* s) { return static_cast<const mact_msg_LearnerStats*>(s)->stamp_ns; }},
    {"actor_stats", &mact_msg_ActorStats_desc, "mact::msg::dds_::ActorStats_", false,
     [](const void* s) { return static_cast<const mact_msg_ActorStats*>(s)->env_steps; },
     [](const void* s) { return static_cast<const mact_msg_ActorStats*>(s)->stamp_ns; }},
};

// Fast DDS and Cyclone map domains to ports 7400 + 250 * domain: above 232
// the ports overflow 16 bits.
constexpr std::uint32_t kMaxDomainId = 232;
constexpr std::size_t kBatch = 64;

struct Options {
  std::string topic;
  std::string type;
  std::uint32_t domain = 0;
  std::uint64_t count = 1;
  double timeout_seconds = 10.0;
  bool ros2 = false;
  std::string config;
};

// Owns a Cyclone entity handle (a negative handle is an error code).
class Entity {
 public:
  explicit Entity(dds_entity_t handle) : handle_(handle) {}
  ~Entity() {
    if (handle_ > 0) {
      dds_delete(handle_);
    }
  }
  Entity(const Entity&) = delete;
  Entity& operator=(const Entity&) = delete;
  dds_entity_t get() const { return handle_; }
  bool ok() const { return handle_ > 0; }

 private:
  dds_entity_t handle_;
};

std::string default_config() {
  const char* from_env = std::getenv("CYCLONEDDS_URI");
  if (from_env != nullptr && from_env[0] != '\0') {
    return from_env;
  }
  return std::string("file://") + MACT_SOURCE_DIR + "/deploy/profiles/cyclone_loopback.xml";
}

int fail(const std::string& what, dds_return_t code) {
  std::fprintf(stderr, "cyclone_count: %s failed: %s\n", what.c_str(), dds_strretcode(code));
  return 2;
}

int run(const Options& options, const TypeEntry& entry) {
  // The domain must exist (with our config) before the participant is made.
  Entity domain(dds_create_domain(options.domain, options.config.c_str()));
  if (!domain.ok()) {
    return fail("dds_create_domain(" + std::to_string(options.domain) + ", '" + options.config +
                    "')",
                domain.get());
  }
  Entity participant(dds_create_participant(options.domain, nullptr, nullptr));
  if (!participant.ok()) {
    return fail("dds_create_participant", participant.get());
  }

  dds_topic_descriptor_t descriptor = *entry.descriptor;
  if (options.ros2) {
    descriptor.m_typename = entry.ros2_type_name;
  }
  const dds_entity_t topic =
      dds_create_topic(participant.get(), &descriptor, options.topic.c_str(), nullptr, nullptr);
  if (topic < 0) {
    return fail("dds_create_topic('" + options.topic + "')", topic);
  }

  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, entry.reliable ? DDS_RELIABILITY_RELIABLE : DDS_RELIABILITY_BEST_EFFORT,
                       DDS_SECS(1));
  dds_qset_durability(qos, DDS_DURABILITY_VOLATILE);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 1024);
  const dds_entity_t reader = dds_create_reader(participant.get(), topic, qos, nullptr);
  dds_delete_qos(qos);
  if (reader < 0) {
    return fail("dds_create_reader('" + options.topic + "')", reader);
  }
  const dds_entity_t publications =
      dds_create_reader(participant.get(), DDS_BUILTIN_TOPIC_DCPSPUBLICATION, nullptr, nullptr);
  if (publications < 0) {
    return fail("dds_create_reader(DCPSPublication)", publications);
  }

  const dds_entity_t waitset = dds_create_waitset(participant.get());
  const dds_entity_t condition = dds_create_readcondition(reader, DDS_ANY_STATE);
  if (waitset < 0 || condition < 0 || dds_waitset_attach(waitset, condition, 0) < 0) {
    return fail("waitset", waitset < 0 ? waitset : condition);
  }

  std::uint64_t received = 0;
  std::uint64_t id_sum = 0;
  std::int64_t last_stamp_ns = 0;
  std::set<dds_instance_handle_t> writers_on_topic;  // one instance per writer
  const auto take_publications = [&] {
    void* samples[kBatch] = {};
    dds_sample_info_t infos[kBatch];
    const dds_return_t n = dds_take(publications, samples, infos, kBatch, kBatch);
    for (dds_return_t i = 0; i < n; ++i) {
      const auto* endpoint = static_cast<const dds_builtintopic_endpoint_t*>(samples[i]);
      if (infos[i].valid_data && endpoint->topic_name != nullptr &&
          options.topic == endpoint->topic_name) {
        writers_on_topic.insert(infos[i].instance_handle);
      }
    }
    if (n > 0) {
      dds_return_loan(publications, samples, n);
    }
  };

  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(options.timeout_seconds));
  bool reported_match = false;
  while (received < options.count && !stop_requested.load() &&
         std::chrono::steady_clock::now() < deadline) {
    // Short waits so that a signal, the deadline or a match is seen promptly.
    dds_waitset_wait(waitset, nullptr, 0, DDS_MSECS(20));
    take_publications();
    if (!reported_match) {
      dds_subscription_matched_status_t status{};
      if (dds_get_subscription_matched_status(reader, &status) == DDS_RETCODE_OK &&
          status.current_count > 0) {
        std::printf("matched\n");
        std::fflush(stdout);
        reported_match = true;
      }
    }
    while (true) {
      void* samples[kBatch] = {};
      dds_sample_info_t infos[kBatch];
      const dds_return_t n = dds_take(reader, samples, infos, kBatch, kBatch);
      if (n < 0) {
        return fail("dds_take", n);
      }
      if (n == 0) {
        break;
      }
      for (dds_return_t i = 0; i < n; ++i) {
        if (infos[i].valid_data) {
          ++received;
          id_sum += entry.id(samples[i]);
          last_stamp_ns = entry.stamp_ns(samples[i]);
        }
      }
      dds_return_loan(reader, samples, n);
    }
  }
  take_publications();

  dds_subscription_matched_status_t matched{};
  dds_get_subscription_matched_status(reader, &matched);
  std::printf("received=%llu id_sum=%llu last_stamp_ns=%lld matched_writers=%u "
              "discovered_writers=%zu\n",
              static_cast<unsigned long long>(received), static_cast<unsigned long long>(id_sum),
              static_cast<long long>(last_stamp_ns), matched.current_count,
              writers_on_topic.size());
  std::fflush(stdout);
  // Deleting the participant deletes its topic, readers and waitset.
  return received >= options.count ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  options.config = default_config();
  CLI::App app{"Counts samples of a MACT topic read with Cyclone DDS (exit 0: --count arrived)"};
  std::vector<std::string> type_names;
  for (const auto& entry : kTypes) {
    type_names.emplace_back(entry.name);
  }
  app.add_option("--topic", options.topic, "DDS topic name, e.g. mact/episodes")->required();
  app.add_option("--type", options.type, "sample type")
      ->required()
      ->check(CLI::IsMember(type_names));
  app.add_option("--domain", options.domain, "DDS domain id")
      ->check(CLI::Range(0u, kMaxDomainId));
  app.add_option("--count", options.count, "samples to wait for")->check(CLI::PositiveNumber);
  app.add_option("--timeout", options.timeout_seconds, "seconds to wait at most")
      ->check(CLI::Range(0.001, 86400.0));
  app.add_flag("--ros2", options.ros2, "use the ROS 2 type name mact::msg::dds_::<Type>_");
  app.add_option("--config", options.config,
                 "Cyclone configuration (XML or file:// URI); default $CYCLONEDDS_URI, else "
                 "deploy/profiles/cyclone_loopback.xml");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    const int code = app.exit(error);
    return code == 0 ? 0 : 2;
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  for (const auto& entry : kTypes) {
    if (options.type == entry.name) {
      return run(options, entry);
    }
  }
  return 2;
}
