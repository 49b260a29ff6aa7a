#include "discriminator/discriminator_service.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include "common/dds/endpoint.h"
#include "common/dds/messages.h"
#include "common/dds/participant.h"
#include "common/dds/topics.h"
#include "common/energy/discriminator_core.h"
#include "common/replay/continuous_buffer.h"
#include "common/sim/arena.h"
#include "common/util/config_error.h"
#include "common/util/yaml_fields.h"
#include "idl/betaPubSubTypes.h"
#include "idl/statsPubSubTypes.h"
#include "idl/transitionsPubSubTypes.h"

namespace mact::discriminator {

void DiscriminatorServiceConfig::validate() const {
  const std::string c = "discriminator";
  scenario.validate();
  energy.validate();
  solver.validate();
  service.validate();
  common::require(buffer_capacity >= 2, c, "buffer_capacity", static_cast<double>(buffer_capacity), ">= 2");
  common::require(learning_starts >= 1, c, "learning_starts", static_cast<double>(learning_starts), ">= 1");
  common::require(pairs_per_step >= 1, c, "sac.batch_size", pairs_per_step, ">= 1");
  common::require(discriminator_every >= 1, c, "discriminator_every", discriminator_every, ">= 1");
  common::require(max_seconds >= 0.0, c, "max_seconds", max_seconds, ">= 0");
  common::require(progress_seconds > 0.0, c, "progress_seconds", progress_seconds, "> 0");
}

DiscriminatorServiceConfig load_discriminator_config(const std::string& path) {
  DiscriminatorServiceConfig config;
  const YAML::Node root = common::load_yaml_file(path);
  common::FieldReader reader(root, path);
  std::string scenario_path = "deploy/configs/scenario_10.yaml";
  std::string algorithm = "mact";
  reader.read("scenario", scenario_path);
  reader.read("algorithm", algorithm);
  reader.read("seed", config.seed);
  reader.read("buffer_capacity", config.buffer_capacity);
  reader.read("learning_starts", config.learning_starts);
  reader.read("discriminator_every", config.discriminator_every);
  reader.read("progress_seconds", config.progress_seconds);
  {
    common::FieldReader sac = reader.child("sac");
    sac.read("batch_size", config.pairs_per_step);
  }
  float initial_beta = 1.0f;
  bool mixup_enabled = true;
  {
    common::FieldReader mixup = reader.child("mixup");
    mixup.read("initial_beta", initial_beta);
    mixup.read("adapt_beta", config.adapt_beta);
    mixup.read("enabled", mixup_enabled);
  }
  common::read_discriminator_sections(reader, config.energy, config.solver);
  config.service = common::dds::read_service_config(reader);
  common::dds::mark_trainer_keys(reader);
  reader.finish();
  if (algorithm != "mact" && algorithm != "sac") {
    throw common::ConfigError(path + ".algorithm = '" + algorithm + "': must be sac or mact");
  }
  config.adapt_beta = config.adapt_beta && mixup_enabled && algorithm == "mact";
  config.solver.initial_beta = std::max(initial_beta, config.solver.beta_min);
  config.scenario = common::load_scenario_config(scenario_path);
  config.validate();
  return config;
}

void StepBudget::observe(std::uint64_t learner_updates) {
  if (!started_) {
    started_ = true;
    first_ = learner_updates;
  }
  newest_ = std::max(newest_, learner_updates);
}

bool StepBudget::due(std::int64_t steps_taken) const { return steps_taken >= 0 && behind(steps_taken) > 0; }

std::int64_t StepBudget::steps_due() const {
  return static_cast<std::int64_t>((updates_seen() + every_ - 1) / every_);
}

std::int64_t StepBudget::behind(std::int64_t steps_taken) const {
  return std::max<std::int64_t>(0, steps_due() - std::max<std::int64_t>(0, steps_taken));
}

DiscriminatorService::DiscriminatorService(const DiscriminatorServiceConfig& config) : config_(config) {
  config_.validate();
}

void DiscriminatorService::run() {
  namespace dds = common::dds;
  using Clock = std::chrono::steady_clock;
  const dds::ServiceConfig& sc = config_.service;
  const common::Arena probe(config_.scenario);
  constexpr int kAct = common::Arena::kActionDim;
  common::ContinuousBufferConfig buffer_config;
  buffer_config.capacity = config_.buffer_capacity;
  buffer_config.obs_dim = probe.obs_dim();
  buffer_config.act_dim = kAct;
  common::ContinuousTransitionBuffer buffer(buffer_config);
  common::Rng init_rng(common::derive_seed(config_.seed, 3));
  common::Rng rng(common::derive_seed(config_.seed, 5));
  common::DiscriminatorCore core(config_.energy, config_.solver, probe.obs_dim(), kAct, config_.pairs_per_step, init_rng);

  dds::Participant participant(sc.domain);
  dds::Reader<mact::msg::TransitionBatchPubSubType> chunk_reader(
      participant, dds::topic_name(sc.topic_prefix, dds::kTransitionsTopic), dds::kTransitionsQos.reader);
  dds::Reader<mact::msg::LearnerStatsPubSubType> stats_reader(
      participant, dds::topic_name(sc.topic_prefix, dds::kLearnerStatsTopic), dds::kStatsQos.reader);
  dds::Writer<mact::msg::BetaPubSubType> beta_writer(
      participant, dds::topic_name(sc.topic_prefix, dds::kBetaTopic), dds::kBetaQos.writer);

  mact::msg::TransitionBatch batch_msg;
  std::vector<common::TransitionChunk> chunks;
  mact::msg::LearnerStats stats_msg;
  mact::msg::Beta beta_msg;
  StepBudget budget(config_.discriminator_every);
  std::uint64_t undecodable = 0;
  const auto start = Clock::now();
  auto last_beta = start - std::chrono::hours(1);
  auto last_step = start;
  const auto min_step_interval = std::chrono::duration<double>(1.0 / sc.discriminator_steps_per_second);
  const auto progress_period = std::chrono::duration<double>(config_.progress_seconds);
  auto last_progress = start;
  std::int64_t last_progress_steps = 0;

  spdlog::info("discriminator: tolerance {}, beta starts at {}, {}, domain {}",
               config_.solver.relative()
                   ? fmt::format("M = {} x E[energy] of uniform mixes (relative)", config_.solver.relative_tolerance)
                   : fmt::format("M = {}", config_.solver.tolerance),
               core.beta(), config_.adapt_beta ? "adapting" : "fixed (plain SAC or adapt_beta off)", sc.domain);
  while (!stop_.load()) {
    const auto now = Clock::now();
    if (config_.max_seconds > 0 && std::chrono::duration<double>(now - start).count() >= config_.max_seconds) break;
    std::size_t taken = 0;
    while (taken < 256 && chunk_reader.take(batch_msg)) {
      chunks.clear();
      const dds::BatchDecode decoded = dds::from_msg(batch_msg, chunks);
      taken += chunks.size() + decoded.bad_dims + decoded.bad_size;
      undecodable += decoded.bad_dims + decoded.bad_size;
      for (const common::TransitionChunk& chunk : chunks) buffer.add_chunk(chunk);
    }
    while (stats_reader.take(stats_msg)) budget.observe(stats_msg.updates());
    bool stepped = false;
    if (config_.adapt_beta && buffer.size() >= config_.learning_starts && buffer.num_pairs() > 0 &&
        budget.due(core.steps()) && now - last_step >= min_step_interval) {
      core.step(buffer, rng);
      last_step = now;
      stepped = true;
    }
    if (now - last_beta >= std::chrono::duration<double>(sc.beta_period)) {
      beta_msg.version(++published_);
      beta_msg.mixup_beta(core.beta());
      beta_msg.measured_energy(core.last_energy());
      beta_msg.tolerance(core.tolerance());  // M, or rho * E_1 of the last step
      beta_msg.discriminator_step(static_cast<std::uint64_t>(core.steps()));
      beta_msg.stamp_ns(dds::now_ns());
      // With beta fixed no step is ever due (the monitor shows no backlog).
      beta_msg.steps_due(config_.adapt_beta ? static_cast<std::uint64_t>(budget.steps_due()) : 0);
      beta_writer.write(beta_msg);
      last_beta = now;
    }
    if (now - last_progress >= progress_period) {
      // "behind": the steps the learner's updates call for and not taken yet (the
      // discriminator runs on idle CPU time in the shipped cluster: does it keep up?).
      const double since_progress = std::chrono::duration<double>(now - last_progress).count();
      spdlog::info("discriminator: {} steps ({:.0f}/s) for {} learner updates, {} behind, beta {:.4f}, energy {:.3e}, "
                   "buffer {}",
                   core.steps(), static_cast<double>(core.steps() - last_progress_steps) / since_progress,
                   budget.updates_seen(), budget.behind(core.steps()), core.beta(), core.last_energy(), buffer.size());
      last_progress = now;
      last_progress_steps = core.steps();
    }
    if (taken == 0 && !stepped) chunk_reader.wait_for_data(std::chrono::milliseconds(2));
  }
  spdlog::info("discriminator: stopped after {} steps for {} learner updates, {} betas published (beta {:.4f}, "
               "energy {:.3e}), buffer {}, {} undecodable chunks, {} gaps",
               core.steps(), budget.updates_seen(), published_, core.beta(), core.last_energy(), buffer.size(),
               undecodable, buffer.counters().gaps);
}

}  // namespace mact::discriminator
