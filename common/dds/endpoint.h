#pragma once
/// Typed data writer and reader over a generated PubSubType (fastddsgen's
/// `<Name>PubSubType`, whose `type` is the sample struct). Header-only so that
/// mact_dds never depends on the generated code; include this only in a
/// process's DDS adapter, never in a core header.
///
///   Writer<mact::msg::BetaPubSubType> writer(participant, topic_name(kBetaTopic), kBetaQos.writer);
///   writer.write(beta);
///   Reader<mact::msg::BetaPubSubType> reader(participant, topic_name(kBetaTopic), kBetaQos.reader);
///   if (reader.wait_for_data(std::chrono::milliseconds(100))) while (auto s = reader.take()) use(*s);
///
/// Under ROS 2 names (topics.h), pass the type name as well:
///   Writer<mact::msg::EpisodePubSubType> ros(participant, ros2_topic_name(kEpisodesTopic),
///       kEpisodesQos.writer, ros2_type_name(type_name_of<mact::msg::EpisodePubSubType>()));

#include <chrono>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <thread>

#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/core/status/SubscriptionMatchedStatus.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/topic/Topic.hpp>

#include "common/dds/dds_error.h"
#include "common/dds/participant.h"
#include "common/dds/topics.h"

namespace mact::common::dds {
namespace detail {

inline eprosima::fastrtps::Duration_t to_duration(std::chrono::nanoseconds timeout) {
  if (timeout.count() < 0) {
    timeout = std::chrono::nanoseconds(0);
  }
  const auto seconds = std::chrono::duration_cast<std::chrono::seconds>(timeout);
  return eprosima::fastrtps::Duration_t(static_cast<std::int32_t>(seconds.count()),
                                        static_cast<std::uint32_t>((timeout - seconds).count()));
}

// Polls `done` every millisecond until it holds or the timeout passes.
template <typename Predicate>
bool poll_until(Predicate done, std::chrono::nanoseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!done()) {
    if (std::chrono::steady_clock::now() >= deadline) {
      return false;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return true;
}

}  // namespace detail

/// The DDS type name the generated PubSubType registers, e.g. "mact::msg::Episode".
template <typename PubSubType>
std::string type_name_of() {
  return PubSubType().getName();
}

template <typename PubSubType>
class Writer {
 public:
  using Sample = typename PubSubType::type;

  /// Registers the type, makes (or reuses) the topic and a writer with the
  /// named data_writer profile. `type_name` registers the type under that
  /// name instead of the generated one (empty: the generated one), e.g. a
  /// ros2_type_name(). Throws ConfigError/DdsError (see Participant).
  Writer(Participant& participant, const std::string& topic, std::string_view qos_profile,
         const std::string& type_name = {})
      : participant_(participant),
        writer_(participant.create_writer(participant.topic<PubSubType>(topic, type_name),
                                          qos_profile)) {}
  ~Writer() { participant_.delete_writer(writer_); }
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  /// Publishes one sample. False when Fast DDS refuses it (e.g. a reliable
  /// history that stays full past the profile's max_blocking_time).
  bool write(const Sample& sample) {
    // DataWriter::write takes void*, but only reads the sample.
    return writer_->write(const_cast<Sample*>(&sample));
  }

  /// Readers matched now.
  std::size_t matched_readers() const {
    eprosima::fastdds::dds::PublicationMatchedStatus status;
    writer_->get_publication_matched_status(status);
    return static_cast<std::size_t>(status.current_count);
  }
  /// Waits until at least `count` readers are matched; false on timeout.
  bool wait_for_readers(std::size_t count, std::chrono::nanoseconds timeout) const {
    return detail::poll_until([&] { return matched_readers() >= count; }, timeout);
  }
  /// Waits until every matched reliable reader acknowledged every sample.
  bool wait_for_acknowledgments(std::chrono::nanoseconds timeout) {
    return writer_->wait_for_acknowledgments(detail::to_duration(timeout)) ==
           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK;
  }

  eprosima::fastdds::dds::DataWriter* native() const { return writer_; }

 private:
  Participant& participant_;
  eprosima::fastdds::dds::DataWriter* writer_;
};

template <typename PubSubType>
class Reader {
 public:
  using Sample = typename PubSubType::type;

  /// Registers the type, makes (or reuses) the topic and a reader with the
  /// named data_reader profile; `type_name` as for Writer. Throws
  /// ConfigError/DdsError (see Participant).
  Reader(Participant& participant, const std::string& topic, std::string_view qos_profile,
         const std::string& type_name = {})
      : participant_(participant),
        reader_(participant.create_reader(participant.topic<PubSubType>(topic, type_name),
                                          qos_profile)) {}
  ~Reader() { participant_.delete_reader(reader_); }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  /// Takes the next sample with valid data into `sample`; false when none is
  /// left. Disposal/unregistration notices are skipped.
  bool take(Sample& sample) {
    eprosima::fastdds::dds::SampleInfo info;
    while (reader_->take_next_sample(&sample, &info) ==
           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) {
        return true;
      }
    }
    return false;
  }
  /// As take(Sample&), returning the sample.
  std::optional<Sample> take() {
    Sample sample;
    if (take(sample)) {
      return sample;
    }
    return std::nullopt;
  }

  /// Waits until an unread sample is there; false on timeout.
  bool wait_for_data(std::chrono::nanoseconds timeout) {
    return reader_->wait_for_unread_message(detail::to_duration(timeout));
  }

  /// Writers matched now.
  std::size_t matched_writers() const {
    eprosima::fastdds::dds::SubscriptionMatchedStatus status;
    reader_->get_subscription_matched_status(status);
    return static_cast<std::size_t>(status.current_count);
  }
  /// Waits until at least `count` writers are matched; false on timeout.
  bool wait_for_writers(std::size_t count, std::chrono::nanoseconds timeout) const {
    return detail::poll_until([&] { return matched_writers() >= count; }, timeout);
  }

  eprosima::fastdds::dds::DataReader* native() const { return reader_; }

 private:
  Participant& participant_;
  eprosima::fastdds::dds::DataReader* reader_;
};

/// A writer on "<prefix><name>" and, when `ros2_names` is set, a second one on
/// the ROS 2 name ("rt/<prefix><name>", type "<module>::msg::dds_::<Type>_")
/// with the same QoS, so ROS 2 tools can read the topic too.
template <typename PubSubType>
class TopicWriter {
 public:
  using Sample = typename PubSubType::type;
  TopicWriter(Participant& participant, std::string_view prefix, std::string_view name,
              std::string_view qos_profile, bool ros2_names)
      : plain_(participant, topic_name(prefix, name), qos_profile) {
    if (ros2_names) {
      ros2_ = std::make_unique<Writer<PubSubType>>(participant, ros2_topic_name(prefix, name), qos_profile,
                                                   ros2_type_name(type_name_of<PubSubType>()));
    }
  }
  /// Writes to both; the result is the plain writer's.
  bool write(const Sample& sample) {
    const bool written = plain_.write(sample);
    if (ros2_) ros2_->write(sample);
    return written;
  }
  Writer<PubSubType>& plain() { return plain_; }

 private:
  Writer<PubSubType> plain_;
  std::unique_ptr<Writer<PubSubType>> ros2_;
};

}  // namespace mact::common::dds
