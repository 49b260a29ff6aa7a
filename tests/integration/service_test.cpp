// The MACT service as real processes over real DDS (the default profile:
// shared memory and 127.0.0.1; ctest runs this binary in a private network
// namespace, tests/common/dds/run_isolated.sh). Each test has a domain of its
// own, bounds every wait, and its ChildProcess objects stop (SIGKILL at the
// latest) every process it started, also when an assertion fails.
//
// Counts come from the processes' final log lines (the learner's "done: ..."
// and the actors' "stopped after ..."), from mact/learner_stats and
// mact/actor_stats read here, and from mact/policy read here.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/stat.h>

#include <chrono>
#include <deque>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/rtps/builtin/data/WriterProxyData.h>

#include <atomic>
#include <mutex>
#include <set>

#include "common/dds/endpoint.h"
#include "common/dds/messages.h"
#include "common/dds/participant.h"
#include "common/dds/profiles.h"
#include "common/dds/topics.h"
#include "common/nn/gaussian_policy.h"
#include "common/process/child_process.h"
#include "common/sim/arena.h"
#include "common/sim/scenario_config.h"
#include "common/util/rng.h"
#include "idl/policyPubSubTypes.h"
#include "idl/statsPubSubTypes.h"
#include "idl/transitionsPubSubTypes.h"
#include "tests/common/process/process_test_util.h"
#include "tests/integration/process_fixture.h"

namespace mact {
namespace {

using process::ChildProcess;
using process::ProcessSpec;
using process::testing::read_file;
using process::testing::ScratchDir;
using process::testing::wait_until;
using std::chrono::milliseconds;
using std::chrono::seconds;
namespace dds = common::dds;

const std::string kBin = MACT_BINARY_DIR;
const std::string kConfig = "deploy/configs/reference_10.yaml";

// The newest sample of a best-effort stats topic, and every policy version.
class Observer {
 public:
  explicit Observer(std::uint32_t domain)
      : participant_(domain),
        policy_(participant_, dds::topic_name(dds::kPolicyTopic), dds::kPolicyQos.reader),
        learner_stats_(participant_, dds::topic_name(dds::kLearnerStatsTopic), dds::kStatsQos.reader),
        actor_stats_(participant_, dds::topic_name(dds::kActorStatsTopic), dds::kStatsQos.reader) {}

  void poll() {
    mact::msg::Policy policy;
    while (policy_.take(policy)) versions_.push_back(policy.version());
    mact::msg::LearnerStats learner;
    while (learner_stats_.take(learner)) learner_ = learner;
    mact::msg::ActorStats actor;
    while (actor_stats_.take(actor)) actors_[actor.actor_id()] = actor;
  }
  /// Polls until `done` holds or `bound` passes.
  bool poll_until(const std::function<bool()>& done, milliseconds bound) {
    return wait_until([&] {
      poll();
      return done();
    }, bound);
  }
  std::uint64_t newest_version() const { return versions_.empty() ? 0 : versions_.back(); }
  const std::vector<std::uint64_t>& versions() const { return versions_; }
  const std::optional<mact::msg::LearnerStats>& learner() const { return learner_; }
  std::optional<mact::msg::ActorStats> actor(std::uint32_t id) const {
    const auto it = actors_.find(id);
    if (it == actors_.end()) return std::nullopt;
    return it->second;
  }
  dds::Participant& participant() { return participant_; }

 private:
  dds::Participant participant_;
  dds::Reader<mact::msg::PolicyPubSubType> policy_;
  dds::Reader<mact::msg::LearnerStatsPubSubType> learner_stats_;
  dds::Reader<mact::msg::ActorStatsPubSubType> actor_stats_;
  std::vector<std::uint64_t> versions_;
  std::optional<mact::msg::LearnerStats> learner_;
  std::map<std::uint32_t, mact::msg::ActorStats> actors_;
};

bool strictly_increasing(const std::vector<std::uint64_t>& v) {
  for (std::size_t k = 1; k < v.size(); ++k)
    if (v[k] <= v[k - 1]) return false;
  return true;
}

class ServiceTest : public testing::ProcessFixture {
 protected:
  ServiceTest() : ProcessFixture("mact_service_test") {}

  std::string out() const { return dir_.file("out"); }

