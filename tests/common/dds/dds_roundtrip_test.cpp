// Every IDL type written by one participant and read by a second one over the
// default profile (shared memory + 127.0.0.1), compared field for field.
// Domain 57 is this test's own.

#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/rtps/builtin/data/ParticipantProxyData.h>
#include <fastdds/rtps/common/Locator.h>
#include <fastdds/rtps/participant/ParticipantDiscoveryInfo.h>
#include <fastrtps/utils/IPLocator.h>
#include <gtest/gtest.h>

#include "common/dds/endpoint.h"
#include "common/dds/participant.h"
#include "common/dds/profiles.h"
#include "common/dds/topics.h"
#include "idl/betaPubSubTypes.h"
#include "idl/episodePubSubTypes.h"
#include "idl/estopPubSubTypes.h"
#include "idl/mocapPubSubTypes.h"
#include "idl/policyPubSubTypes.h"
#include "idl/ros2_builtin_interfacesPubSubTypes.h"
#include "idl/ros2_geometry_msgsPubSubTypes.h"
#include "idl/ros2_std_msgsPubSubTypes.h"
#include "idl/statsPubSubTypes.h"
#include "idl/transitionsPubSubTypes.h"
#include "idl/wheel_cmdPubSubTypes.h"

namespace mact::common::dds {
namespace {

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;
using namespace std::chrono_literals;

constexpr std::uint32_t kDomain = 57;
constexpr auto kMatchTimeout = 10s;
constexpr auto kDataTimeout = 20s;
constexpr std::size_t kPolicyFloats = 300'000;

// Records the locators every discovered participant announces.
class LocatorRecorder : public fdds::DomainParticipantListener {
 public:
  void on_participant_discovery(fdds::DomainParticipant* /*participant*/,
                                rtps::ParticipantDiscoveryInfo&& info) override {
    if (info.status != rtps::ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT) {
      return;
    }
    const std::lock_guard<std::mutex> lock(mutex_);
    ++discovered_;
    const auto& data = info.info;
    for (const auto* list : {&data.metatraffic_locators, &data.default_locators}) {
      for (const auto& locator : list->unicast) {
        unicast_.push_back(locator);
      }
      for (const auto& locator : list->multicast) {
        multicast_.push_back(locator);
      }
    }
  }
  int discovered() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return discovered_;
  }
  std::vector<rtps::Locator_t> unicast() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return unicast_;
  }
  std::vector<rtps::Locator_t> multicast() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return multicast_;
  }

 private:
  mutable std::mutex mutex_;
  int discovered_ = 0;
  std::vector<rtps::Locator_t> unicast_;
  std::vector<rtps::Locator_t> multicast_;
};

class DdsRoundtrip : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    load_profiles(std::filesystem::path(MACT_SOURCE_DIR) / "tests/common/dds/intraprocess_off.xml");
    load_profiles(default_profiles_path(MACT_SOURCE_DIR));
    recorder_ = new LocatorRecorder();
    sender_ = new Participant(kDomain);
    receiver_ = new Participant(kDomain, kParticipantProfile, recorder_);
  }
  static void TearDownTestSuite() {
    delete receiver_;
    delete sender_;
    delete recorder_;
    receiver_ = nullptr;
    sender_ = nullptr;
    recorder_ = nullptr;
  }

  // Writes `sample` on a fresh topic and returns what the other participant
  // read. Reliable: one write after both sides matched. Best-effort: the
  // sample is re-sent every 50 ms until it arrives (a best-effort sample sent
  // while the reader's side of the match is still in progress is dropped).
  // late_joiner: write before the reader exists (transient-local topics).
  template <typename PubSubType>
  typename PubSubType::type roundtrip(const std::string& name, const QosProfiles& qos,
                                      const typename PubSubType::type& sample,
                                      bool late_joiner = false) {
    const std::string topic = topic_name("mact_test/", name);
    Writer<PubSubType> writer(*sender_, topic, qos.writer);
    typename PubSubType::type received;
    if (late_joiner) {
      EXPECT_TRUE(writer.write(sample)) << topic;
    }
    Reader<PubSubType> reader(*receiver_, topic, qos.reader);
    EXPECT_TRUE(writer.wait_for_readers(1, kMatchTimeout)) << topic << ": no reader matched";
    EXPECT_TRUE(reader.wait_for_writers(1, kMatchTimeout)) << topic << ": no writer matched";
    const bool reliable = writer.native()->get_qos().reliability().kind ==
                          fdds::RELIABLE_RELIABILITY_QOS;
    if (!late_joiner) {
      EXPECT_TRUE(writer.write(sample)) << topic;
    }
    const auto deadline = std::chrono::steady_clock::now() + kDataTimeout;
    bool got = false;
    while (!got && std::chrono::steady_clock::now() < deadline) {
      if (reader.wait_for_data(50ms)) {
        got = reader.take(received);
      } else if (!reliable) {
        writer.write(sample);
      }
    }
    EXPECT_TRUE(got) << topic << ": no sample within " << kDataTimeout.count() << " s";
    return received;
  }

  static LocatorRecorder* recorder_;
  static Participant* sender_;
  static Participant* receiver_;
};

