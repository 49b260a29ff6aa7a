#include "learner/learner_service.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <deque>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <optional>

#include "common/dds/endpoint.h"
#include "common/dds/messages.h"
#include "common/dds/participant.h"
#include "common/dds/topics.h"
#include "common/nn/serialization.h"
#include "common/process/child_process.h"
#include "common/policy/learned_policy.h"
#include "common/rollout/evaluation.h"
#include "common/sim/arena.h"
#include "common/util/config_error.h"
#include "idl/betaPubSubTypes.h"
#include "idl/policyPubSubTypes.h"
#include "idl/statsPubSubTypes.h"
#include "idl/transitionsPubSubTypes.h"
#include "learner/background_job.h"
#include "learner/env_step_counter.h"
#include "learner/learner_core.h"
#include "learner/policy_selector.h"
#include "learner/rate_limiter.h"
#include "learner/stats_clock.h"
#include "learner/training_run.h"

namespace mact::learner {

namespace {

// Chunks taken from DDS, not yet in the buffer: above the high-water mark
// (service.staging_high_water) actors are asked to pause; at the maximum the
// learner stops taking.
constexpr std::size_t kStagingMax = 2048;

// The mean policy lag (versions) of the steps ingested since the last call
// (LearnerCounters' running sums); nullopt when none came.
class LagWindow {
 public:
  std::optional<double> next(const LearnerCounters& c) {
    std::optional<double> mean;
    if (c.lag_steps > steps_) mean = (c.lag_sum - sum_) / static_cast<double>(c.lag_steps - steps_);
    sum_ = c.lag_sum;
    steps_ = c.lag_steps;
    return mean;
  }

 private:
  double sum_ = 0.0;
  std::uint64_t steps_ = 0;
};

constexpr char kLearnerMagic[8] = "MACTLRN";
// 2: the networks and the buffer after the state block are checksummed by
// 8-byte words (common::ChecksumKind::kWords): the byte loop over a full
// buffer cost ~0.3 s of every checkpoint, the actors paused. Version 1
// files are refused by name (a resume file, not a shipped result).
constexpr std::uint32_t kLearnerFormatVersion = 2;

// What a service checkpoint holds besides SAC (and the buffer).
struct LearnerState {
  std::uint32_t incarnation = 0;
  std::uint64_t policy_version = 0;
  std::int64_t inserts = 0;  // rate limiter
  std::int64_t samples = 0;
  float beta = 0.0f;
  std::uint64_t beta_version = 0;
  std::int64_t env_steps = 0;
  std::int64_t next_eval = 0;
  std::int64_t checkpoints = 0;
};

void save_service_checkpoint(const std::string& path, const LearnerState& state, const LearnerCore& core,
                             bool with_buffer) {
  common::write_file_atomically(path, [&](common::BinaryWriter& w) {
    common::write_checkpoint_header(w, kLearnerMagic, kLearnerFormatVersion, core.sac().obs_dim(),
                                    core.sac().act_dim());
    w.u32(state.incarnation);
    w.u64(state.policy_version);
    w.i64(state.inserts);
    w.i64(state.samples);
    w.f32(state.beta);
    w.u64(state.beta_version);
    w.i64(state.env_steps);
    w.i64(state.next_eval);
    w.i64(state.checkpoints);
    w.u32(with_buffer ? 1 : 0);
    w.checksum();
    w.set_checksum_kind(common::ChecksumKind::kWords);
    core.sac().write_checkpoint(w);
    if (with_buffer) core.buffer().write(w);
  });
}

LearnerState load_service_checkpoint(const std::string& path, LearnerCore& core) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw common::ConfigError(path + ": cannot open learner checkpoint");
  common::BinaryReader r(in, path);
  common::read_checkpoint_header(r, kLearnerMagic, kLearnerFormatVersion, core.sac().obs_dim(),
                                 core.sac().act_dim(), "learner");
  LearnerState s;
  s.incarnation = r.u32("incarnation");
  s.policy_version = r.u64("policy_version");
  s.inserts = r.i64("inserts");
  s.samples = r.i64("samples");
  s.beta = r.f32("beta");
  s.beta_version = r.u64("beta_version");
  s.env_steps = r.i64("env_steps");
  s.next_eval = r.i64("next_eval");
  s.checkpoints = r.i64("checkpoints");
  const std::uint32_t with_buffer = r.u32("with_buffer");
  if (s.inserts < 0 || s.samples < 0 || s.env_steps < 0 || s.next_eval < 0 || s.checkpoints < 0) {
    r.fail("counters", "negative");
  }
  if (!(std::isfinite(s.beta) && s.beta >= 0.0f && s.beta <= 1.0f)) r.fail("beta", "not in [0, 1]");
  if (with_buffer > 1) r.fail("with_buffer", "not 0 or 1");
  r.checksum("state_checksum");
  r.set_checksum_kind(common::ChecksumKind::kWords);
  core.sac().read_checkpoint(r);
  if (with_buffer == 1) core.buffer().read(r);
  r.expect_end();
  return s;
}

// service.update_threads, with 0 (auto) resolved: a helper thread pays off
// only where it can run beside the caller.
int resolve_update_threads(const common::dds::ServiceConfig& sc) {
  if (sc.update_threads != 0) return sc.update_threads;
  if (!sc.update_helper_cpus.empty()) return 2;
  return process::allowed_cpus().size() >= 2 ? 2 : 1;
}

}  // namespace

