// Fast DDS -> Cyclone DDS: a Fast DDS writer (common/dds over
// deploy/profiles/default.xml) publishes episodes and learner stats; Cyclone
// readers (cyclone_count child processes, deploy/profiles/cyclone_loopback.xml)
// count them, under the plain names (mact/..., mact::msg::<Type>) and the
// ROS 2 names (rt/mact/..., mact::msg::dds_::<Type>_). Domain 58 is this
// test's own.

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <fastdds/dds/topic/Topic.hpp>
#include <gtest/gtest.h>

#include "common/dds/endpoint.h"
#include "common/dds/participant.h"
#include "common/dds/profiles.h"
#include "common/dds/topics.h"
#include "idl/episodePubSubTypes.h"
#include "idl/statsPubSubTypes.h"
#include "tests/interop/cyclone_count_process.h"

namespace mact::common::dds {
namespace {

using namespace std::chrono_literals;
using interop_test::CountResult;
using interop_test::CycloneCount;

constexpr std::uint32_t kDomain = 58;
constexpr std::uint64_t kSamples = 40;
constexpr std::int64_t kStampBase = 1'700'000'000'000'000'000LL;
constexpr auto kMatchTimeout = 30s;
constexpr auto kExitTimeout = 30s;

// The topic name and type name override (empty: the generated name) of one
// naming scheme.
struct Naming {
  const char* label;
  std::string topic;
  std::string type_name;
  bool ros2;
};

template <typename PubSubType>
std::vector<Naming> both_namings(std::string_view base_name) {
  return {{"plain", topic_name(base_name), "", false},
          {"ros2", ros2_topic_name(base_name), ros2_type_name(type_name_of<PubSubType>()), true}};
}

std::vector<std::string> count_args(const Naming& naming, const char* type, std::uint64_t count,
                                    int timeout_seconds) {
  std::vector<std::string> args{"--topic",  naming.topic,           "--type",
                                type,       "--domain",             std::to_string(kDomain),
                                "--count",  std::to_string(count),  "--timeout",
                                std::to_string(timeout_seconds)};
  if (naming.ros2) {
    args.emplace_back("--ros2");
  }
  return args;
}

// Waits until every Fast DDS writer matched its Cyclone reader AND every
// Cyclone reader matched its writer: the two sides match independently, and
// samples sent before the reader's side matched are lost to it (volatile).
template <typename WriterPtr>
void wait_for_both_sides(const std::vector<Naming>& namings, const std::vector<WriterPtr>& writers,
                         const std::vector<std::unique_ptr<CycloneCount>>& counters) {
  for (std::size_t i = 0; i < writers.size(); ++i) {
    ASSERT_TRUE(writers[i]->wait_for_readers(1, kMatchTimeout))
        << namings[i].label << ": no Cyclone reader matched on " << namings[i].topic;
    ASSERT_TRUE(counters[i]->wait_for_match(kMatchTimeout))
        << namings[i].label << ": the Cyclone reader matched no writer on " << namings[i].topic;
  }
}

class CycloneInterop : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    load_profiles(default_profiles_path(MACT_SOURCE_DIR));
    participant_ = new Participant(kDomain);
  }
  static void TearDownTestSuite() {
    delete participant_;
    participant_ = nullptr;
  }
  static Participant* participant_;
};
Participant* CycloneInterop::participant_ = nullptr;

TEST_F(CycloneInterop, TypeNameOverrideRegistersTheRos2Name) {
  EXPECT_EQ(type_name_of<mact::msg::EpisodePubSubType>(), "mact::msg::Episode");
  auto* plain = participant_->topic<mact::msg::EpisodePubSubType>("mact_test/names/plain");
  auto* ros = participant_->topic<mact::msg::EpisodePubSubType>(
      "rt/mact_test/names/ros", ros2_type_name(type_name_of<mact::msg::EpisodePubSubType>()));
  ASSERT_NE(plain, nullptr);
  ASSERT_NE(ros, nullptr);
  EXPECT_EQ(plain->get_type_name(), "mact::msg::Episode");
  EXPECT_EQ(ros->get_type_name(), "mact::msg::dds_::Episode_");
  // An empty override keeps the generated name; a second name for an existing
  // topic is refused.
  EXPECT_EQ(participant_->topic<mact::msg::EpisodePubSubType>("mact_test/names/plain", ""), plain);
  EXPECT_THROW(participant_->topic<mact::msg::EpisodePubSubType>("mact_test/names/plain",
                                                                  "mact::msg::dds_::Episode_"),
               DdsError);
}