LocatorRecorder* DdsRoundtrip::recorder_ = nullptr;
Participant* DdsRoundtrip::sender_ = nullptr;
Participant* DdsRoundtrip::receiver_ = nullptr;

// Distinct, non-round values: a field swapped or dropped shows up.
std::vector<float> ramp(std::size_t n, float start, float step) {
  std::vector<float> values(n);
  for (std::size_t i = 0; i < n; ++i) {
    values[i] = start + step * static_cast<float>(i);
  }
  return values;
}

TEST_F(DdsRoundtrip, TransitionBatchOfTwoChunks) {
  constexpr std::uint32_t kObsDim = 7;
  constexpr std::uint32_t kActDim = 2;
  constexpr std::size_t kSteps = 5;
  mact::msg::TransitionChunk sent;
  sent.actor_id(3);
  sent.agent_id(9);
  sent.episode_id(0x1234'5678'9abcULL);
  sent.first_step(640);
  sent.obs_dim(kObsDim);
  sent.act_dim(kActDim);
  sent.policy_version(77);
  sent.observations(ramp(kSteps * kObsDim, -1.25f, 0.0625f));
  sent.actions(ramp(kSteps * kActDim, -0.9f, 0.125f));
  sent.rewards({0.5f, -0.35f, 0.05f, 1.75f, -2.5f});
  sent.terminals({0, 0, 0, 0, 1});
  sent.truncated(true);
  sent.last_next_observation(ramp(kObsDim, 3.5f, -0.25f));

  // The topic's sample is a batch: this chunk and a second agent's.
  mact::msg::TransitionBatch batch;
  batch.chunks().push_back(sent);
  batch.chunks().push_back(sent);
  batch.chunks().back().agent_id(10);
  batch.chunks().back().truncated(false);
  const auto got_batch = roundtrip<mact::msg::TransitionBatchPubSubType>("transitions", kTransitionsQos, batch);
  ASSERT_EQ(got_batch.chunks().size(), 2u);
  EXPECT_EQ(got_batch.chunks()[1].agent_id(), 10u);
  EXPECT_FALSE(got_batch.chunks()[1].truncated());
  EXPECT_EQ(got_batch, batch);
  const mact::msg::TransitionChunk& got = got_batch.chunks()[0];
  EXPECT_EQ(got.actor_id(), 3u);
  EXPECT_EQ(got.agent_id(), 9u);
  EXPECT_EQ(got.episode_id(), 0x1234'5678'9abcULL);
  EXPECT_EQ(got.first_step(), 640u);
  EXPECT_EQ(got.obs_dim(), kObsDim);
  EXPECT_EQ(got.act_dim(), kActDim);
  EXPECT_EQ(got.policy_version(), 77u);
  EXPECT_EQ(got.observations(), sent.observations());
  EXPECT_EQ(got.actions(), sent.actions());
  EXPECT_EQ(got.rewards(), sent.rewards());
  EXPECT_EQ(got.terminals(), sent.terminals());
  EXPECT_TRUE(got.truncated());
  EXPECT_EQ(got.last_next_observation(), sent.last_next_observation());
  EXPECT_EQ(got, sent);
}

