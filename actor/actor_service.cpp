#include "actor/actor_service.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <deque>
#include <memory>
#include <optional>
#include <thread>

#include "actor/step_pacer.h"
#include "common/dds/endpoint.h"
#include "common/dds/messages.h"
#include "common/dds/participant.h"
#include "common/dds/topics.h"
#include "common/util/config_error.h"
#include "common/util/percentile.h"
#include "common/util/yaml_fields.h"
#include "idl/episodePubSubTypes.h"
#include "idl/policyPubSubTypes.h"
#include "idl/statsPubSubTypes.h"
#include "idl/transitionsPubSubTypes.h"

namespace mact::actor {

namespace {
// Chunks held while the learner cannot take them, before stepping waits:
// three bursts of 40 chunks (a 4-arena actor of 10 agents ends 40 chunks in one step), ~1.4 MB.
constexpr std::size_t kMaxPendingChunks = 128;
// Chunks per mact/transitions sample: what the arenas end in one step travels
// as one sample (a 4-arena actor of 10 agents: 40 chunks, ~0.5 MB at chunk
// length 50), up to this many; more are split over several samples.
constexpr std::size_t kMaxSampleChunks = 64;
}  // namespace

void ActorServiceConfig::validate() const {
  scenario.validate();
  rollout.validate();
  service.validate();
  common::require(warmup_env_steps >= 0, "actor", "warmup_env_steps", static_cast<double>(warmup_env_steps),
                  ">= 0");
  common::require(max_env_steps >= 0, "actor", "max_env_steps", static_cast<double>(max_env_steps), ">= 0");
  common::require(num_arenas >= 1, "actor", "num_arenas", num_arenas, ">= 1");
}

std::int64_t ActorServiceConfig::warmup_steps() const {
  return static_cast<std::int64_t>(std::llround(static_cast<double>(warmup_env_steps) * rollout.num_arenas /
                                                static_cast<double>(num_arenas)));
}

ActorServiceConfig load_actor_config(const std::string& path) {
  ActorServiceConfig config;
  const YAML::Node root = common::load_yaml_file(path);
  common::FieldReader reader(root, path);
  reader.read("scenario", config.scenario_path);
  std::string arrival_mode = "continue";
  reader.read("train_arrival_mode", arrival_mode);
  reader.read("seed", config.base_seed);
  reader.read("num_arenas", config.rollout.num_arenas);
  config.num_arenas = config.rollout.num_arenas;
  reader.read("warmup_env_steps", config.warmup_env_steps);
  config.service = common::dds::read_service_config(reader);
  common::dds::mark_trainer_keys(reader);
  reader.finish();
  config.scenario = common::load_scenario_config(config.scenario_path);
  config.scenario.episode.arrival_mode = common::parse_arrival_mode(arrival_mode, path + ".train_arrival_mode");
  config.rollout.chunk_length = config.service.chunk_length;
  config.validate();
  return config;
}

ActorService::ActorService(const ActorServiceConfig& config) : config_(config) { config_.validate(); }
ActorService::~ActorService() = default;

void ActorService::run() {
  namespace dds = common::dds;
  using Clock = std::chrono::steady_clock;
  const dds::ServiceConfig& sc = config_.service;
  common::RolloutConfig rollout_config = config_.rollout;
  rollout_config.seed = common::derive_seed(common::derive_seed(config_.base_seed, 1000 + rollout_config.actor_id),
                                            rollout_config.incarnation);
  common::Rollout rollout(config_.scenario, rollout_config);
  common::Rng rng(common::derive_seed(rollout_config.seed, 7));

  dds::Participant participant(sc.domain);
  dds::Writer<mact::msg::TransitionBatchPubSubType> chunk_writer(
      participant, dds::topic_name(sc.topic_prefix, dds::kTransitionsTopic), dds::kTransitionsQos.writer);
  dds::TopicWriter<mact::msg::EpisodePubSubType> episode_writer(participant, sc.topic_prefix, dds::kEpisodesTopic,
                                                                 dds::kEpisodesQos.writer, sc.ros2_names);
  dds::TopicWriter<mact::msg::ActorStatsPubSubType> stats_writer(participant, sc.topic_prefix, dds::kActorStatsTopic,
                                                                   dds::kStatsQos.writer, sc.ros2_names);
  dds::Reader<mact::msg::PolicyPubSubType> policy_reader(
      participant, dds::topic_name(sc.topic_prefix, dds::kPolicyTopic), dds::kPolicyQos.reader);
  dds::Reader<mact::msg::LearnerStatsPubSubType> learner_stats_reader(
      participant, dds::topic_name(sc.topic_prefix, dds::kLearnerStatsTopic), dds::kStatsQos.reader);

  const std::int64_t warmup_steps = config_.warmup_steps();
  spdlog::info("actor {} (incarnation {}): {} arenas x {} agents, chunks of {} steps, domain {}, random actions "
               "for its first {} env steps (its arenas' share of warmup_env_steps {} over {} arenas){}",
               rollout_config.actor_id, rollout_config.incarnation, rollout.num_arenas(), rollout.agents_per_arena(),
               rollout_config.chunk_length, sc.domain, warmup_steps, config_.warmup_env_steps, config_.num_arenas,
               sc.env_steps_per_policy > 0.0
                   ? fmt::format(", {} env steps per policy version", sc.env_steps_per_policy)
                   : "");

  std::optional<common::GaussianPolicy> policy;
  StepPacer pacer(sc.env_steps_per_policy, rollout.num_arenas(),
                  std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::duration<double>(sc.pace_stall)));
  std::vector<double> swap_latency_ms;
  std::uint64_t newest_seen = 0;
  mact::msg::Policy policy_msg;
  mact::msg::Episode episode_msg;
  mact::msg::ActorStats stats_msg;

