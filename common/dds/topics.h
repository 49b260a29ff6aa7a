#pragma once
/// Topic names and the QoS profile names that go with them (DESIGN.md, "DDS
/// contract"). Topic names are <prefix><name>; the prefix is configurable.

#include <string>
#include <string_view>

namespace mact::common::dds {

inline constexpr std::string_view kDefaultTopicPrefix = "mact/";

/// Topic base names (without prefix).
inline constexpr std::string_view kTransitionsTopic = "transitions";
inline constexpr std::string_view kPolicyTopic = "policy";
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
/// ROS 2 topics (rt/...) use the same pairs: a best-effort reader (mocap)
/// matches ROS 2 writers of either reliability; a reliable keep-last 1 writer
/// (wheel_cmd) matches ROS 2's default subscriptions.

/// "<prefix><name>". The prefix may be empty or e.g. "rt/" for ROS 2 topics;
/// name must be non-empty. Both must be free of whitespace and control
/// characters; otherwise throws ConfigError naming the bad value.
std::string topic_name(std::string_view prefix, std::string_view name);
/// topic_name(kDefaultTopicPrefix, name).
std::string topic_name(std::string_view name);

}  // namespace mact::common::dds
