#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "common/dds/participant.h"
#include "common/dds/profiles.h"
#include "common/dds/topics.h"
#include "common/util/config_error.h"

namespace mact::common::dds {
namespace {

const std::filesystem::path kSourceDir = MACT_SOURCE_DIR;

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Expects `call` to throw ConfigError whose message contains `needle`.
template <typename Call>
void expect_config_error_naming(Call call, const std::string& needle) {
  try {
    call();
    ADD_FAILURE() << "no ConfigError thrown (expected one naming '" << needle << "')";
  } catch (const ConfigError& error) {
    EXPECT_NE(std::string(error.what()).find(needle), std::string::npos)
        << "message '" << error.what() << "' does not name '" << needle << "'";
  }
}

TEST(DdsProfiles, MissingFileThrowsConfigErrorNamingTheFile) {
  const std::filesystem::path missing =
      std::filesystem::temp_directory_path() /
      ("mact_no_such_profiles_" + std::to_string(getpid()) + ".xml");
  ASSERT_FALSE(std::filesystem::exists(missing));
  expect_config_error_naming([&] { load_profiles(missing); }, missing.string());
}

TEST(DdsProfiles, DirectoryIsRefused) {
  const auto directory = kSourceDir / "deploy" / "profiles";
  expect_config_error_naming([&] { load_profiles(directory); }, directory.string());
}

TEST(DdsProfiles, MalformedFileThrowsConfigErrorNamingTheFile) {
  const std::filesystem::path broken =
      std::filesystem::temp_directory_path() /
      ("mact_broken_profiles_" + std::to_string(getpid()) + ".xml");
  {
    std::ofstream out(broken);
    out << "<?xml version=\"1.0\"?>\n<dds><profiles><participant profile_name=\"x\">\n";
  }
  expect_config_error_naming([&] { load_profiles(broken); }, broken.string());
  std::filesystem::remove(broken);
}

TEST(DdsProfiles, DefaultPathIsUnderRootUnlessEnvironmentOverrides) {
  unsetenv(std::string(kProfilesEnvVar).c_str());
  EXPECT_EQ(default_profiles_path("/opt/mact"),
            std::filesystem::path("/opt/mact/deploy/profiles/default.xml"));
  setenv(std::string(kProfilesEnvVar).c_str(), "/tmp/other.xml", 1);
  EXPECT_EQ(default_profiles_path("/opt/mact"), std::filesystem::path("/tmp/other.xml"));
  setenv(std::string(kProfilesEnvVar).c_str(), "", 1);
  EXPECT_EQ(default_profiles_path("/opt/mact"),
            std::filesystem::path("/opt/mact/deploy/profiles/default.xml"));
  unsetenv(std::string(kProfilesEnvVar).c_str());
}

TEST(DdsProfiles, DefaultFileLoadsTwice) {
  const auto path = kSourceDir / kDefaultProfilesRelativePath;
  EXPECT_NO_THROW(load_profiles(path));
  EXPECT_NO_THROW(load_profiles(path));
}

TEST(DdsProfiles, UnknownParticipantProfileAndBadDomainAreConfigErrors) {
  load_profiles(kSourceDir / kDefaultProfilesRelativePath);
  expect_config_error_naming([] { Participant participant(60, "mact_no_such_profile"); },
                             "mact_no_such_profile");
  expect_config_error_naming([] { Participant participant(233); }, "233");
}

// multihost_udp.xml must carry exactly the topic QoS of default.xml: only the
// participant/transport part, comments and the publication mode (how a writer
// sends, not a QoS readers match on) may differ. The policy is published
// synchronously on shared memory and asynchronously over UDP (its fragments).
TEST(DdsProfiles, MultihostFileHasTheSameTopicQos) {
  const std::string local = read_text(kSourceDir / "deploy/profiles/default.xml");
  const std::string multihost = read_text(kSourceDir / "deploy/profiles/multihost_udp.xml");
  const auto qos_part = [](const std::string& text) {
    const auto begin = text.find("<data_writer");
    const auto end = text.rfind("</profiles>");
    if (begin == std::string::npos || end == std::string::npos) return std::string();
    std::string part = text.substr(begin, end - begin);
    part = std::regex_replace(part, std::regex(R"(\s*<!--[\s\S]*?-->)"), "");
    return std::regex_replace(part, std::regex(R"(\s*<publishMode>.*?</publishMode>)"), "");
  };
  ASSERT_FALSE(qos_part(local).empty());
  EXPECT_EQ(qos_part(local), qos_part(multihost));
  const auto policy_writer = [](const std::string& text) {
    const auto begin = text.find("<data_writer profile_name=\"" + std::string(kPolicyQos.writer) + "\">");
    return begin == std::string::npos ? std::string() : text.substr(begin, text.find("</data_writer>", begin) - begin);
  };
  EXPECT_NE(policy_writer(local).find("<publishMode><kind>SYNCHRONOUS</kind></publishMode>"), std::string::npos);
  EXPECT_NE(policy_writer(multihost).find("<publishMode><kind>ASYNCHRONOUS</kind></publishMode>"), std::string::npos);
  for (const QosProfiles& pair : {kTransitionsQos, kPolicyQos, kBetaQos, kEpisodesQos, kStatsQos,
                                  kMocapQos, kWheelCmdQos, kEStopQos}) {
    EXPECT_NE(local.find("profile_name=\"" + std::string(pair.writer) + "\""), std::string::npos)
        << pair.writer;
    EXPECT_NE(local.find("profile_name=\"" + std::string(pair.reader) + "\""), std::string::npos)
        << pair.reader;
  }
}

TEST(DdsTopics, NamesArePrefixed) {
  EXPECT_EQ(topic_name(kPolicyTopic), "mact/policy");
  EXPECT_EQ(topic_name("lab1/", kWheelCmdTopic), "lab1/wheel_cmd");
  EXPECT_EQ(topic_name("rt/", "robot1/pose"), "rt/robot1/pose");
  EXPECT_EQ(topic_name("", "beta"), "beta");
}

TEST(DdsTopics, BadNamesAreConfigErrors) {
  expect_config_error_naming([] { topic_name(""); }, "''");
  expect_config_error_naming([] { topic_name("has space"); }, "has space");
  expect_config_error_naming([] { topic_name("bad prefix/", "beta"); }, "bad prefix/");
}

TEST(DdsTopics, Ros2TopicNamesGetTheRtPrefix) {
  EXPECT_EQ(ros2_topic_name(kEpisodesTopic), "rt/mact/episodes");
  EXPECT_EQ(ros2_topic_name("lab1/", kLearnerStatsTopic), "rt/lab1/learner_stats");
  EXPECT_EQ(ros2_topic_name("", "beta"), "rt/beta");
}

TEST(DdsTopics, InvalidRos2TopicNamesAreConfigErrors) {
  expect_config_error_naming([] { ros2_topic_name("mact-1/", "beta"); }, "mact-1/beta");
  expect_config_error_naming([] { ros2_topic_name("mact//", "beta"); }, "mact//beta");
  expect_config_error_naming([] { ros2_topic_name("/mact/", "beta"); }, "/mact/beta");
  expect_config_error_naming([] { ros2_topic_name("mact/", "beta/"); }, "mact/beta/");
  expect_config_error_naming([] { ros2_topic_name("mact/", "2beta"); }, "mact/2beta");
  expect_config_error_naming([] { ros2_topic_name("has space", "beta"); }, "has space");
}

TEST(DdsTopics, Ros2TypeNamesPutDdsScopeAndUnderscore) {
  EXPECT_EQ(ros2_type_name("mact::msg::Episode"), "mact::msg::dds_::Episode_");
  EXPECT_EQ(ros2_type_name("mact::msg::LearnerStats"), "mact::msg::dds_::LearnerStats_");
  EXPECT_EQ(ros2_type_name("pkg::Type"), "pkg::dds_::Type_");
  // Already ROS 2 names: unchanged, so the call is idempotent.
  EXPECT_EQ(ros2_type_name("mact::msg::dds_::Episode_"), "mact::msg::dds_::Episode_");
  EXPECT_EQ(ros2_type_name("geometry_msgs::msg::dds_::PoseStamped_"),
            "geometry_msgs::msg::dds_::PoseStamped_");
  // "dds_" without the trailing underscore on the type is not yet a ROS 2 name.
  EXPECT_EQ(ros2_type_name("a::dds_::B"), "a::dds_::dds_::B_");
}

TEST(DdsTopics, MalformedTypeNamesAreConfigErrors) {
  expect_config_error_naming([] { ros2_type_name("Episode"); }, "'Episode'");
  expect_config_error_naming([] { ros2_type_name(""); }, "''");
  expect_config_error_naming([] { ros2_type_name("mact::::Episode"); }, "mact::::Episode");
  expect_config_error_naming([] { ros2_type_name("mact::msg::"); }, "mact::msg::");
  expect_config_error_naming([] { ros2_type_name("mact::msg::Epi sode"); }, "Epi sode");
}

}  // namespace
}  // namespace mact::common::dds