  const auto start = Clock::now();
  auto last_stats = start;
  auto last_log = start;
  std::int64_t last_stats_steps = 0;

  auto take_policy = [&] {
    // Only the newest sample matters (keep-last 1); decode the last one taken.
    bool got = false;
    while (policy_reader.take(policy_msg)) got = true;
    if (!got) return;
    newest_seen = std::max(newest_seen, policy_msg.version());
    if (policy && policy_msg.version() <= counters_.policy_version) return;
    std::string why;
    std::optional<common::GaussianPolicy> received = dds::from_msg(policy_msg, rollout.obs_spec_hash(), why);
    if (received && received->obs_dim() != rollout.obs_dim()) {
      why = "input size " + std::to_string(received->obs_dim()) + " != obs dim " + std::to_string(rollout.obs_dim());
      received.reset();
    }
    if (!received || received->act_dim() != common::Arena::kActionDim) {
      ++counters_.policies_refused;
      spdlog::warn("actor {}: refused policy version {}: {}", rollout_config.actor_id, policy_msg.version(),
                   why.empty() ? "wrong action size" : why);
      return;
    }
    if (!policy) {
      spdlog::info("actor {}: first policy, version {}", rollout_config.actor_id, policy_msg.version());
    }
    policy = std::move(*received);
    counters_.policy_version = policy_msg.version();
    pacer.on_policy(Clock::now());
    // Publish-to-applied latency (both stamps from this host's system clock
    // when the learner runs here).
    swap_latency_ms.push_back(static_cast<double>(dds::now_ns() - policy_msg.stamp_ns()) * 1e-6);
    ++counters_.policies_applied;
  };