TEST_F(DdsRoundtrip, PolicyOf300kFloatsReachesALateJoiner) {
  mact::msg::Policy sent;
  sent.version(42);
  sent.obs_spec_hash(0xfeed'beef'cafe'f00dULL);
  sent.layer_sizes({38, 256, 256, 4});
  std::vector<float> parameters(kPolicyFloats);
  for (std::size_t i = 0; i < kPolicyFloats; ++i) {
    parameters[i] = std::sin(0.001f * static_cast<float>(i)) + 1e-6f * static_cast<float>(i);
  }
  sent.parameters(parameters);
  sent.training_step(1'234'567);
  sent.stamp_ns(1'700'000'000'123'456'789LL);

  const auto got =
      roundtrip<mact::msg::PolicyPubSubType>("policy", kPolicyQos, sent, /*late_joiner=*/true);
  EXPECT_EQ(got.version(), 42u);
  EXPECT_EQ(got.obs_spec_hash(), 0xfeed'beef'cafe'f00dULL);
  EXPECT_EQ(got.layer_sizes(), (std::vector<std::int32_t>{38, 256, 256, 4}));
  ASSERT_EQ(got.parameters().size(), kPolicyFloats);
  std::size_t mismatches = 0;
  for (std::size_t i = 0; i < kPolicyFloats; ++i) {
    mismatches += got.parameters()[i] != parameters[i] ? 1 : 0;
  }
  EXPECT_EQ(mismatches, 0u);
  EXPECT_EQ(got.training_step(), 1'234'567u);
  EXPECT_EQ(got.stamp_ns(), 1'700'000'000'123'456'789LL);
}

TEST_F(DdsRoundtrip, BetaReachesALateJoiner) {
  mact::msg::Beta sent;
  sent.version(11);
  sent.mixup_beta(0.375);
  sent.measured_energy(0.0871);
  sent.tolerance(0.1);
  sent.discriminator_step(5000);
  sent.stamp_ns(-17);
  sent.steps_due(6250);
  const auto got = roundtrip<mact::msg::BetaPubSubType>("beta", kBetaQos, sent, true);
  EXPECT_EQ(got.version(), 11u);
  EXPECT_EQ(got.mixup_beta(), 0.375);
  EXPECT_EQ(got.measured_energy(), 0.0871);
  EXPECT_EQ(got.tolerance(), 0.1);
  EXPECT_EQ(got.discriminator_step(), 5000u);
  EXPECT_EQ(got.stamp_ns(), -17);
  EXPECT_EQ(got.steps_due(), 6250u);
}

TEST_F(DdsRoundtrip, Episode) {
  mact::msg::Episode sent;
  sent.actor_id(2);
  sent.episode_id(901);
  sent.policy_version(300);
  sent.evaluation(true);
  sent.seed(0xabcdef);
  sent.agents(10);
  sent.arrived(9);
  sent.success(false);
  sent.collisions(4);
  sent.steps(1000);
  sent.mean_return(12.625f);
  sent.mean_path_length(1.8125f);
  sent.env_steps(4'000'000'000ULL);
  sent.stamp_ns(123456789);
  const auto got = roundtrip<mact::msg::EpisodePubSubType>("episodes", kEpisodesQos, sent);
  EXPECT_EQ(got.actor_id(), 2u);
  EXPECT_EQ(got.episode_id(), 901u);
  EXPECT_EQ(got.policy_version(), 300u);
  EXPECT_TRUE(got.evaluation());
  EXPECT_EQ(got.seed(), 0xabcdefu);
  EXPECT_EQ(got.agents(), 10u);
  EXPECT_EQ(got.arrived(), 9u);
  EXPECT_FALSE(got.success());
  EXPECT_EQ(got.collisions(), 4u);
  EXPECT_EQ(got.steps(), 1000u);
  EXPECT_EQ(got.mean_return(), 12.625f);
  EXPECT_EQ(got.mean_path_length(), 1.8125f);
  EXPECT_EQ(got.env_steps(), 4'000'000'000ULL);
  EXPECT_EQ(got.stamp_ns(), 123456789);
}

TEST_F(DdsRoundtrip, LearnerStats) {
  mact::msg::LearnerStats sent;
  sent.policy_version(8);
  sent.updates(16000);
  sent.updates_per_second(512.5f);
  sent.critic_loss(0.03125f);
  sent.actor_loss(-4.75f);
  sent.alpha(0.0625f);
  sent.alpha_loss(-0.5f);
  sent.beta(0.4375f);
  sent.buffer_transitions(1'000'003);
  sent.buffer_agents(20);
  sent.transitions_received(2'000'005);
  sent.transitions_dropped(6);
  sent.policy_lag(1.5f);
  sent.stamp_ns(99);
  const auto got = roundtrip<mact::msg::LearnerStatsPubSubType>("learner_stats", kStatsQos, sent);
  EXPECT_EQ(got.policy_version(), 8u);
  EXPECT_EQ(got.updates(), 16000u);
  EXPECT_EQ(got.updates_per_second(), 512.5f);
  EXPECT_EQ(got.critic_loss(), 0.03125f);
  EXPECT_EQ(got.actor_loss(), -4.75f);
  EXPECT_EQ(got.alpha(), 0.0625f);
  EXPECT_EQ(got.alpha_loss(), -0.5f);
  EXPECT_EQ(got.beta(), 0.4375f);
  EXPECT_EQ(got.buffer_transitions(), 1'000'003u);
  EXPECT_EQ(got.buffer_agents(), 20u);
  EXPECT_EQ(got.transitions_received(), 2'000'005u);
  EXPECT_EQ(got.transitions_dropped(), 6u);
  EXPECT_EQ(got.policy_lag(), 1.5f);
  EXPECT_EQ(got.stamp_ns(), 99);
}

TEST_F(DdsRoundtrip, ActorStats) {
  mact::msg::ActorStats sent;
  sent.actor_id(5);
  sent.policy_version(31);
  sent.env_steps(777'777);
  sent.env_steps_per_second(20'480.5f);
  sent.episodes(123);
  sent.chunks_published(24'305);
  sent.policy_lag(0.25f);
  sent.stamp_ns(-1);
  const auto got = roundtrip<mact::msg::ActorStatsPubSubType>("actor_stats", kStatsQos, sent);
  EXPECT_EQ(got.actor_id(), 5u);
  EXPECT_EQ(got.policy_version(), 31u);
  EXPECT_EQ(got.env_steps(), 777'777u);
  EXPECT_EQ(got.env_steps_per_second(), 20'480.5f);
  EXPECT_EQ(got.episodes(), 123u);
  EXPECT_EQ(got.chunks_published(), 24'305u);
  EXPECT_EQ(got.policy_lag(), 0.25f);
  EXPECT_EQ(got.stamp_ns(), -1);
}

TEST_F(DdsRoundtrip, MocapPose) {
  mact::msg::MocapPose sent;
  sent.id(4);
  sent.x(-0.8125);
  sent.y(0.40625);
  sent.yaw(-2.5);
  sent.valid(true);
  sent.stamp_ns(5'000'000'001LL);
  const auto got = roundtrip<mact::msg::MocapPosePubSubType>("mocap", kMocapQos, sent);
  EXPECT_EQ(got.id(), 4u);
  EXPECT_EQ(got.x(), -0.8125);
  EXPECT_EQ(got.y(), 0.40625);
  EXPECT_EQ(got.yaw(), -2.5);
  EXPECT_TRUE(got.valid());
  EXPECT_EQ(got.stamp_ns(), 5'000'000'001LL);
}

TEST_F(DdsRoundtrip, WheelCmd) {
  mact::msg::WheelCmd sent;
  sent.robot_id(6);
  sent.left(0.125f);
  sent.right(-0.0625f);
  sent.policy_version(19);
  sent.stamp_ns(31);
  const auto got = roundtrip<mact::msg::WheelCmdPubSubType>("wheel_cmd", kWheelCmdQos, sent);
  EXPECT_EQ(got.robot_id(), 6u);
  EXPECT_EQ(got.left(), 0.125f);
  EXPECT_EQ(got.right(), -0.0625f);
  EXPECT_EQ(got.policy_version(), 19u);
  EXPECT_EQ(got.stamp_ns(), 31);
}

TEST_F(DdsRoundtrip, EStopReachesALateJoiner) {
  mact::msg::EStop sent;
  sent.active(true);
  sent.source("gateway@lab-host");
  sent.reason("geofence: robot 3 at x = 1.02 m");
  sent.stamp_ns(8);
  const auto got = roundtrip<mact::msg::EStopPubSubType>("estop", kEStopQos, sent, true);
  EXPECT_TRUE(got.active());
  EXPECT_EQ(got.source(), "gateway@lab-host");
  EXPECT_EQ(got.reason(), "geofence: robot 3 at x = 1.02 m");
  EXPECT_EQ(got.stamp_ns(), 8);
}

// ---- ROS 2 types: the type names are what ROS 2 matches on. ----

TEST_F(DdsRoundtrip, Ros2TypeNamesAreRos2s) {
  EXPECT_EQ(builtin_interfaces::msg::dds_::Time_PubSubType().getName(),
            std::string("builtin_interfaces::msg::dds_::Time_"));
  EXPECT_EQ(std_msgs::msg::dds_::Header_PubSubType().getName(),
            std::string("std_msgs::msg::dds_::Header_"));
  EXPECT_EQ(geometry_msgs::msg::dds_::PoseStamped_PubSubType().getName(),
            std::string("geometry_msgs::msg::dds_::PoseStamped_"));
  EXPECT_EQ(geometry_msgs::msg::dds_::Twist_PubSubType().getName(),
            std::string("geometry_msgs::msg::dds_::Twist_"));
}

TEST_F(DdsRoundtrip, Ros2TimeAndHeader) {
  builtin_interfaces::msg::dds_::Time_ time;
  time.sec(-2);
  time.nanosec(300'000'000u);
  const auto got_time = roundtrip<builtin_interfaces::msg::dds_::Time_PubSubType>(
      "ros2_time", kWheelCmdQos, time);
  EXPECT_EQ(got_time.sec(), -2);
  EXPECT_EQ(got_time.nanosec(), 300'000'000u);

  std_msgs::msg::dds_::Header_ header;
  header.stamp(time);
  header.frame_id("arena");
  const auto got_header =
      roundtrip<std_msgs::msg::dds_::Header_PubSubType>("ros2_header", kWheelCmdQos, header);
  EXPECT_EQ(got_header.stamp().sec(), -2);
  EXPECT_EQ(got_header.stamp().nanosec(), 300'000'000u);
  EXPECT_EQ(got_header.frame_id(), "arena");
}

TEST_F(DdsRoundtrip, Ros2PoseStampedAndParts) {
  using namespace geometry_msgs::msg::dds_;
  Point_ point;
  point.x(0.25);
  point.y(-0.5);
  point.z(0.0078125);
  Quaternion_ orientation;
  orientation.x(0.0);
  orientation.y(0.125);
  orientation.z(0.3826834323650898);
  orientation.w(0.9238795325112867);
  Pose_ pose;
  pose.position(point);
  pose.orientation(orientation);
  PoseStamped_ sent;
  sent.header().stamp().sec(1'700'000'000);
  sent.header().stamp().nanosec(999'999'999u);
  sent.header().frame_id("mocap");
  sent.pose(pose);

  const auto got_point = roundtrip<Point_PubSubType>("ros2_point", kMocapQos, point);
  EXPECT_EQ(got_point.x(), 0.25);
  EXPECT_EQ(got_point.y(), -0.5);
  EXPECT_EQ(got_point.z(), 0.0078125);
  const auto got_quaternion =
      roundtrip<Quaternion_PubSubType>("ros2_quaternion", kMocapQos, orientation);
  EXPECT_EQ(got_quaternion.x(), 0.0);
  EXPECT_EQ(got_quaternion.y(), 0.125);
  EXPECT_EQ(got_quaternion.z(), 0.3826834323650898);
  EXPECT_EQ(got_quaternion.w(), 0.9238795325112867);
  const auto got_pose = roundtrip<Pose_PubSubType>("ros2_pose", kMocapQos, pose);
  EXPECT_EQ(got_pose, pose);

  // ROS 2 style topic name, as the gateway's PoseStamped input uses.
  const auto got = roundtrip<PoseStamped_PubSubType>("rt/robot1/pose", kMocapQos, sent);
  EXPECT_EQ(got.header().stamp().sec(), 1'700'000'000);
  EXPECT_EQ(got.header().stamp().nanosec(), 999'999'999u);
  EXPECT_EQ(got.header().frame_id(), "mocap");
  EXPECT_EQ(got.pose().position().x(), 0.25);
  EXPECT_EQ(got.pose().position().y(), -0.5);
  EXPECT_EQ(got.pose().position().z(), 0.0078125);
  EXPECT_EQ(got.pose().orientation().x(), 0.0);
  EXPECT_EQ(got.pose().orientation().y(), 0.125);
  EXPECT_EQ(got.pose().orientation().z(), 0.3826834323650898);
  EXPECT_EQ(got.pose().orientation().w(), 0.9238795325112867);
}

TEST_F(DdsRoundtrip, Ros2TwistAndVector3) {
  using namespace geometry_msgs::msg::dds_;
  Vector3_ linear;
  linear.x(0.14);
  linear.y(-0.001);
  linear.z(2.5);
  Vector3_ angular;
  angular.x(-3.0);
  angular.y(0.5);
  angular.z(5.384615384615385);
  Twist_ sent;
  sent.linear(linear);
  sent.angular(angular);
  const auto got_vector = roundtrip<Vector3_PubSubType>("ros2_vector3", kWheelCmdQos, angular);
  EXPECT_EQ(got_vector.x(), -3.0);
  EXPECT_EQ(got_vector.y(), 0.5);
  EXPECT_EQ(got_vector.z(), 5.384615384615385);
  const auto got = roundtrip<Twist_PubSubType>("rt/robot1/cmd_vel", kWheelCmdQos, sent);
  EXPECT_EQ(got.linear().x(), 0.14);
  EXPECT_EQ(got.linear().y(), -0.001);
  EXPECT_EQ(got.linear().z(), 2.5);
  EXPECT_EQ(got.angular().x(), -3.0);
  EXPECT_EQ(got.angular().y(), 0.5);
  EXPECT_EQ(got.angular().z(), 5.384615384615385);
}

// ---- QoS and network rule ----

// Keep-last 1 per body: after two poses of body 1 and one of body 2, a reader
// that has not taken yet holds exactly the newest pose of each.
TEST_F(DdsRoundtrip, MocapKeepsTheNewestPosePerBody) {
  const std::string topic = topic_name("mact_test/", "mocap_keyed");
  Writer<mact::msg::MocapPosePubSubType> writer(*sender_, topic, kMocapQos.writer);
  Reader<mact::msg::MocapPosePubSubType> reader(*receiver_, topic, kMocapQos.reader);
  ASSERT_TRUE(writer.wait_for_readers(1, kMatchTimeout));
  ASSERT_TRUE(reader.wait_for_writers(1, kMatchTimeout));
  std::this_thread::sleep_for(100ms);  // let the reader's side of the match settle (best-effort)
  mact::msg::MocapPose pose;
  pose.id(1);
  pose.x(0.1);
  ASSERT_TRUE(writer.write(pose));
  pose.x(0.2);
  ASSERT_TRUE(writer.write(pose));
  pose.id(2);
  pose.x(0.3);
  ASSERT_TRUE(writer.write(pose));
  const bool both = detail::poll_until([&] { return reader.native()->get_unread_count() >= 2; },
                                       kDataTimeout);
  ASSERT_TRUE(both) << "unread: " << reader.native()->get_unread_count();
  std::map<std::uint32_t, double> newest;
  while (auto sample = reader.take()) {
    newest[sample->id()] = sample->x();
  }
  EXPECT_EQ(newest, (std::map<std::uint32_t, double>{{1, 0.2}, {2, 0.3}}));
}

TEST_F(DdsRoundtrip, ProfilesGiveTheDesignedQos) {
  struct Expected {
    QosProfiles profiles;
    fdds::ReliabilityQosPolicyKind reliability;
    fdds::DurabilityQosPolicyKind durability;
    std::int32_t writer_depth;  ///< 0: keep-all (the history holds max_samples)
    std::int32_t max_samples = 0;  ///< writer resource limit where keep-all
  };
  const std::vector<Expected> table = {
      // Keep-all: nothing dropped, a full history blocks the writer (backpressure);
      // 16 samples of one actor step each (TransitionBatch).
      {kTransitionsQos, fdds::RELIABLE_RELIABILITY_QOS, fdds::VOLATILE_DURABILITY_QOS, 0, 16},
      {kPolicyQos, fdds::RELIABLE_RELIABILITY_QOS, fdds::TRANSIENT_LOCAL_DURABILITY_QOS, 1},
      {kBetaQos, fdds::RELIABLE_RELIABILITY_QOS, fdds::TRANSIENT_LOCAL_DURABILITY_QOS, 1},
      {kEpisodesQos, fdds::RELIABLE_RELIABILITY_QOS, fdds::VOLATILE_DURABILITY_QOS, 256},
      {kStatsQos, fdds::BEST_EFFORT_RELIABILITY_QOS, fdds::VOLATILE_DURABILITY_QOS, 16},
      {kMocapQos, fdds::BEST_EFFORT_RELIABILITY_QOS, fdds::VOLATILE_DURABILITY_QOS, 1},
      {kWheelCmdQos, fdds::RELIABLE_RELIABILITY_QOS, fdds::VOLATILE_DURABILITY_QOS, 1},
      {kEStopQos, fdds::RELIABLE_RELIABILITY_QOS, fdds::TRANSIENT_LOCAL_DURABILITY_QOS, 1},
  };
  for (const Expected& row : table) {
    const std::string topic = topic_name("mact_test/qos/", row.profiles.writer);
    Writer<mact::msg::BetaPubSubType> writer(*sender_, topic, row.profiles.writer);
    Reader<mact::msg::BetaPubSubType> reader(*sender_, topic, row.profiles.reader);
    const auto& writer_qos = writer.native()->get_qos();
    const auto& reader_qos = reader.native()->get_qos();
    EXPECT_EQ(writer_qos.reliability().kind, row.reliability) << row.profiles.writer;
    EXPECT_EQ(reader_qos.reliability().kind, row.reliability) << row.profiles.reader;
    EXPECT_EQ(writer_qos.durability().kind, row.durability) << row.profiles.writer;
    EXPECT_EQ(reader_qos.durability().kind, row.durability) << row.profiles.reader;
    if (row.writer_depth == 0) {
      EXPECT_EQ(writer_qos.history().kind, fdds::KEEP_ALL_HISTORY_QOS) << row.profiles.writer;
      EXPECT_EQ(reader_qos.history().kind, fdds::KEEP_ALL_HISTORY_QOS) << row.profiles.reader;
      EXPECT_EQ(writer_qos.resource_limits().max_samples, row.max_samples) << row.profiles.writer;
      continue;
    }
    EXPECT_EQ(writer_qos.history().kind, fdds::KEEP_LAST_HISTORY_QOS) << row.profiles.writer;
    EXPECT_EQ(writer_qos.history().depth, row.writer_depth) << row.profiles.writer;
    EXPECT_EQ(reader_qos.history().kind, fdds::KEEP_LAST_HISTORY_QOS) << row.profiles.reader;
  }
  // Short heartbeat on transitions (the default is 3 s).
  Writer<mact::msg::BetaPubSubType> transitions(*sender_, "mact_test/qos/heartbeat",
                                               kTransitionsQos.writer);
  const auto heartbeat = transitions.native()->get_qos().reliable_writer_qos().times.heartbeatPeriod;
  EXPECT_EQ(heartbeat.seconds, 0);
  EXPECT_LE(heartbeat.nanosec, 100'000'000u);
}

// What the other participant announced: shared memory and 127.0.0.1 only, no
// multicast locator at all.
TEST_F(DdsRoundtrip, DiscoveredLocatorsAreShmOrLoopbackOnly) {
  ASSERT_TRUE(detail::poll_until([] { return recorder_->discovered() >= 1; }, kMatchTimeout));
  const auto unicast = recorder_->unicast();
  ASSERT_FALSE(unicast.empty());
  bool has_shm = false;
  for (const auto& locator : unicast) {
    if (locator.kind == LOCATOR_KIND_SHM) {
      has_shm = true;
      continue;
    }
    EXPECT_EQ(locator.kind, LOCATOR_KIND_UDPv4) << locator;
    EXPECT_EQ(eprosima::fastrtps::rtps::IPLocator::toIPv4string(locator), "127.0.0.1") << locator;
  }
  EXPECT_TRUE(has_shm) << "no shared-memory locator announced";
  EXPECT_TRUE(recorder_->multicast().empty()) << "a multicast locator was announced: "
                                              << recorder_->multicast().front();
}

}  // namespace
}  // namespace mact::common::dds
