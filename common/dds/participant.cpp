#include "common/dds/participant.h"

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>

#include "common/dds/dds_error.h"
#include "common/util/config_error.h"

namespace mact::common::dds {
namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

namespace {

// Fast DDS maps domain ids to UDP ports 7400 + 250 * domain; above 232 the
// ports overflow 16 bits.
constexpr std::uint32_t kMaxDomainId = 232;

}  // namespace

Participant::Participant(std::uint32_t domain_id, std::string_view profile,
                         fdds::DomainParticipantListener* listener)
    : domain_id_(domain_id) {
  if (domain_id > kMaxDomainId) {
    throw ConfigError("DDS domain id " + std::to_string(domain_id) + ": must be in [0, " +
                      std::to_string(kMaxDomainId) + "]");
  }
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  const std::string profile_name(profile);
  fdds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(profile_name, qos) != ReturnCode_t::RETCODE_OK) {
    throw ConfigError("DDS participant profile '" + profile_name +
                      "': not in the loaded profiles (call load_profiles() first)");
  }
  // Discovery callbacks are not gated by the mask; entity statuses stay with
  // the entities' own listeners (none) so wait-based reads keep working.
  participant_ = factory->create_participant(static_cast<fdds::DomainId_t>(domain_id), qos,
                                             listener, fdds::StatusMask::none());
  if (participant_ == nullptr) {
    throw DdsError("create_participant(domain " + std::to_string(domain_id) + ", profile '" +
                   profile_name + "') failed");
  }
  publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (publisher_ == nullptr || subscriber_ == nullptr) {
    const std::string which = publisher_ == nullptr ? "create_publisher" : "create_subscriber";
    destroy();
    throw DdsError(which + " on participant '" + profile_name + "' (domain " +
                   std::to_string(domain_id) + ") failed");
  }
}

Participant::~Participant() { destroy(); }

void Participant::destroy() noexcept {
  if (participant_ == nullptr) {
    return;
  }
  // Deletes every writer, reader, publisher, subscriber and topic made on it.
  participant_->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  participant_ = nullptr;
  publisher_ = nullptr;
  subscriber_ = nullptr;
  topics_.clear();
}

fdds::Topic* Participant::topic(const std::string& name, const fdds::TypeSupport& type) {
  if (type.get() == nullptr) {
    throw DdsError("topic '" + name + "': null type support");
  }
  const std::lock_guard<std::mutex> lock(mutex_);
  const std::string type_name = type.get_type_name();
  if (auto found = topics_.find(name); found != topics_.end()) {
    if (found->second->get_type_name() != type_name) {
      throw DdsError("topic '" + name + "': already made with type '" +
                     found->second->get_type_name() + "', asked for '" + type_name + "'");
    }
    return found->second;
  }
  // Fast DDS 2.9 puts XTypes type information (and type objects) into
  // discovery when a type object is registered for the type (fastddsgen
  // -typeobject). Cyclone DDS 0.10 refuses that TypeInformation as invalid and
  // drops the whole announcement, so it never sees the endpoint (while Fast
  // DDS does match Cyclone's). Off for every MACT type: matching is by topic
  // and type name, as for any @final type.
  type->auto_fill_type_information(false);
  type->auto_fill_type_object(false);
  if (participant_->find_type(type_name).get() == nullptr &&
      participant_->register_type(type) != ReturnCode_t::RETCODE_OK) {
    throw DdsError("register_type('" + type_name + "') for topic '" + name + "' failed");
  }
  fdds::Topic* made = participant_->create_topic(name, type_name, fdds::TOPIC_QOS_DEFAULT);
  if (made == nullptr) {
    throw DdsError("create_topic('" + name + "', type '" + type_name + "') failed");
  }
  topics_.emplace(name, made);
  return made;
}

fdds::DataWriter* Participant::create_writer(fdds::Topic* topic, std::string_view profile) {
  if (topic == nullptr) {
    throw DdsError("create_writer: null topic (profile '" + std::string(profile) + "')");
  }
  const std::string profile_name(profile);
  const std::lock_guard<std::mutex> lock(mutex_);
  fdds::DataWriterQos qos;
  if (publisher_->get_datawriter_qos_from_profile(profile_name, qos) != ReturnCode_t::RETCODE_OK) {
    throw ConfigError("DDS data_writer profile '" + profile_name + "' (topic '" +
                      topic->get_name() + "'): not in the loaded profiles");
  }
  fdds::DataWriter* writer = publisher_->create_datawriter(topic, qos);
  if (writer == nullptr) {
    throw DdsError("create_datawriter(topic '" + topic->get_name() + "', profile '" +
                   profile_name + "') failed");
  }
  return writer;
}

fdds::DataReader* Participant::create_reader(fdds::Topic* topic, std::string_view profile) {
  if (topic == nullptr) {
    throw DdsError("create_reader: null topic (profile '" + std::string(profile) + "')");
  }
  const std::string profile_name(profile);
  const std::lock_guard<std::mutex> lock(mutex_);
  fdds::DataReaderQos qos;
  if (subscriber_->get_datareader_qos_from_profile(profile_name, qos) != ReturnCode_t::RETCODE_OK) {
    throw ConfigError("DDS data_reader profile '" + profile_name + "' (topic '" +
                      topic->get_name() + "'): not in the loaded profiles");
  }
  fdds::DataReader* reader = subscriber_->create_datareader(topic, qos);
  if (reader == nullptr) {
    throw DdsError("create_datareader(topic '" + topic->get_name() + "', profile '" +
                   profile_name + "') failed");
  }
  return reader;
}

void Participant::delete_writer(fdds::DataWriter* writer) noexcept {
  if (writer == nullptr || publisher_ == nullptr) {
    return;
  }
  const std::lock_guard<std::mutex> lock(mutex_);
  publisher_->delete_datawriter(writer);
}

void Participant::delete_reader(fdds::DataReader* reader) noexcept {
  if (reader == nullptr || subscriber_ == nullptr) {
    return;
  }
  const std::lock_guard<std::mutex> lock(mutex_);
  reader->delete_contained_entities();
  subscriber_->delete_datareader(reader);
}

}  // namespace mact::common::dds