  // Samples wait here while the learner cannot take them (its history is
  // full, or no learner is matched: written then, they would reach no one).
  // Each holds the chunks ready after one step (at most kMaxSampleChunks).
  std::deque<mact::msg::TransitionBatch> pending;
  auto pending_chunks = [&] {
    std::size_t n = 0;
    for (const mact::msg::TransitionBatch& batch : pending) n += batch.chunks().size();
    return n;
  };
  // Queues the chunks of one step as one sample (or several, if very many).
  auto enqueue = [&](const std::vector<common::TransitionChunk>& chunks) {
    for (std::size_t i = 0; i < chunks.size(); ++i) {
      if (i % kMaxSampleChunks == 0) pending.emplace_back().chunks().reserve(std::min(kMaxSampleChunks, chunks.size() - i));
      dds::to_msg(chunks[i], pending.back().chunks().emplace_back());
    }
  };
  // The learner asks actors to pause while its staging is above its
  // high-water mark, and while it evaluates or writes a checkpoint
  // (mact/learner_stats.inserts_waiting, sent when it changes and in every
  // periodic sample). The pause holds as long as the learner's stats writer
  // is matched, however long it stays busy: an actor that resumed after 2 s
  // of silence (the rule until now) ran ahead of a learner writing a large
  // checkpoint, and its steps then waited behind the others. A learner gone
  // (its writer unmatched: the 3 s lease of the profiles) pauses no one; a
  // lost best-effort sample is corrected by the next periodic one.
  bool learner_paused = false;
  mact::msg::LearnerStats learner_stats_msg;
  auto learner_pausing = [&] {
    while (learner_stats_reader.take(learner_stats_msg)) learner_paused = learner_stats_msg.inserts_waiting();
    if (learner_paused && learner_stats_reader.matched_writers() == 0) learner_paused = false;
    return learner_paused;
  };
  auto learner_present = [&] {
    return !learner_pausing() && policy_reader.matched_writers() > 0 && chunk_writer.matched_readers() > 0;
  };
  auto flush = [&] {
    while (!pending.empty() && learner_present() && chunk_writer.write(pending.front())) {
      for (const mact::msg::TransitionChunk& chunk : pending.front().chunks()) {
        ++counters_.chunks_published;
        counters_.transitions_published += chunk.rewards().size();
      }
      pending.pop_front();
    }
  };

  auto publish_stats = [&](Clock::time_point now) {
    const double dt = std::chrono::duration<double>(now - last_stats).count();
    stats_msg.actor_id(rollout_config.actor_id);
    stats_msg.incarnation(rollout_config.incarnation);
    stats_msg.policy_version(counters_.policy_version);
    stats_msg.env_steps(static_cast<std::uint64_t>(counters_.env_steps));
    stats_msg.env_steps_per_second(
        dt > 0 ? static_cast<float>(static_cast<double>(counters_.env_steps - last_stats_steps) / dt) : 0.0f);
    stats_msg.episodes(counters_.episodes);
    stats_msg.episodes_succeeded(counters_.episodes_succeeded);
    stats_msg.chunks_published(counters_.chunks_published);
    stats_msg.policy_lag(static_cast<float>(newest_seen - std::min(newest_seen, counters_.policy_version)));
    stats_msg.arenas(static_cast<std::uint32_t>(rollout.num_arenas()));
    stats_msg.agents(static_cast<std::uint32_t>(rollout.total_agents()));
    stats_msg.policies_refused(counters_.policies_refused);
    stats_msg.throttled_seconds(static_cast<float>(counters_.throttled_seconds));
    stats_msg.stamp_ns(dds::now_ns());
    stats_writer.write(stats_msg);
    if (std::chrono::duration<double>(now - last_log).count() >= 10.0) {
      spdlog::info("actor {}: {} env steps ({:.0f}/s), {} chunks, policy {}, waited {:.1f} s for the learner{}",
                   rollout_config.actor_id, counters_.env_steps, stats_msg.env_steps_per_second(),
                   counters_.chunks_published, counters_.policy_version, counters_.throttled_seconds,
                   pacer.enabled() ? fmt::format(" ({:.1f} s of it paced)", counters_.paced_seconds) : "");
      last_log = now;
    }
    last_stats = now;
    last_stats_steps = counters_.env_steps;
  };