// Reliable: every episode arrives, once, with its content (ids and stamps
// read back by Cyclone's own deserializer).
TEST_F(CycloneInterop, EveryEpisodeArrivesUnderPlainAndRos2Names) {
  const auto namings = both_namings<mact::msg::EpisodePubSubType>(kEpisodesTopic);
  std::vector<std::unique_ptr<CycloneCount>> counters;
  std::vector<std::unique_ptr<Writer<mact::msg::EpisodePubSubType>>> writers;
  for (const auto& naming : namings) {
    counters.push_back(std::make_unique<CycloneCount>(count_args(naming, "episode", kSamples, 60)));
    ASSERT_TRUE(counters.back()->started()) << naming.label;
    writers.push_back(std::make_unique<Writer<mact::msg::EpisodePubSubType>>(
        *participant_, naming.topic, kEpisodesQos.writer, naming.type_name));
  }
  EXPECT_EQ(writers[1]->native()->get_topic()->get_type_name(), "mact::msg::dds_::Episode_");
  ASSERT_NO_FATAL_FAILURE(wait_for_both_sides(namings, writers, counters));
  for (std::uint64_t i = 1; i <= kSamples; ++i) {
    for (auto& writer : writers) {
      mact::msg::Episode episode;
      episode.actor_id(3);
      episode.episode_id(i);
      episode.agents(10);
      episode.success(i % 2 == 0);
      episode.mean_return(0.5f * static_cast<float>(i));
      episode.env_steps(1000 * i);
      episode.stamp_ns(kStampBase + static_cast<std::int64_t>(i));
      ASSERT_TRUE(writer->write(episode));
    }
  }
  // No wait_for_acknowledgments: cyclone_count exits as soon as the last
  // sample arrived, and Fast DDS then waits ~10 s for acknowledgments from
  // the vanished reader.
  for (std::size_t c = 0; c < counters.size(); ++c) {
    const CountResult result = counters[c]->wait(kExitTimeout);
    SCOPED_TRACE(std::string(namings[c].label) + ": " + result.output);
    EXPECT_EQ(result.exit_code, 0);
    EXPECT_EQ(result.field("received"), static_cast<long long>(kSamples));
    EXPECT_EQ(result.field("id_sum"), static_cast<long long>(kSamples * (kSamples + 1) / 2));
    EXPECT_EQ(result.field("last_stamp_ns"), kStampBase + static_cast<long long>(kSamples));
    EXPECT_EQ(result.field("matched_writers"), 1);
  }
}

// Best-effort (as the stats writers are): written at 100 Hz after matching, a
// clear majority arrives; whatever arrives is intact.
TEST_F(CycloneInterop, MostLearnerStatsArriveUnderPlainAndRos2Names) {
  const auto namings = both_namings<mact::msg::LearnerStatsPubSubType>(kLearnerStatsTopic);
  std::vector<std::unique_ptr<CycloneCount>> counters;
  std::vector<std::unique_ptr<Writer<mact::msg::LearnerStatsPubSubType>>> writers;
  for (const auto& naming : namings) {
    counters.push_back(
        std::make_unique<CycloneCount>(count_args(naming, "learner_stats", kSamples, 60)));
    ASSERT_TRUE(counters.back()->started()) << naming.label;
    writers.push_back(std::make_unique<Writer<mact::msg::LearnerStatsPubSubType>>(
        *participant_, naming.topic, kStatsQos.writer, naming.type_name));
  }
  ASSERT_NO_FATAL_FAILURE(wait_for_both_sides(namings, writers, counters));
  for (std::uint64_t i = 1; i <= kSamples; ++i) {
    for (auto& writer : writers) {
      mact::msg::LearnerStats stats;
      stats.policy_version(i);
      stats.updates(i);
      stats.beta(0.25f);
      stats.stamp_ns(kStampBase + static_cast<std::int64_t>(i));
      ASSERT_TRUE(writer->write(stats));
    }
    std::this_thread::sleep_for(10ms);
  }
  for (auto& counter : counters) {
    counter->stop();
  }
  for (std::size_t c = 0; c < counters.size(); ++c) {
    const CountResult result = counters[c]->wait(kExitTimeout);
    SCOPED_TRACE(std::string(namings[c].label) + ": " + result.output);
    const long long received = result.field("received");
    std::cout << namings[c].label << " (" << namings[c].topic << "): " << result.output;
    EXPECT_GE(received, static_cast<long long>(kSamples * 8 / 10));
    EXPECT_LE(received, static_cast<long long>(kSamples));
    // Ids are 1..kSamples, each at most once.
    EXPECT_GE(result.field("id_sum"), received * (received + 1) / 2);
    EXPECT_LE(result.field("id_sum"), static_cast<long long>(kSamples * (kSamples + 1) / 2));
    EXPECT_GT(result.field("last_stamp_ns"), kStampBase);
    EXPECT_LE(result.field("last_stamp_ns"), kStampBase + static_cast<long long>(kSamples));
    EXPECT_EQ(result.field("matched_writers"), 1);
  }
}

// DDS matches on topic name AND type name: a reader of a plain topic name
// under the ROS 2 type name discovers the writer but never matches it.
TEST_F(CycloneInterop, PlainTopicWithRos2TypeNameDoesNotMatch) {
  const std::string topic = topic_name("mact_test/", kEpisodesTopic);
  const Naming mismatched{"mismatched", topic, "", true};
  CycloneCount counter(count_args(mismatched, "episode", 1, 6));
  ASSERT_TRUE(counter.started());
  Writer<mact::msg::EpisodePubSubType> writer(*participant_, topic, kEpisodesQos.writer);
  EXPECT_FALSE(writer.wait_for_readers(1, 4s));
  mact::msg::Episode episode;
  episode.episode_id(1);
  EXPECT_TRUE(writer.write(episode));
  const CountResult result = counter.wait(kExitTimeout);
  SCOPED_TRACE(result.output);
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_EQ(result.field("received"), 0);
  EXPECT_EQ(result.field("matched_writers"), 0);
  EXPECT_EQ(result.field("discovered_writers"), 1);
}

}  // namespace
}  // namespace mact::common::dds