  ChildProcess& learner(std::uint32_t domain, const std::vector<std::string>& extra) {
    std::vector<std::string> argv = {kBin + "/learner/mact_learner", "-c", kConfig, "--domain",
                                     std::to_string(domain), "-o", out(), "--eval-every", "100000000"};
    argv.insert(argv.end(), extra.begin(), extra.end());
    return start("learner", argv);
  }
  ChildProcess& discriminator(std::uint32_t domain) {
    return start("discriminator",
                 {kBin + "/discriminator/mact_discriminator", "-c", kConfig, "--domain", std::to_string(domain)});
  }
  ChildProcess& actor(std::uint32_t domain, int id, const std::vector<std::string>& extra = {},
                      const std::string& name = "") {
    std::vector<std::string> argv = {kBin + "/actor/mact_actor", "-c", kConfig, "--domain", std::to_string(domain),
                                     "--actor-id", std::to_string(id)};
    argv.insert(argv.end(), extra.begin(), extra.end());
    return start(name.empty() ? "actor_" + std::to_string(id) : name, argv);
  }

  /// The first match of `pattern` in a child's log, waiting up to `bound`.
  std::optional<std::smatch> wait_for_log(const std::string& name, const std::string& pattern, milliseconds bound) {
    const std::regex re(pattern);
    std::optional<std::smatch> found;
    std::string text;
    wait_until([&] {
      text = log(name);
      std::smatch m;
      if (!std::regex_search(text, m, re)) return false;
      found = m;
      return true;
    }, bound);
    if (found) {
      // Copy the matches out of `text` before it goes.
      logs_.push_back(text);
      std::smatch m;
      std::regex_search(logs_.back(), m, re);
      return m;
    }
    ADD_FAILURE() << name << ": no '" << pattern << "' within " << bound.count() << " ms; log:\n" << text;
    return std::nullopt;
  }
  static std::uint64_t number(const std::smatch& m, int k) { return std::stoull(m[k].str()); }

  /// Fast DDS's shared-memory ports (/dev/shm/fastrtps_port<N>; the test's own
  /// /dev/shm, tests/common/dds/run_isolated.sh), name -> inode.
  static std::map<std::string, std::uint64_t> shm_ports() {
    std::map<std::string, std::uint64_t> ports;
    const std::regex port(R"(fastrtps_port\d+)");
    for (const auto& entry : std::filesystem::directory_iterator("/dev/shm")) {
      const std::string name = entry.path().filename().string();
      struct stat st {};
      if (std::regex_match(name, port) && ::stat(entry.path().c_str(), &st) == 0) ports[name] = st.st_ino;
    }
    return ports;
  }