  auto stats_if_due = [&] {
    const auto now = Clock::now();
    if (std::chrono::duration<double>(now - last_stats).count() >= sc.stats_period) publish_stats(now);
  };

  // Chunks written before the learner's reader is matched would reach no one
  // (volatile durability): wait for its first policy, which it publishes as
  // soon as its transitions reader exists.
  spdlog::info("actor {}: waiting for the learner's first policy on {}", rollout_config.actor_id,
               dds::topic_name(sc.topic_prefix, dds::kPolicyTopic));
  // Every 5 s of waiting says what the actor sees: no learner matched (not
  // running, another domain or profile) or a learner matched whose policy has
  // not arrived (a transport problem worth reporting).
  const auto wait_start = Clock::now();
  auto next_wait_log = wait_start + std::chrono::seconds(5);
  while (!stop_.load() && !policy) {
    if (policy_reader.wait_for_data(std::chrono::milliseconds(100))) take_policy();
    if (!policy && Clock::now() >= next_wait_log) {
      next_wait_log += std::chrono::seconds(5);
      spdlog::warn("actor {}: no policy yet after {:.0f} s; {} policy writer(s), {} transitions reader(s) matched",
                   rollout_config.actor_id, std::chrono::duration<double>(Clock::now() - wait_start).count(),
                   policy_reader.matched_writers(), chunk_writer.matched_readers());
    }
  }
  while (!stop_.load() && chunk_writer.matched_readers() == 0) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  // Benchmark mode: one chunk per agent, built once by stepping the arenas.
  std::vector<common::TransitionChunk> templates;
  std::int64_t synthetic_round = 1;
  if (config_.synthetic) {
    while (templates.size() < static_cast<std::size_t>(rollout.total_agents())) {
      rollout.act_random(rng);
      rollout.step(0);
      for (const common::TransitionChunk& chunk : rollout.ready_chunks()) templates.push_back(chunk);
      rollout.clear_ready();
    }
    spdlog::info("actor {}: synthetic: resending {} pre-built chunks of {} steps", rollout_config.actor_id,
                 templates.size(), rollout_config.chunk_length);
  }