std::string LearnerService::checkpoint_path(const std::string& output_dir) {
  return output_dir + "/learner_checkpoint.bin";
}

LearnerService::LearnerService(const TrainerConfig& config) : config_(config) { config_.validate(); }
LearnerService::~LearnerService() = default;

void LearnerService::run() {
  namespace dds = common::dds;
  using Clock = std::chrono::steady_clock;
  const dds::ServiceConfig& sc = config_.service;
  const common::ScenarioConfig scenario = config_.training_scenario();
  const common::Arena probe(scenario);
  const int obs_dim = probe.obs_dim();
  const int agents = probe.num_agents();
  constexpr int kAct = common::Arena::kActionDim;

  LearnerCore core(config_.learner_core_config(), probe.obs_spec(), obs_dim, kAct, common::derive_seed(config_.seed, 2));
  const int update_threads = resolve_update_threads(sc);
  if (update_threads == 2) {
    const std::string refused = core.sac().set_update_threads(2, sc.update_helper_cpus);
    if (!refused.empty()) {
      spdlog::warn("learner: the update's helper thread runs unpinned: CPUs {{{}}} refused: {}",
                   process::cpu_list(sc.update_helper_cpus), refused);
    }
  }
  spdlog::info("learner: {} thread(s) per update{}", update_threads,
               update_threads == 2 && !sc.update_helper_cpus.empty()
                   ? ", the helper on CPUs {" + process::cpu_list(sc.update_helper_cpus) + "}"
                   : std::string());
  common::Rng rng(common::derive_seed(config_.seed, 4));
  // The limiter counts env steps (steps of one arena, EnvStepCounter), as the
  // in-process trainer does: updates_per_env_step updates per arena step
  // whatever number of its robots are still active.
  RateLimiterConfig limiter_config;
  limiter_config.samples_per_insert = config_.updates_per_env_step;
  limiter_config.min_size_to_sample = std::max<std::int64_t>(1, (config_.learning_starts + agents - 1) / agents);
  limiter_config.error_buffer = sc.rate_error_buffer;
  RateLimiter limiter(limiter_config);

  std::filesystem::create_directories(config_.output_dir);
  const std::string ckpt = checkpoint_path(config_.output_dir);
  LearnerState state;
  const bool resume = std::filesystem::exists(ckpt);
  if (resume) {
    state = load_service_checkpoint(ckpt, core);
    ++state.incarnation;
    // Versions above any published after that checkpoint (at most one per
    // policy_every updates until the next checkpoint).
    state.policy_version += static_cast<std::uint64_t>(sc.checkpoint_every / sc.policy_every) + 2;
    // The limiter counts env steps; `inserts` stays the transitions count
    // (what a checkpoint of any earlier build holds there too).
    limiter.restore(state.env_steps, state.samples);
    if (state.beta > 0.0f) core.set_beta(state.beta);
    spdlog::info("learner: resumed from {} (incarnation {}, {} updates, {} env steps, buffer {}), next version {}",
                 ckpt, state.incarnation, core.updates(), state.env_steps, core.buffer().size(),
                 state.policy_version + 1);
  } else if (!config_.init_checkpoint.empty()) {
    core.sac().load_checkpoint(config_.init_checkpoint);
    spdlog::info("learner: starting from {} ({} earlier updates)", config_.init_checkpoint, core.updates());
  }
  std::int64_t transitions_inserted = state.inserts;  // what the buffers took (stats, checkpoint)
  EnvStepCounter env_step_counter;
  core.set_policy_version(state.policy_version);

  TrainingRun run(config_.output_dir, config_.eval_episodes, config_.seed, 1, config_.progress_seconds, resume);
  run.start_counts(state.env_steps, core.updates());
  PolicySelector selector(config_.select_policy, config_.output_dir, resume);

  dds::Participant participant(sc.domain);
  dds::Reader<mact::msg::TransitionBatchPubSubType> chunk_reader(
      participant, dds::topic_name(sc.topic_prefix, dds::kTransitionsTopic), dds::kTransitionsQos.reader);
  dds::Reader<mact::msg::BetaPubSubType> beta_reader(
      participant, dds::topic_name(sc.topic_prefix, dds::kBetaTopic), dds::kBetaQos.reader);
  dds::Writer<mact::msg::PolicyPubSubType> policy_writer(
      participant, dds::topic_name(sc.topic_prefix, dds::kPolicyTopic), dds::kPolicyQos.writer);
  dds::TopicWriter<mact::msg::LearnerStatsPubSubType> stats_writer(
      participant, sc.topic_prefix, dds::kLearnerStatsTopic, dds::kStatsQos.writer, sc.ros2_names);

  mact::msg::TransitionBatch batch_msg;
  std::deque<common::TransitionChunk> staging;
  // Actor id -> the newest incarnation whose chunks this process accepted:
  // each actor's first accepted chunk and each restart are logged once.
  std::map<std::uint32_t, std::uint32_t> actor_incarnations;
  mact::msg::Policy policy_msg;
  mact::msg::Beta beta_msg;
  mact::msg::LearnerStats stats_msg;
  std::array<std::uint64_t, common::kNumChunkStatus> dropped{};

  const auto start = Clock::now();
  StatsClock stats_clock(sc.stats_period, sc.update_count_period, start);
  std::int64_t last_stats_updates = core.updates();
  auto last_beta_change = start;
  bool have_beta = state.beta_version > 0;
  bool inserts_waiting = false;
  bool updates_waiting = false;
  auto first_accept = start;
  auto last_accept = start;
  float last_energy = 0.0f;

  auto publish_policy = [&] {
    dds::to_msg(core.sac().policy(), core.next_policy_version(), static_cast<std::uint64_t>(core.updates()),
                policy_msg);
    policy_writer.write(policy_msg);
    ++counters_.policies_published;
  };
  auto checkpoint = [&] {
    state.policy_version = core.policy_version();
    state.inserts = transitions_inserted;
    state.samples = limiter.samples();
    state.beta = core.beta();
    ++state.checkpoints;
    save_service_checkpoint(ckpt, state, core, sc.checkpoint_buffer);
    ++counters_.checkpoints_written;
  };
  std::int64_t last_eval_env_steps = -1;
  // The evaluation and the validation episodes run on a copy of the policy;
  // the SAC state of the moment goes to a file the selector keeps as
  // checkpoint_best.bin if it chooses the candidate. Beside the updates
  // (service.background_evaluation) on the job's thread, else here in the
  // loop. Declared after run and selector, which its jobs use: it is
  // destroyed (waiting for the job in hand) before them.
  std::optional<BackgroundJob> background;
  if (sc.background_evaluation != dds::BackgroundEvaluation::kOff) {
    background.emplace(sc.background_evaluation == dds::BackgroundEvaluation::kIdle);
    spdlog::info("learner: evaluations run beside the updates, on a thread of their own{}",
                 background->idle() ? " at idle priority"
                 : sc.background_evaluation == dds::BackgroundEvaluation::kIdle
                     ? " (SCHED_IDLE was refused: at normal priority)"
                     : "");
  }
  {
    // A learner killed during an evaluation leaves its snapshot's state file.
    std::error_code ignored;
    for (const auto& entry : std::filesystem::directory_iterator(config_.output_dir, ignored)) {
      const std::string name = entry.path().filename().string();
      if (name.rfind(".checkpoint_candidate_", 0) == 0) std::filesystem::remove(entry.path(), ignored);
    }
  }
  auto evaluate_now = [&] {
    last_eval_env_steps = state.env_steps;
    const double beta = config_.algorithm == Algorithm::kMact ? core.beta() : 0.0;
    const float energy = last_energy;
    const double alpha = core.sac().alpha();
    const double lag = core.mean_policy_lag();
    const std::int64_t env_steps = state.env_steps;
    const std::int64_t updates = core.updates();
    auto policy = std::make_shared<const common::GaussianPolicy>(core.sac().policy());
    // In the loop the point's wall_seconds is when the evaluation ends, as before.
    const double wall_seconds = background ? run.seconds() : -1.0;
    std::string sac_state;
    if (selector.enabled()) {
      sac_state = fmt::format("{}/.checkpoint_candidate_{}.bin", config_.output_dir, env_steps);
      core.sac().save_checkpoint(sac_state);
    }
    auto job = [&run, &selector, scenario = config_.scenario, name = to_string(config_.algorithm), policy,
                sac_state, wall_seconds, beta, energy, alpha, lag, env_steps, updates] {
      common::GaussianMeanPolicy snapshot(*policy, name);
      CurvePoint p = run.evaluate(scenario, snapshot, env_steps, updates, wall_seconds);
      p.beta = beta;
      p.energy = energy;
      p.alpha = alpha;
      SelectionCandidate c;
      if (!sac_state.empty()) c = selector.consider_snapshot(scenario, snapshot, *policy, sac_state, env_steps, updates);
      run.record(p, fmt::format("beta {:.3f}  lag {:.1f}{}", beta, lag, PolicySelector::describe(c)), {});
    };
    if (background) {
      background->run(std::move(job));
    } else {
      job();
    }
  };
  // periodic: the stats_period sample, which also starts a new window;
  // otherwise an extra sample (the actors' pause flag changed), with
  // the last window's rate and policy lag (versions behind of the steps taken
  // in it; the window before when none came).
  float stats_updates_per_second = 0.0f;
  float stats_policy_lag = 0.0f;
  LagWindow stats_lag;
  auto publish_stats = [&](Clock::time_point now, bool periodic) {
    if (periodic) {
      const double dt = stats_clock.window_seconds();  // the window this sample closes
      stats_updates_per_second = dt > 0 ? static_cast<float>(static_cast<double>(core.updates() - last_stats_updates) / dt)
                                  : 0.0f;
      last_stats_updates = core.updates();
      if (const std::optional<double> lag = stats_lag.next(core.counters())) stats_policy_lag = static_cast<float>(*lag);
    }
    const common::BufferCounters& b = core.buffer().counters();
    const LearnerCounters& l = core.counters();
    stats_msg.policy_version(core.policy_version());
    stats_msg.updates(static_cast<std::uint64_t>(core.updates()));
    stats_msg.updates_per_second(stats_updates_per_second);
    stats_msg.critic_loss(core.last_stats().critic_loss);
    stats_msg.actor_loss(core.last_stats().actor_loss);
    stats_msg.alpha(core.sac().alpha());
    stats_msg.alpha_loss(0.0f);
    stats_msg.beta(core.beta());
    stats_msg.buffer_transitions(static_cast<std::uint64_t>(core.buffer().size()));
    stats_msg.buffer_agents(static_cast<std::uint32_t>(core.buffer().num_segments()));
    stats_msg.transitions_received(l.transitions_received);
    stats_msg.transitions_dropped(b.steps_dropped);
    stats_msg.policy_lag(stats_policy_lag);
    stats_msg.stamp_ns(dds::now_ns());
    stats_msg.incarnation(state.incarnation);
    stats_msg.beta_version(state.beta_version);
    stats_msg.beta_age_seconds(have_beta ? static_cast<float>(std::chrono::duration<double>(now - last_beta_change).count()) : -1.0f);
    stats_msg.mean_q(core.last_stats().mean_q);
    stats_msg.entropy(core.last_stats().entropy);
    stats_msg.updates_per_transition(
        transitions_inserted > 0 ? static_cast<float>(static_cast<double>(limiter.samples()) /
                                                      static_cast<double>(transitions_inserted))
                                 : 0.0f);
    stats_msg.updates_waiting(updates_waiting);
    stats_msg.inserts_waiting(inserts_waiting);
    stats_msg.chunks_received(l.chunks_received + counters_.chunks_undecodable);
    using CS = common::ChunkStatus;
    auto d = [&](CS s) { return b.dropped[static_cast<std::size_t>(s)]; };
    stats_msg.dropped_bad_dims(d(CS::kBadDims) + dropped[static_cast<std::size_t>(CS::kBadDims)]);
    stats_msg.dropped_bad_size(d(CS::kBadSize) + dropped[static_cast<std::size_t>(CS::kBadSize)]);
    stats_msg.dropped_non_finite(d(CS::kNonFinite));
    stats_msg.dropped_bad_terminal(d(CS::kBadTerminal));
    stats_msg.dropped_out_of_order(d(CS::kOutOfOrder));
    stats_msg.dropped_too_large(d(CS::kTooLarge));
    stats_msg.dropped_stale(l.dropped_stale);
    stats_msg.dropped_bad_version(l.dropped_bad_version);
    stats_msg.gaps(b.gaps);
    stats_msg.checkpoints_written(counters_.checkpoints_written);
    stats_writer.write(stats_msg);
  };

  spdlog::info("learner: {} on {}-agent arenas, obs dim {}, budget {} env steps, {} updates per env step, domain {}",
               to_string(config_.algorithm), agents, obs_dim, config_.env_steps, limiter_config.samples_per_insert,
               sc.domain);
  publish_policy();  // actors explore with it after their warm-up; late joiners get the newest at once

  // Takes the samples DDS holds into staging, whole (a sample is one actor's
  // chunks of one step), until `max` chunks are taken; decoded, undecodable
  // chunks counted and dropped. Returns how many chunks it took.
  std::size_t staging_peak = 0;  // most chunks staging held at once
  // Chunks staging held when one went into the buffer (itself included),
  // summed over the ingests (counters_.chunks_received counts them).
  double staging_at_ingest_sum = 0.0;
  auto take_chunks = [&](std::size_t max) {
    std::size_t taken = 0;
    while (taken < max && staging.size() < kStagingMax && chunk_reader.take(batch_msg)) {
      const dds::BatchDecode decoded = dds::from_msg(batch_msg, staging);
      taken += decoded.accepted + decoded.bad_dims + decoded.bad_size;
      counters_.chunks_undecodable += decoded.bad_dims + decoded.bad_size;
      dropped[static_cast<std::size_t>(common::ChunkStatus::kBadDims)] += decoded.bad_dims;
      dropped[static_cast<std::size_t>(common::ChunkStatus::kBadSize)] += decoded.bad_size;
    }
    staging_peak = std::max(staging_peak, staging.size());
    return taken;
  };
  // Staging's first chunk into the buffer (or its drop counters).
  auto ingest_front = [&] {
    const common::TransitionChunk& chunk = staging.front();
    staging_at_ingest_sum += static_cast<double>(staging.size());
    ++counters_.chunks_received;
    const std::uint64_t incarnations_before = core.buffer().counters().new_incarnations;
    if (core.ingest(chunk) == IngestStatus::kAccepted) {
      // A restart is a higher incarnation than the one this process took in
      // before, or, for an actor first seen since a resume, one the
      // checkpoint's buffer knows an older incarnation of.
      const auto [known, first] = actor_incarnations.try_emplace(chunk.actor_id, chunk.incarnation);
      if (first && core.buffer().counters().new_incarnations == incarnations_before) {
        spdlog::info("learner: first chunk from actor {} (incarnation {})", chunk.actor_id, chunk.incarnation);
      } else if (first || chunk.incarnation > known->second) {
        known->second = chunk.incarnation;
        spdlog::info("learner: actor {} restarted (incarnation {}): its agents start new sequences",
                     chunk.actor_id, chunk.incarnation);
      }
      if (counters_.chunks_accepted == 0) first_accept = Clock::now();
      last_accept = Clock::now();
      ++counters_.chunks_accepted;
      transitions_inserted += chunk.steps();
      const std::int64_t added = env_step_counter.add(chunk);
      limiter.inserted(added);
      state.env_steps += added;
    }
    staging.pop_front();
  };

  // Actors pause while staging is above its high-water mark
  // (mact/learner_stats.inserts_waiting); they are told at once.
  auto set_inserts_waiting = [&](bool waiting) {
    if (waiting == inserts_waiting) return;
    inserts_waiting = waiting;
    publish_stats(Clock::now(), false);
  };
  // Takes what DDS holds into staging (up to 256 chunks a call), so that the
  // reader's history never sits full (Fast DDS scans a full history on every
  // re-sent sample: docs/BENCHMARKS.md); the rate limiter gates staging -> buffer;
  // then pauses or resumes the actors (hysteresis: pause above the high-water
  // mark, go on below half of it). At kStagingMax the learner stops taking
  // and DDS's own backpressure holds the actors. Runs between any two
  // updates: free-running actors step several times faster than the
  // learner, and a learner that looked at staging once per 16 updates let it
  // run to ~900 chunks past a mark of 4, each ~one update of policy lag.
  auto pump = [&] {
    const std::size_t taken = take_chunks(256);
    while (!staging.empty() && limiter.can_insert()) ingest_front();
    const auto high_water = static_cast<std::size_t>(sc.staging_high_water);
    if (staging.size() > high_water) set_inserts_waiting(true);
    if (staging.size() < (high_water + 1) / 2) set_inserts_waiting(false);
    return taken;
  };

  LagWindow progress_lag;
  while (!stop_.load() && state.env_steps < config_.env_steps) {
    while (beta_reader.take(beta_msg)) {
      const double beta = beta_msg.mixup_beta();
      if (!(std::isfinite(beta) && beta > 0.0 && beta <= 1.0)) {
        ++counters_.betas_refused;
        continue;
      }
      if (core.adapts_beta()) core.set_beta(static_cast<float>(beta));
      state.beta_version = beta_msg.version();
      last_energy = static_cast<float>(beta_msg.measured_energy());
      last_beta_change = Clock::now();
      have_beta = true;
      ++counters_.betas_applied;
    }

    const std::size_t taken = pump();
    int updated = 0;
    updates_waiting = !limiter.can_update() && core.can_update();
    while (updated < 16 && limiter.can_update() && core.can_update()) {
      core.update(rng);
      limiter.updated();
      ++updated;
      if (core.updates() % sc.policy_every == 0) publish_policy();
      if (core.updates() % sc.checkpoint_every == 0) {
        // As for an evaluation: the actors wait while the learner writes.
        set_inserts_waiting(true);
        checkpoint();
      }
      pump();
    }
    if (taken == 0 && updated == 0) chunk_reader.wait_for_data(std::chrono::milliseconds(1));

    if (state.env_steps >= state.next_eval) {
      // In the loop (no background evaluation), no chunk is taken while the
      // learner evaluates: the actors pause rather than pile up steps that
      // would then wait behind the others.
      if (!background) set_inserts_waiting(true);
      evaluate_now();
      state.next_eval += config_.eval_every;
    }
    const auto now = Clock::now();
    const StatsClock::Due stats_due = stats_clock.next(now);
    if (stats_due != StatsClock::Due::kNone) publish_stats(now, stats_due == StatsClock::Due::kPeriodic);
    double steps_per_second = 0.0;
    double updates_per_second = 0.0;
    if (run.progress_due(state.env_steps, core.updates(), steps_per_second, updates_per_second)) {
      // The policy lag of the chunks taken since the last line, and since the start.
      const double window_lag = progress_lag.next(core.counters()).value_or(0.0);
      spdlog::info("{:>9} env steps ({:4.1f}%)  {:6.0f} env steps/s  {:5.0f} updates/s  buffer {}  q {:.2f}  "
                   "alpha {:.4f}  beta {:.3f}  lag {:.1f} (mean {:.1f})  ratio {:.3f}{}{}",
                   state.env_steps, 100.0 * static_cast<double>(state.env_steps) / static_cast<double>(config_.env_steps),
                   steps_per_second, updates_per_second, core.buffer().size(), core.last_stats().mean_q,
                   core.sac().alpha(), core.beta(), window_lag, core.mean_policy_lag(), limiter.ratio(),
                   inserts_waiting ? "  (actors wait)" : "", updates_waiting ? "  (updates wait)" : "");
    }
  }
  if (!stop_.load()) {
    // The budget is reached at an arena step's first chunk: the chunks of the
    // other robots for the steps already counted are still on their way.
    // Take them (nothing an actor sent for counted steps is lost), never a
    // chunk with new steps; at most 1 s, until 100 ms pass without one.
    const auto deadline = Clock::now() + std::chrono::seconds(1);
    auto last_taken = Clock::now();
    while (Clock::now() < deadline && Clock::now() - last_taken < std::chrono::milliseconds(100)) {
      if (staging.empty() && take_chunks(1) == 0) {
        chunk_reader.wait_for_data(std::chrono::milliseconds(5));
        continue;
      }
      if (staging.empty()) continue;
      if (env_step_counter.would_add(staging.front()) > 0) break;
      ingest_front();
      last_taken = Clock::now();
    }
  }
  if (last_eval_env_steps != state.env_steps) evaluate_now();
  if (background) {
    background->wait();
    spdlog::info("learner: {} evaluations beside the updates; the loop waited {:.1f} s for one to finish",
                 background->finished(), background->waited_seconds());
  }
  publish_policy();
  checkpoint();
  selector.write_final(core.sac().policy());
  core.sac().save_checkpoint(config_.output_dir + "/checkpoint.bin");
  const auto final_stats = Clock::now();
  stats_clock.close_window(final_stats);
  publish_stats(final_stats, true);
  policy_writer.wait_for_acknowledgments(std::chrono::seconds(1));
  const common::BufferCounters& b = core.buffer().counters();
  const double ingest_seconds = std::chrono::duration<double>(last_accept - first_accept).count();
  if (ingest_seconds > 0) {
    spdlog::info("learner: ingest: {} transitions in {:.2f} s from the first accepted chunk to the last = {:.0f} "
                 "transitions/s", b.steps_accepted, ingest_seconds,
                 static_cast<double>(b.steps_accepted) / ingest_seconds);
  }
  if (core.sac().update_threads() == 2) {
    const auto [on_helper, taken_back] = core.sac().helper_jobs();
    spdlog::info("learner: update helper: {} jobs on the helper thread, {} taken back by the learner's own "
                 "(the helper was not running yet: a busy CPU)", on_helper, taken_back);
  }
  spdlog::info("learner: done: {} env steps, {} updates, {} chunks accepted of {} ({} undecodable, {} refused by "
               "the buffer, {} stale, {} bad version), {} gaps, policy version {}, {:.0f} s; wrote {}/curve.csv, "
               "policy.bin, checkpoint.bin, learner_checkpoint.bin; {} betas applied, {} new actor incarnations; "
               "policy lag {:.1f} versions (mean, {:.0f} updates); staging peak {} chunks (high-water mark {}), "
               "{:.0f} on the mean at an ingest",
               state.env_steps, core.updates(), counters_.chunks_accepted,
               counters_.chunks_received + counters_.chunks_undecodable, counters_.chunks_undecodable,
               b.dropped_total(), core.counters().dropped_stale, core.counters().dropped_bad_version, b.gaps,
               core.policy_version(), run.seconds(), config_.output_dir, counters_.betas_applied,
               b.new_incarnations, core.mean_policy_lag(), core.mean_policy_lag() * sc.policy_every, staging_peak,
               sc.staging_high_water,
               counters_.chunks_received == 0
                   ? 0.0
                   : staging_at_ingest_sum / static_cast<double>(counters_.chunks_received));
}

}  // namespace mact::learner
