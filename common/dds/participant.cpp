#include "common/dds/participant.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>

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
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>

#include "common/dds/dds_error.h"
#include "common/util/config_error.h"

namespace mact::common::dds {
namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

namespace {

// Fast DDS maps domain ids to UDP ports 7400 + 250 * domain; above 232 the
// ports overflow 16 bits.
constexpr std::uint32_t kMaxDomainId = 232;

// True if a UDP socket can bind 127.0.0.1:port now.
bool loopback_udp_port_free(std::uint32_t port) {
  if (port > 65535) return false;
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) return false;
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  const bool free = ::bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof(address)) == 0;
  ::close(fd);
  return free;
}

// Fast DDS 2.9 gives a participant the lowest id whose UDP port is free, and
// its shared-memory input port the number of that id's user-unicast UDP port
// (/dev/shm/fastrtps_port<N>). A process killed by a signal leaves that port
// behind. The next participant to take the id deletes the port and makes a
// new one, and the processes that were writing to the dead process keep
// writing into the deleted one unless Fast DDS's watchdog marked it broken,
// which it does only when the dead listener was waiting or reading (fixed
// upstream after 2.9: eProsima/Fast-DDS pull requests 4728 and 4737). Every
// message to the new process is then lost (our reading of a CI run where an
// actor restarted after kill -9 got no policy in 30 s; reproduced here: the
// restarted actor took the killed one's id and remade its port). So, with shared memory on, a
// participant takes the lowest id whose shared-memory port is neither in use
// nor left by a dead process and whose UDP port is free; -1 (Fast DDS's own
// choice) if the profile sets an id, has no shared memory, or every id that
// discovery reaches (maxInitialPeersRange) is taken: `fastdds shm clean`
// removes the ports dead processes left.
std::int32_t participant_id_avoiding_dead_ports(const fdds::DomainParticipantQos& qos, std::uint32_t domain_id) {
  if (qos.wire_protocol().participant_id >= 0) return -1;
  bool shared_memory = false;
  std::uint32_t reach = 0;  // the ids discovery pings: the largest maxInitialPeersRange
  for (const auto& t : qos.transport().user_transports) {
    shared_memory |= std::dynamic_pointer_cast<eprosima::fastdds::rtps::SharedMemTransportDescriptor>(t) != nullptr;
    reach = std::max(reach, t->max_initial_peers_range());
  }
  if (!shared_memory || !std::filesystem::is_directory("/dev/shm")) return -1;
  const auto& port = qos.wire_protocol().port;
  for (std::uint32_t id = 0; id < reach; ++id) {
    const std::uint32_t base = port.portBase + port.domainIDGain * domain_id + port.participantIDGain * id;
    const std::string shm_port = "/dev/shm/fastrtps_port" + std::to_string(base + port.offsetd3);
    std::error_code ec;
    if (std::filesystem::exists(shm_port, ec) || ec) continue;
    if (!loopback_udp_port_free(base + port.offsetd1) || !loopback_udp_port_free(base + port.offsetd3)) continue;
    return static_cast<std::int32_t>(id);
  }
  return -1;
}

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
  const std::int32_t id = participant_id_avoiding_dead_ports(qos, domain_id);
  if (id >= 0) qos.wire_protocol().participant_id = id;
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
