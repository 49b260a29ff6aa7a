#pragma once
/// Topic names and the QoS profile names that go with them (DESIGN.md, "DDS
/// contract"). Topic names are <prefix><name>; the prefix is configurable.
/// ROS 2 names (for ROS 2 tools): topic "rt/<prefix><name>", type
/// "<module>::msg::dds_::<Type>_" (ros2_topic_name, ros2_type_name).

#include <string>
#include <string_view>

namespace mact::common::dds {

inline constexpr std::string_view kDefaultTopicPrefix = "mact/";

/// Topic base names (without prefix).
inline constexpr std::string_view kTransitionsTopic = "transitions";
inline constexpr std::string_view kPolicyTopic = "policy";
/// A policy promoted on purpose for the robots (mact_promote): same type and QoS as kPolicyTopic.
inline constexpr std::string_view kPromotedPolicyTopic = "promoted_policy";
inline constexpr std::string_view kBetaTopic = "beta";
inline constexpr std::string_view kEpisodesTopic = "episodes";
inline constexpr std::string_view kLearnerStatsTopic = "learner_stats";
inline constexpr std::string_view kActorStatsTopic = "actor_stats";
inline constexpr std::string_view kMocapTopic = "mocap";
inline constexpr std::string_view kWheelCmdTopic = "wheel_cmd";
inline constexpr std::string_view kEStopTopic = "estop";

/// Data writer / data reader profile names in deploy/profiles/*.xml.
struct QosProfiles {
  std::string_view writer;
  std::string_view reader;
};
inline constexpr QosProfiles kTransitionsQos{"mact_transitions_writer", "mact_transitions_reader"};
inline constexpr QosProfiles kPolicyQos{"mact_policy_writer", "mact_policy_reader"};
inline constexpr QosProfiles kBetaQos{"mact_beta_writer", "mact_beta_reader"};
inline constexpr QosProfiles kEpisodesQos{"mact_episodes_writer", "mact_episodes_reader"};
inline constexpr QosProfiles kStatsQos{"mact_stats_writer", "mact_stats_reader"};
inline constexpr QosProfiles kMocapQos{"mact_mocap_writer", "mact_mocap_reader"};
inline constexpr QosProfiles kWheelCmdQos{"mact_wheel_cmd_writer", "mact_wheel_cmd_reader"};
inline constexpr QosProfiles kEStopQos{"mact_estop_writer", "mact_estop_reader"};
/// A reader of every mact/wheel_cmd sample (keep-last 64 per robot), for recorders and tests.
inline constexpr std::string_view kWheelCmdRecorderQos = "mact_wheel_cmd_recorder";
/// ROS 2 topics (rt/...) use the same pairs: a best-effort reader (mocap)
/// matches ROS 2 writers of either reliability; a reliable keep-last 1 writer
/// (wheel_cmd) matches ROS 2's default subscriptions.

/// "<prefix><name>". The prefix may be empty or e.g. "rt/" for ROS 2 topics;
/// name must be non-empty. Both must be free of whitespace and control
/// characters; otherwise throws ConfigError naming the bad value.
std::string topic_name(std::string_view prefix, std::string_view name);
/// topic_name(kDefaultTopicPrefix, name).
std::string topic_name(std::string_view name);

/// What ROS 2 (rmw) puts in front of a ROS topic name on DDS.
inline constexpr std::string_view kRos2TopicPrefix = "rt/";

/// The DDS name of the ROS 2 topic "/<prefix><name>": "rt/<prefix><name>",
/// e.g. ("mact/", "episodes") -> "rt/mact/episodes". Besides topic_name()'s
/// checks, <prefix><name> must be a valid ROS 2 topic name: tokens of
/// letters, digits and '_' separated by single '/', none starting with a
/// digit, no trailing '/'. Otherwise throws ConfigError naming the value.
std::string ros2_topic_name(std::string_view prefix, std::string_view name);
/// ros2_topic_name(kDefaultTopicPrefix, name).
std::string ros2_topic_name(std::string_view name);

/// The DDS type name ROS 2 gives the type of a .msg file: the last scope gets
/// "dds_::" in front and "_" behind, e.g. "mact::msg::Episode" ->
/// "mact::msg::dds_::Episode_". A name already in that form is returned
/// unchanged. dds_type_name must have at least two non-empty "::"-separated
/// components of letters, digits and '_'; otherwise throws ConfigError.
std::string ros2_type_name(std::string_view dds_type_name);

}  // namespace mact::common::dds
