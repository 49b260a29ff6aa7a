// Fast DDS 2.9 announces XTypes type information for a type whose type object
// is registered (fastddsgen -typeobject, as Fast DDS Spy/Monitor setups do).
// Cyclone DDS 0.10 finds that TypeInformation invalid and drops the whole
// announcement: it never sees the writer, although Fast DDS matches Cyclone's
// reader. common/dds registers every type with type information off; this
// test registers episode.idl's type object (built here with -typeobject) and
// checks that a Cyclone reader still gets every sample. Domain 59 is this
// test's own.

#include <chrono>
#include <cstdint>
#include <string>

#include <fastdds/dds/topic/TypeSupport.hpp>
#include <fastrtps/types/TypeObjectFactory.h>
#include <gtest/gtest.h>

#include "common/dds/endpoint.h"
#include "common/dds/participant.h"
#include "common/dds/profiles.h"
#include "common/dds/topics.h"
#include "episodePubSubTypes.h"
#include "episodeTypeObject.h"
#include "tests/interop/cyclone_count_process.h"

namespace mact::common::dds {
namespace {

using namespace std::chrono_literals;
using interop_test::CountResult;
using interop_test::CycloneCount;

constexpr std::uint32_t kDomain = 59;
constexpr std::uint64_t kSamples = 20;

TEST(CycloneTypeInformation, ARegisteredTypeObjectDoesNotHideTheWriterFromCyclone) {
  registerepisodeTypes();
  // Fast DDS would announce this type's TypeInformation...
  ASSERT_NE(eprosima::fastrtps::types::TypeObjectFactory::get_instance()->get_type_information(
                "mact::msg::Episode"),
            nullptr);
  load_profiles(default_profiles_path(MACT_SOURCE_DIR));
  Participant participant(kDomain);
  const std::string topic = topic_name("mact_test/", "type_information");
  CycloneCount counter({"--topic", topic, "--type", "episode", "--domain", std::to_string(kDomain),
                        "--count", std::to_string(kSamples), "--timeout", "60"});
  ASSERT_TRUE(counter.started());
  Writer<mact::msg::EpisodePubSubType> writer(participant, topic, kEpisodesQos.writer);
  // ...but common/dds registered the type with it off.
  EXPECT_FALSE(writer.native()->get_type()->auto_fill_type_information());
  EXPECT_FALSE(writer.native()->get_type()->auto_fill_type_object());
  ASSERT_TRUE(writer.wait_for_readers(1, 30s));
  ASSERT_TRUE(counter.wait_for_match(30s)) << "Cyclone never matched the Fast DDS writer";
  for (std::uint64_t i = 1; i <= kSamples; ++i) {
    mact::msg::Episode episode;
    episode.episode_id(i);
    episode.stamp_ns(static_cast<std::int64_t>(i));
    ASSERT_TRUE(writer.write(episode));
  }
  const CountResult result = counter.wait(30s);
  SCOPED_TRACE(result.output);
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_EQ(result.field("received"), static_cast<long long>(kSamples));
  EXPECT_EQ(result.field("id_sum"), static_cast<long long>(kSamples * (kSamples + 1) / 2));
}

}  // namespace
}  // namespace mact::common::dds