  // The texts matches point into; a deque never moves its elements.
  std::deque<std::string> logs_;
};

const char* kLearnerDone =
    R"(done: (\d+) env steps, (\d+) updates, (\d+) chunks accepted of (\d+) \((\d+) undecodable, (\d+) refused by the buffer, (\d+) stale, (\d+) bad version\), (\d+) gaps, policy version (\d+).*; (\d+) betas applied, (\d+) new actor incarnations)";
const char* kActorStopped = R"(stopped after (\d+) env steps, (\d+) chunks \((\d+) transitions\))";

// Must-show (1) and (5): two actors, a learner and a discriminator for a fixed
// amount of data: every chunk published is received, the policy versions only
// increase, beta reaches the learner, and an actor started late gets the
// newest policy at once; mact_monitor on the domain shows the discriminator.
TEST_F(ServiceTest, TwoActorsLearnerAndDiscriminatorLoseNothing) {
  constexpr std::uint32_t kDomain = 61;
  Observer observer(kDomain);
  // 2 actors x 1000 env steps x 10 agents = 20,000 transitions = the learner's budget.
  learner(kDomain, {"-n", "2000"});
  discriminator(kDomain);
  actor(kDomain, 1, {"--max-env-steps", "1000"});
  ASSERT_TRUE(observer.poll_until([&] { return observer.newest_version() >= 5; }, seconds(60)))
      << "no policy version 5; learner log:\n" << log("learner");
  const std::uint64_t version_before_late_actor = observer.newest_version();
  actor(kDomain, 2, {"--max-env-steps", "1000"});
  const auto first = wait_for_log("actor_2", R"(first policy, version (\d+))", seconds(30));
  ASSERT_TRUE(first);
  EXPECT_GE(number(*first, 1), version_before_late_actor) << "a late joiner gets the newest policy";

  ASSERT_TRUE(observer.poll_until([&] { return !child("learner").running(); }, seconds(120)))
      << log("learner");
  EXPECT_EQ(process::exit_code(*child("learner").exit_status()), 0) << log("learner");
  std::uint64_t published = 0, transitions = 0;
  for (const std::string name : {"actor_1", "actor_2"}) {
    const auto stopped = wait_for_log(name, kActorStopped, seconds(30));
    ASSERT_TRUE(stopped);
    EXPECT_EQ(number(*stopped, 1), 1000u) << name;
    published += number(*stopped, 2);
    transitions += number(*stopped, 3);
  }
  EXPECT_EQ(transitions, 20000u);
  const auto done = wait_for_log("learner", kLearnerDone, seconds(5));
  ASSERT_TRUE(done);
  EXPECT_EQ(number(*done, 1), 2000u);
  EXPECT_EQ(number(*done, 3), published) << "every chunk published is received and accepted";
  EXPECT_EQ(number(*done, 4), published);
  for (int k = 5; k <= 9; ++k) EXPECT_EQ(number(*done, k), 0u) << "drop or gap counter " << k;
  EXPECT_GE(number(*done, 11), 1u) << "beta updates reach the learner";
  EXPECT_GE(observer.versions().size(), 5u);
  EXPECT_TRUE(strictly_increasing(observer.versions()));
  // Last (not to hold up the observer's count of versions above): the monitor
  // on the same domain shows the discriminator's side, read from mact/beta
  // (transient-local; the discriminator still runs). How many steps are due
  // depends on how many mact/learner_stats the discriminator heard of this
  // short learner: steps_due is checked by dds_roundtrip_test on the wire,
  // discriminator_step_budget_test and monitor_test.
  start("monitor", {kBin + "/deploy/tools/mact_monitor", "--domain", std::to_string(kDomain), "--period", "0.5",
                    "--seconds", "4"});
  ASSERT_TRUE(child("monitor").wait_for_exit(seconds(20))) << log("monitor");
  EXPECT_EQ(process::exit_code(*child("monitor").exit_status()), 0) << log("monitor");
  EXPECT_TRUE(wait_for_log("monitor", R"(discriminator: beta [0-9.]+  energy \S+  M \S+  \d+ (of \d+ )?steps)",
                           seconds(1)));
}

mact::msg::TransitionChunk wire_chunk(std::uint32_t obs_dim, std::uint64_t episode, std::uint32_t first_step,
                                      std::uint64_t version) {
  mact::msg::TransitionChunk c;
  c.actor_id(900);
  c.incarnation(1);
  c.agent_id(0);
  c.episode_id(episode);
  c.first_step(first_step);
  c.obs_dim(obs_dim);
  c.act_dim(2);
  c.policy_version(version);
  constexpr std::size_t kSteps = 10;
  c.observations().assign(kSteps * obs_dim, 0.1f);
  c.actions().assign(kSteps * 2, 0.2f);
  c.rewards().assign(kSteps, 0.3f);
  c.terminals().assign(kSteps, 0);
  c.truncated(false);
  c.last_next_observation().assign(obs_dim, 0.1f);
  return c;
}

// Must-show (6): a sender of malformed chunks changes nothing but the drop
// counters: one valid chunk is stored, every bad one is dropped by reason,
// also when it travels in one sample with the valid one; an empty sample is
// counted as one undecodable chunk.
TEST_F(ServiceTest, MalformedChunksChangeOnlyTheDropCounters) {
  constexpr std::uint32_t kDomain = 62;
  constexpr std::uint32_t kObs = 55;
  Observer observer(kDomain);
  learner(kDomain, {"-n", "1000000"});
  ASSERT_TRUE(observer.poll_until([&] { return observer.newest_version() >= 1; }, seconds(30))) << log("learner");
  dds::Writer<mact::msg::TransitionBatchPubSubType> writer(observer.participant(),
                                                           dds::topic_name(dds::kTransitionsTopic),
                                                           dds::kTransitionsQos.writer);
  ASSERT_TRUE(writer.wait_for_readers(1, seconds(10)));

  std::vector<mact::msg::TransitionChunk> sent;
  sent.push_back(wire_chunk(kObs, 1, 0, 1));  // valid: 10 transitions
  for (int k = 0; k < 3; ++k) sent.push_back(wire_chunk(54, 1, 10, 1));  // wrong obs dim
  {
    mact::msg::TransitionChunk absurd = wire_chunk(kObs, 1, 10, 1);
    absurd.obs_dim(4'000'000'000u);  // claims 4e9 floats per observation
    sent.push_back(absurd);
  }
  for (int k = 0; k < 2; ++k) {
    mact::msg::TransitionChunk c = wire_chunk(kObs, 1, 10, 1);
    c.actions().pop_back();  // sizes disagree with the dims
    sent.push_back(c);
  }
  for (int k = 0; k < 2; ++k) {
    mact::msg::TransitionChunk c = wire_chunk(kObs, 1, 10, 1);
    c.observations()[7] = k == 0 ? std::numeric_limits<float>::quiet_NaN() : std::numeric_limits<float>::infinity();
    sent.push_back(c);
  }
  {
    mact::msg::TransitionChunk c = wire_chunk(kObs, 1, 10, 1);
    c.terminals()[3] = 1;  // terminal before the last step
    sent.push_back(c);
  }
  for (int k = 0; k < 2; ++k) sent.push_back(wire_chunk(kObs, 1, 10, 1'000'000'000'000ULL));  // never published
  sent.push_back(wire_chunk(kObs, 1, 0, 1));  // the valid chunk again: a duplicate
  // The valid chunk and the three of the wrong dim in one sample, the others one per sample.
  mact::msg::TransitionBatch batch;
  batch.chunks().assign(sent.begin(), sent.begin() + 4);
  ASSERT_TRUE(writer.write(batch));
  for (std::size_t k = 4; k < sent.size(); ++k) {
    batch.chunks().assign(1, sent[k]);
    ASSERT_TRUE(writer.write(batch));
  }
  batch.chunks().clear();
  ASSERT_TRUE(writer.write(batch));  // empty
  ASSERT_TRUE(writer.wait_for_acknowledgments(seconds(10)));

  const auto matches = [&] {
    const auto& s = observer.learner();
    return s && s->chunks_received() == sent.size() + 1;
  };
  ASSERT_TRUE(observer.poll_until(matches, seconds(20))) << log("learner");
  const mact::msg::LearnerStats s = *observer.learner();
  EXPECT_EQ(s.buffer_transitions(), 10u);
  EXPECT_EQ(s.dropped_bad_dims(), 4u);
  EXPECT_EQ(s.dropped_bad_size(), 3u);
  EXPECT_EQ(s.dropped_non_finite(), 2u);
  EXPECT_EQ(s.dropped_bad_terminal(), 1u);
  EXPECT_EQ(s.dropped_bad_version(), 2u);
  EXPECT_EQ(s.dropped_out_of_order(), 1u);
  EXPECT_EQ(s.dropped_stale(), 0u);
  EXPECT_EQ(s.updates(), 0u) << "nothing to train on below learning_starts";
  ChildProcess& l = child("learner");
  ASSERT_TRUE(l.signal(SIGINT));
  const auto status = l.wait_for_exit(seconds(30));
  ASSERT_TRUE(status);
  EXPECT_EQ(process::exit_code(*status), 0) << log("learner");
}

// Must-show (2), (3), (4): kill -9 the discriminator (the learner keeps the
// last beta and says how old it is), an actor (restarted with the same id, its
// new incarnation is accepted) and the learner, after a checkpoint and with a
// half-written one beside it (it resumes, versions continue, the actors stay
// up and step again).
TEST_F(ServiceTest, SurvivesKilledProcesses) {
  constexpr std::uint32_t kDomain = 63;
  Observer observer(kDomain);
  const std::vector<std::string> learner_args = {"-n", "1000000", "--checkpoint-every", "400"};
  learner(kDomain, learner_args);
  discriminator(kDomain);
  actor(kDomain, 1);
  actor(kDomain, 2);
  const std::string checkpoint = out() + "/learner_checkpoint.bin";
  ASSERT_TRUE(observer.poll_until([&] { return std::filesystem::exists(checkpoint); }, seconds(90)))
      << log("learner");

  // (4) The discriminator goes: beta stays, its age grows.
  ASSERT_TRUE(observer.poll_until([&] { return observer.learner() && observer.learner()->beta_version() > 0; },
                                  seconds(20)));
  ASSERT_TRUE(child("discriminator").signal(SIGKILL));
  ASSERT_TRUE(child("discriminator").wait_for_exit(seconds(5)));
  // A stats sample written before the kill may still be on its way: the
  // last beta is the one the learner holds 1.5 s (1.5 stats periods) later.
  std::this_thread::sleep_for(milliseconds(1500));
  observer.poll();
  const std::uint64_t beta_version = observer.learner()->beta_version();
  const std::uint64_t updates = observer.learner()->updates();
  ASSERT_TRUE(observer.poll_until([&] { return observer.learner()->beta_age_seconds() >= 4.0f; }, seconds(20)))
      << "beta age " << observer.learner()->beta_age_seconds() << " s, beta version "
      << observer.learner()->beta_version() << " (was " << beta_version << "), updates " << observer.learner()->updates()
      << " (was " << updates << "); learner log:\n" << log("learner");
  EXPECT_EQ(observer.learner()->beta_version(), beta_version);
  EXPECT_GT(observer.learner()->beta(), 0.0f);
  EXPECT_GT(observer.learner()->updates(), updates) << "the learner trains on without the discriminator";

  // (3) kill -9 an actor, restart it with the same id, once the learner took
  // chunks of the first incarnation in (on a loaded machine they can wait
  // behind the other actor's; a learner that never saw the first knows no
  // restart). The restarted actor
  // takes a shared-memory port of its own: reopening one a killed process
  // left (the discriminator's, actor 2's) would remake it under the writers
  // still mapping the old one (common/dds/participant.cpp).
  const auto first_incarnation = wait_for_log("actor_2", R"(actor 2 \(incarnation (\d+)\))", seconds(5));
  ASSERT_TRUE(first_incarnation);
  ASSERT_TRUE(wait_for_log("learner", "first chunk from actor 2 \\(incarnation " + first_incarnation->str(1) + "\\)",
                           seconds(90)))
      << "actor 2 log:\n" << log("actor_2");
  ASSERT_TRUE(child("actor_2").signal(SIGKILL));
  ASSERT_TRUE(child("actor_2").wait_for_exit(seconds(5)));
  const std::map<std::string, std::uint64_t> ports_before = shm_ports();
  actor(kDomain, 2, {}, "actor_2_again");
  ASSERT_TRUE(wait_for_log("actor_2_again", R"(first policy, version (\d+))", seconds(30)))
      << "learner log:\n" << log("learner") << "\nactor 1 log:\n" << log("actor_1");
  const std::map<std::string, std::uint64_t> ports_after = shm_ports();
  EXPECT_EQ(ports_after.size(), ports_before.size() + 1) << "one new port, the restarted actor's";
  for (const auto& [name, inode] : ports_before) {
    const auto it = ports_after.find(name);
    EXPECT_TRUE(it != ports_after.end() && it->second == inode) << name << " was removed or remade";
  }

  // (2) kill -9 the learner, leave a half-written checkpoint as a kill during the write does;
  // first let a checkpoint be written after the learner took the new
  // incarnation in (behind a backlog on a loaded machine), so the one it
  // resumes from knows both incarnations.
  const auto second_incarnation = wait_for_log("actor_2_again", R"(actor 2 \(incarnation (\d+)\))", seconds(5));
  ASSERT_TRUE(second_incarnation);
  EXPECT_GT(number(*second_incarnation, 1), number(*first_incarnation, 1));
  ASSERT_TRUE(wait_for_log("learner", "actor 2 restarted \\(incarnation " + second_incarnation->str(1) + "\\)",
                           seconds(90)))
      << "restarted actor 2 log:\n" << log("actor_2_again") << "\nactor 1 log:\n" << log("actor_1");
  const auto restart_seen = std::filesystem::file_time_type::clock::now();
  ASSERT_TRUE(observer.poll_until([&] { return std::filesystem::last_write_time(checkpoint) > restart_seen; },
                                  seconds(60)));
  ASSERT_TRUE(child("learner").signal(SIGKILL));
  ASSERT_TRUE(child("learner").wait_for_exit(seconds(5)));
  observer.poll();
  const std::uint64_t version_before = observer.newest_version();
  std::ofstream(checkpoint + ".tmp", std::ios::binary) << "MACTLRN half-written garbage";
  const std::uint64_t steps_before = observer.actor(1)->env_steps();
  learner(kDomain, learner_args);
  const auto resumed = wait_for_log("learner", R"(resumed from .* next version (\d+))", seconds(60));
  ASSERT_TRUE(resumed);
  EXPECT_GT(number(*resumed, 1), version_before) << "versions continue above any published before the kill";
  ASSERT_TRUE(observer.poll_until([&] { return observer.newest_version() > version_before + 2; }, seconds(60)));
  EXPECT_TRUE(strictly_increasing(observer.versions()));
  ASSERT_TRUE(observer.poll_until([&] { return observer.actor(1)->env_steps() > steps_before + 2000; }, seconds(60)))
      << "actor 1 steps again for the restarted learner; actor 1 log:\n" << log("actor_1") << "\nlearner log:\n"
      << log("learner");
  EXPECT_TRUE(child("actor_1").running()) << "the actors never went down";

  ChildProcess& l = child("learner");
  ASSERT_TRUE(l.signal(SIGINT));
  ASSERT_TRUE(l.wait_for_exit(seconds(60)));
  const auto done = wait_for_log("learner", kLearnerDone, seconds(5));
  ASSERT_TRUE(done);
  for (int k = 5; k <= 8; ++k) EXPECT_EQ(number(*done, k), 0u) << "drop counter " << k;
  // The restarted actor's agents start new sequences (how many of the 40 were
  // first seen by the learner before its kill depends on its checkpoints);
  // none of its chunks is refused as out of order (drop counters above).
  EXPECT_GE(number(*done, 12), 1u) << "the restarted actor's agents start new sequences; learner log:\n"
                                   << log("learner");
}

// The learner looks at its staging between any two updates, so actors that
// step far faster than it trains pause at once and the policy lag stays
// small: with 1-step chunks and a mark of 8 chunks 0.6-0.7 versions (30-35
// updates). When it looked once per 16 updates the same run had 3.0-3.1.
// Staging's peak still depends on the scheduler (640-1,280 chunks with both
// processes on one CPU: a 4-arena actor with random actions steps ~16 times
// while the learner waits for its turn), so it is logged, not bounded.
// Random warm-up steps carry the version the actor holds, so they count too.
TEST_F(ServiceTest, ActorsPauseWithTheStagingSoThePolicyLagStaysSmall) {
  constexpr std::uint32_t kDomain = 66;
  constexpr int kHighWater = 8;
  const std::string config = dir_.file("staging.yaml");
  std::ofstream(config) << "base: " << kConfig << "\nservice: {staging_high_water: " << kHighWater
                        << ", chunk_length: 1}\n";
  start("learner", {kBin + "/learner/mact_learner", "-c", config, "--domain", std::to_string(kDomain), "-o", out(),
                    "--eval-every", "100000000", "-n", "4000", "--update-threads", "1"});
  start("actor_1", {kBin + "/actor/mact_actor", "-c", config, "--domain", std::to_string(kDomain), "--actor-id", "1"});
  ChildProcess& l = child("learner");
  ASSERT_TRUE(wait_until([&] { return !l.running(); }, seconds(120))) << log("learner");
  EXPECT_EQ(process::exit_code(*l.exit_status()), 0) << log("learner");
  const auto done = wait_for_log("learner", R"(policy lag ([0-9.]+) versions \(mean, \d+ updates\); staging peak (\d+) chunks)",
                                 seconds(5));
  ASSERT_TRUE(done);
  const double lag = std::stod((*done)[1].str());
  const std::uint64_t peak = number(*done, 2);
  EXPECT_GT(peak, static_cast<std::uint64_t>(kHighWater)) << "the actor was not faster than the learner: nothing tested";
  EXPECT_LT(lag, 1.5) << "versions (a version per 50 updates); learner log:\n" << log("learner");
}

// The learner's side of an actor, played by a test: a transitions reader
// whose samples are taken at once (so that DDS's backpressure never stops the
// actor) and a policy writer with a fresh policy for the 10-agent arena.
struct PlayedLearner {
  explicit PlayedLearner(std::uint32_t domain)
      : participant(domain),
        transitions(participant, dds::topic_name(dds::kTransitionsTopic), dds::kTransitionsQos.reader),
        policy_writer(participant, dds::topic_name(dds::kPolicyTopic), dds::kPolicyQos.writer),
        arena(common::load_scenario_config("deploy/configs/scenario_10.yaml")),
        rng(1),
        policy(arena.obs_dim(), common::Arena::kActionDim, {64, 64}, arena.obs_spec().hash(), rng) {}
  /// Publishes the policy as `version`.
  bool publish(std::uint64_t version) {
    dds::to_msg(policy, version, 0, policy_msg);
    return policy_writer.write(policy_msg);
  }
  /// Takes every sample there is; returns the chunks taken (also added to `received`).
  std::uint64_t take() {
    std::uint64_t n = 0;
    mact::msg::TransitionBatch batch;
    while (transitions.take(batch)) n += batch.chunks().size();
    received += n;
    return n;
  }

  dds::Participant participant;
  dds::Reader<mact::msg::TransitionBatchPubSubType> transitions;
  dds::Writer<mact::msg::PolicyPubSubType> policy_writer;
  common::Arena arena;
  common::Rng rng;
  common::GaussianPolicy policy;
  mact::msg::Policy policy_msg;
  std::uint64_t received = 0;
};

// The learner pauses its actors while it evaluates or writes a checkpoint,
// and a checkpoint holding a large buffer takes seconds, during which it
// sends no stats. Here the test plays the learner (a policy, a transitions
// reader, a stats writer): after one pause sample and 5 s of silence the
// actor has still sent nothing (until now it resumed after 2 s without a
// sample and ran ahead); it goes on when told, and when the learner's stats
// writer goes away while it is paused.
TEST_F(ServiceTest, ActorsStayPausedWhileTheLearnerIsBusy) {
  constexpr std::uint32_t kDomain = 67;
  PlayedLearner learner(kDomain);
  auto stats_writer = std::make_unique<dds::Writer<mact::msg::LearnerStatsPubSubType>>(
      learner.participant, dds::topic_name(dds::kLearnerStatsTopic), dds::kStatsQos.writer);
  ASSERT_TRUE(learner.publish(1));

  actor(kDomain, 1);
  auto tell = [&](bool waiting) {
    mact::msg::LearnerStats stats;
    stats.inserts_waiting(waiting);
    for (int k = 0; k < 3; ++k) {  // best effort: three times
      ASSERT_TRUE(stats_writer->write(stats));
      std::this_thread::sleep_for(milliseconds(5));
    }
  };
  auto take_for = [&](milliseconds span) {
    std::uint64_t n = 0;
    wait_until([&] {
      n += learner.take();
      return false;
    }, span);
    return n;
  };
  tell(false);
  ASSERT_TRUE(wait_until([&] { return learner.take() > 0 && learner.received > 2000; }, seconds(60)))
      << log("actor_1");

  tell(true);
  take_for(milliseconds(1000));  // what was on its way when the pause came
  EXPECT_EQ(take_for(milliseconds(5000)), 0u) << "chunks sent while the learner was busy; actor log:\n"
                                              << log("actor_1");

  tell(false);
  ASSERT_TRUE(wait_until([&] { return learner.take() > 0; }, seconds(10))) << "the actor goes on when told";

  tell(true);
  take_for(milliseconds(500));
  ASSERT_EQ(take_for(milliseconds(1000)), 0u) << log("actor_1");
  stats_writer.reset();  // the learner's stats writer goes, its policy and transitions stay
  EXPECT_TRUE(wait_until([&] { return learner.take() > 0; }, seconds(10)))
      << "a learner gone pauses no one; actor log:\n" << log("actor_1");
}

// A paced actor (service.env_steps_per_policy) takes the env steps each new
// policy version buys and waits for the next; after pace_stall seconds
// without one it steps on. Here the test plays the learner: 4 env steps per
// version with 2 arenas of 10 robots are 2 steps, 40 one-step chunks.
TEST_F(ServiceTest, APacedActorStepsWhatEachPolicyVersionBuys) {
  constexpr std::uint32_t kDomain = 68;
  PlayedLearner learner(kDomain);
  auto publish = [&](std::uint64_t version) { ASSERT_TRUE(learner.publish(version)); };
  const std::string config = dir_.file("paced.yaml");
  std::ofstream(config) << "base: " << kConfig << "\nwarmup_env_steps: 0\nnum_arenas: 2\n"
                        << "service: {chunk_length: 1, env_steps_per_policy: 4, pace_stall: 3}\n";
  publish(1);
  start("actor_1", {kBin + "/actor/mact_actor", "-c", config, "--domain", std::to_string(kDomain), "--actor-id", "1"});
  ASSERT_TRUE(wait_until([&] {
    learner.take();
    return learner.received > 0;
  }, seconds(60))) << log("actor_1");
  wait_until([&] {
    learner.take();
    return false;
  }, milliseconds(1000));
  EXPECT_EQ(learner.received, 40u) << "version 1 buys 2 steps of 20 robots; actor log:\n" << log("actor_1");
  publish(2);
  wait_until([&] {
    learner.take();
    return false;
  }, milliseconds(1000));
  EXPECT_EQ(learner.received, 80u) << "version 2 buys 2 more; actor log:\n" << log("actor_1");
  // No version for pace_stall (3 s) since version 2: the actor steps on.
  EXPECT_TRUE(wait_until([&] {
    learner.take();
    return learner.received > 400;
  }, seconds(10))) << learner.received << " chunks; actor log:\n" << log("actor_1");
}

// Must-show (8): a Cyclone DDS reader (another vendor, as ROS 2 tools use)
// counts the episodes and stats the service publishes, under the plain names
// and, with service.ros2_names, the ROS 2 names.
TEST_F(ServiceTest, CycloneReaderCountsStatsAndEpisodes) {
  constexpr std::uint32_t kDomain = 65;
  learner(kDomain, {"-n", "1000000", "--ros2-names"});
  actor(kDomain, 1, {"--ros2-names"});
  const std::string count = kBin + "/tests/interop/cyclone_count";
  const std::string d = std::to_string(kDomain);
  struct Reader {
    std::string name, topic, type, count;
    bool ros2;
  };
  const std::vector<Reader> readers = {
      {"cyclone_episodes", "mact/episodes", "episode", "4", false},
      {"cyclone_ros2_episodes", "rt/mact/episodes", "episode", "4", true},
      {"cyclone_learner_stats", "mact/learner_stats", "learner_stats", "5", false},
      {"cyclone_ros2_learner_stats", "rt/mact/learner_stats", "learner_stats", "5", true},
      {"cyclone_ros2_actor_stats", "rt/mact/actor_stats", "actor_stats", "5", true},
  };
  for (const Reader& r : readers) {
    std::vector<std::string> argv = {count, "--topic", r.topic, "--type", r.type, "--domain", d,
                                     "--count", r.count, "--timeout", "90"};
    if (r.ros2) argv.push_back("--ros2");
    start(r.name, argv);
  }
  for (const Reader& r : readers) {
    ChildProcess& c = child(r.name);
    const auto status = c.wait_for_exit(seconds(120));
    ASSERT_TRUE(status) << r.name;
    EXPECT_EQ(process::exit_code(*status), 0) << r.name << ":\n" << log(r.name);
    const auto received = wait_for_log(r.name, R"(received=(\d+))", seconds(1));
    ASSERT_TRUE(received) << r.name;
    EXPECT_GE(number(*received, 1), std::stoull(r.count)) << r.name;
  }
}

// Fast DDS's statistics topics (for Fast DDS Monitor) are one environment
// switch away: FASTDDS_STATISTICS lists the topics every participant then
// publishes. Off by default: the service's processes publish none.
class WriterTopics : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  void on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant*,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override {
    std::lock_guard<std::mutex> lock(mutex_);
    topics_.insert(info.info.topicName().to_string());
  }
  int statistics_topics() {
    std::lock_guard<std::mutex> lock(mutex_);
    int n = 0;
    for (const std::string& t : topics_) n += t.rfind("_fastdds_statistics_", 0) == 0 ? 1 : 0;
    return n;
  }
  bool has(const std::string& topic) {
    std::lock_guard<std::mutex> lock(mutex_);
    return topics_.count(topic) > 0;
  }

 private:
  std::mutex mutex_;
  std::set<std::string> topics_;
};

TEST_F(ServiceTest, StatisticsTopicsAreOneSwitchAway) {
  for (const bool on : {false, true}) {
    const std::uint32_t domain = on ? 67 : 66;
    WriterTopics topics;
    dds::Participant watcher(domain, dds::kParticipantProfile, &topics);
    ProcessSpec spec;
    spec.name = on ? "learner_statistics" : "learner_plain";
    spec.argv = {kBin + "/learner/mact_learner", "-c", kConfig, "--domain", std::to_string(domain), "-o",
                 dir_.file(spec.name), "-n", "1000000"};
    if (on) spec.env = {{"FASTDDS_STATISTICS", "HISTORY_LATENCY_TOPIC;PUBLICATION_THROUGHPUT_TOPIC;DATA_COUNT_TOPIC"}};
    spec.log_path = log_path(spec.name);
    children_.emplace(spec.name, ChildProcess::start(spec));
    ASSERT_TRUE(wait_until([&] { return topics.has("mact/policy"); }, seconds(30))) << log(spec.name);
    if (on) {
      EXPECT_TRUE(wait_until([&] { return topics.statistics_topics() >= 3; }, seconds(10)))
          << topics.statistics_topics() << " statistics topics";
    } else {
      std::this_thread::sleep_for(seconds(2));
      EXPECT_EQ(topics.statistics_topics(), 0);
    }
    children_.erase(spec.name);  // stops it
  }
}

}  // namespace
}  // namespace mact
