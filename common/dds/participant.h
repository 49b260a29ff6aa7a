#pragma once
/// A Fast DDS domain participant made from a named XML profile, owning one
/// publisher, one subscriber and the topics made through it.
///
///   load_profiles(default_profiles_path());
///   Participant participant(kDomainId);
///   Writer<mact::msg::PolicyPubSubType> writer(participant, topic_name(kPolicyTopic), kPolicyQos.writer);
///
/// Thread-safe: topics, writers and readers may be made from several threads.
/// Destroy every Writer/Reader before their Participant.

#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <string_view>

#include <fastdds/dds/topic/TypeSupport.hpp>

#include "common/dds/profiles.h"

namespace eprosima::fastdds::dds {
class DomainParticipant;
class DomainParticipantListener;
class Publisher;
class Subscriber;
class Topic;
class DataWriter;
class DataReader;
}  // namespace eprosima::fastdds::dds

namespace mact::common::dds {

class Participant {
 public:
  /// Creates a participant on domain_id (0..232, Fast DDS's UDP port range)
  /// from the named participant profile of the loaded profiles file.
  /// Throws ConfigError if the profile is unknown or domain_id is out of range,
  /// DdsError if Fast DDS fails to create an entity. `listener` (optional)
  /// receives discovery callbacks (on_participant_discovery etc.) from Fast
  /// DDS threads; it must outlive the Participant.
  explicit Participant(std::uint32_t domain_id, std::string_view profile = kParticipantProfile,
                       eprosima::fastdds::dds::DomainParticipantListener* listener = nullptr);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;
  Participant(Participant&&) = delete;
  Participant& operator=(Participant&&) = delete;

  std::uint32_t domain_id() const { return domain_id_; }
  /// The underlying participant, for what this wrapper does not cover.
  eprosima::fastdds::dds::DomainParticipant* native() const { return participant_; }

  /// The topic `name` of the given type: the type is registered on first use,
  /// the topic is created once and then reused. Throws DdsError when the name
  /// is already used with another type or Fast DDS fails. Types are registered
  /// without XTypes type information in discovery (Cyclone DDS 0.10 drops
  /// endpoints that carry Fast DDS 2.9's; see docs/DDS.md).
  eprosima::fastdds::dds::Topic* topic(const std::string& name,
                                       const eprosima::fastdds::dds::TypeSupport& type);
  template <typename PubSubType>
  eprosima::fastdds::dds::Topic* topic(const std::string& name) {
    return topic(name, eprosima::fastdds::dds::TypeSupport(new PubSubType()));
  }
  /// As topic<PubSubType>(name), with the type registered under `type_name`
  /// instead of the generated name (an empty type_name keeps the generated
  /// one). For ROS 2 names:
  ///   participant.topic<mact::msg::EpisodePubSubType>(
  ///       ros2_topic_name(kEpisodesTopic), ros2_type_name("mact::msg::Episode"));
  /// The same generated type may be registered under several names.
  template <typename PubSubType>
  eprosima::fastdds::dds::Topic* topic(const std::string& name, const std::string& type_name) {
    eprosima::fastdds::dds::TypeSupport type(new PubSubType());
    if (!type_name.empty()) {
      type->setName(type_name.c_str());
    }
    return topic(name, type);
  }

  /// A data writer/reader on topic with the QoS of the named data_writer /
  /// data_reader profile. Throws ConfigError for an unknown profile, DdsError
  /// when creation fails. Release with delete_writer/delete_reader.
  eprosima::fastdds::dds::DataWriter* create_writer(eprosima::fastdds::dds::Topic* topic,
                                                     std::string_view profile);
  eprosima::fastdds::dds::DataReader* create_reader(eprosima::fastdds::dds::Topic* topic,
                                                     std::string_view profile);
  void delete_writer(eprosima::fastdds::dds::DataWriter* writer) noexcept;
  void delete_reader(eprosima::fastdds::dds::DataReader* reader) noexcept;

 private:
  void destroy() noexcept;

  std::uint32_t domain_id_;
  std::mutex mutex_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::map<std::string, eprosima::fastdds::dds::Topic*, std::less<>> topics_;
};

}  // namespace mact::common::dds