  while (!stop_.load()) {
    if (config_.max_env_steps > 0 && counters_.env_steps >= config_.max_env_steps) break;
    take_policy();  // between steps: a swap never happens mid-step
    flush();
    // While the learner asks for a pause, step no further either (what would
    // be stepped now would reach it only later, with a larger policy lag);
    // the benchmark's synthetic chunks only stop at kMaxPendingChunks.
    // Past its warm-up a paced actor also waits for the learner's next
    // policy version once it has taken the steps the last one bought.
    const bool paced = !config_.synthetic && counters_.env_steps >= warmup_steps &&
                       !pacer.may_step(Clock::now());
    if (pending_chunks() >= kMaxPendingChunks || (!config_.synthetic && learner_pausing()) || paced) {
      // The learner is slow (its rate limiter) or away: wait, never drop.
      // Wait 1 ms (a slot frees as soon as the learner takes a chunk), but
      // wake at once for a new policy (hot swap latency, and the pace).
      const auto t0 = Clock::now();
      if (policy_reader.wait_for_data(std::chrono::milliseconds(1))) take_policy();
      const double waited = std::chrono::duration<double>(Clock::now() - t0).count();
      counters_.throttled_seconds += waited;
      if (paced) counters_.paced_seconds += waited;
      stats_if_due();
      continue;
    }
    if (config_.synthetic) {
      // Benchmark mode: the same chunks again, as the next steps of each agent.
      for (common::TransitionChunk& t : templates) {
        t.first_step = static_cast<std::uint32_t>(synthetic_round * rollout_config.chunk_length);
        t.policy_version = counters_.policy_version;
      }
      enqueue(templates);
      ++synthetic_round;
      counters_.env_steps += static_cast<std::int64_t>(rollout.num_arenas()) * rollout_config.chunk_length;
      flush();
      stats_if_due();
      continue;
    }
    if (counters_.env_steps < warmup_steps) {
      rollout.act_random(rng);
      // The version the actor holds (0 before the first): what the learner
      // measures policy lag (and max_policy_lag) by is the time a step waited.
      rollout.step(counters_.policy_version);
    } else {
      rollout.act_sample(*policy, rng);
      rollout.step(counters_.policy_version);
      pacer.stepped();
    }
    counters_.env_steps = rollout.env_steps();
    enqueue(rollout.ready_chunks());
    flush();
    for (const common::EpisodeResult& episode : rollout.finished_episodes()) {
      ++counters_.episodes;
      if (episode.metrics.success) ++counters_.episodes_succeeded;
      episode_msg.actor_id(rollout_config.actor_id);
      episode_msg.incarnation(rollout_config.incarnation);
      episode_msg.episode_id(episode.episode_id);
      episode_msg.policy_version(episode.policy_version);
      episode_msg.evaluation(false);
      episode_msg.seed(episode.seed);
      episode_msg.agents(static_cast<std::uint32_t>(rollout.agents_per_arena()));
      episode_msg.arrived(static_cast<std::uint32_t>(episode.metrics.num_arrived));
      episode_msg.success(episode.metrics.success);
      episode_msg.collisions(static_cast<std::uint32_t>(episode.metrics.collisions));
      episode_msg.steps(static_cast<std::uint32_t>(episode.metrics.steps));
      episode_msg.mean_return(static_cast<float>(episode.metrics.mean_return));
      episode_msg.mean_path_length(static_cast<float>(episode.metrics.mean_path_length));
      episode_msg.env_steps(static_cast<std::uint64_t>(counters_.env_steps));
      episode_msg.stamp_ns(dds::now_ns());
      episode_writer.write(episode_msg);
    }
    rollout.clear_ready();
    stats_if_due();
  }
  publish_stats(Clock::now());
  // Hand over what is still pending, then let the learner acknowledge it. At
  // the end of its budget (max_env_steps) the actor waits as long as a
  // learner is there to take them (it may be pausing the actors for a while);
  // when stopped by a signal, at most 10 s.
  const bool stopped = stop_.load();
  const auto give_up = Clock::now() + std::chrono::seconds(10);
  while (!pending.empty() && (!stopped || Clock::now() < give_up)) {
    if (!stopped && stop_.load()) break;  // a signal during the hand-over
    // No learner matched (it stopped first, or is gone): nobody to hand them to.
    if (policy_reader.matched_writers() == 0 || chunk_writer.matched_readers() == 0) break;
    flush();
    if (!pending.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  if (!pending.empty()) spdlog::warn("actor {}: {} chunks not handed to a learner at exit", rollout_config.actor_id, pending_chunks());
  chunk_writer.wait_for_acknowledgments(std::chrono::seconds(2));
  episode_writer.plain().wait_for_acknowledgments(std::chrono::seconds(1));
  spdlog::info("actor {}: stopped after {} env steps, {} chunks ({} transitions), {} episodes, policy {}; "
               "waited {:.1f} s for the learner{}",
               rollout_config.actor_id, counters_.env_steps, counters_.chunks_published,
               counters_.transitions_published, counters_.episodes, counters_.policy_version,
               counters_.throttled_seconds,
               pacer.enabled() ? fmt::format(" ({:.1f} s of it paced)", counters_.paced_seconds) : "");
  if (swap_latency_ms.size() > 1) {
    // The first policy may have waited in the learner's history (transient local): not a swap.
    const std::vector<double> swaps(swap_latency_ms.begin() + 1, swap_latency_ms.end());
    spdlog::info("actor {}: policy publish -> applied: p50 {:.2f} ms, p99 {:.2f} ms, max {:.2f} ms over {} swaps",
                 rollout_config.actor_id, common::percentile(swaps, 50), common::percentile(swaps, 99),
                 common::percentile(swaps, 100), swaps.size());
  }
}

}  // namespace mact::actor
