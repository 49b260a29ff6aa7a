#include "learner/local_trainer.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <memory>
#include <random>

#include "common/check.h"
#include "common/energy/discriminator_core.h"
#include "common/policy/learned_policy.h"
#include "common/replay/continuous_buffer.h"
#include "common/rollout/evaluation.h"
#include "common/rollout/rollout.h"
#include "common/sim/arena_batch.h"
#include "common/sim/observation.h"
#include "common/util/config_error.h"
#include "common/util/yaml_fields.h"
#include "learner/learner_core.h"
#include "learner/policy_selector.h"
#include "learner/training_run.h"

namespace mact::learner {

void TrainerConfig::validate() const {
  const std::string c = "trainer";
  scenario.validate();
  common::require(env_steps > 0, c, "env_steps", static_cast<double>(env_steps), "> 0");
  common::require(num_arenas >= 1 && num_arenas <= 1024, c, "num_arenas", num_arenas, "in [1, 1024]");
  common::require(warmup_env_steps >= 0, c, "warmup_env_steps", static_cast<double>(warmup_env_steps), ">= 0");
  common::require_positive(c, "updates_per_env_step", updates_per_env_step);
  common::require(learning_starts >= sac.batch_size, c, "learning_starts",
                  static_cast<double>(learning_starts), ">= sac.batch_size");
  common::require(eval_every > 0, c, "eval_every", static_cast<double>(eval_every), "> 0");
  common::require(eval_episodes >= 1, c, "eval_episodes", eval_episodes, ">= 1");
  common::require(buffer_capacity >= learning_starts, c, "buffer_capacity",
                  static_cast<double>(buffer_capacity), ">= learning_starts");
  common::require(discriminator_every >= 1, c, "discriminator_every", discriminator_every, ">= 1");
  common::require_positive(c, "progress_seconds", progress_seconds);
  common::require(!output_dir.empty(), c, "output_dir", 0, "a non-empty path");
  sac.validate();
  mixup.validate();
  energy.validate();
  beta_solver.validate();
  select_policy.validate();
  service.validate();
}

common::ScenarioConfig TrainerConfig::training_scenario() const {
  common::ScenarioConfig training = scenario;
  training.episode.arrival_mode = train_arrival_mode;
  return training;
}

LearnerCoreConfig TrainerConfig::learner_core_config() const {
  LearnerCoreConfig l;
  l.algorithm = algorithm;
  l.buffer.capacity = buffer_capacity;
  l.sac = sac;
  l.mixup = mixup;
  // The in-process trainer's chunks all carry version 0: no lag.
  l.max_policy_lag = service.max_policy_lag;
  return l;
}

TrainerConfig load_trainer_config(const std::string& path) {
  return read_trainer_config(common::load_yaml_file(path), path);
}

TrainerConfig read_trainer_config(const YAML::Node& root, const std::string& path) {
  if (root.IsMap() && root["stages"]) {
    throw common::ConfigError(path + ".stages: a staged config is run by mact_train (learner/training_stages.h); "
                              "each stage's effective config is <output_dir>/<k>_<name>/config.yaml");
  }
  TrainerConfig config;
  common::FieldReader reader(root, path);
  std::string algorithm = to_string(config.algorithm);
  reader.read("algorithm", algorithm);
  config.algorithm = parse_algorithm(algorithm, path + ".algorithm");
  reader.read("scenario", config.scenario_path);
  std::string arrival_mode = common::to_string(config.train_arrival_mode);
  reader.read("train_arrival_mode", arrival_mode);
  config.train_arrival_mode = common::parse_arrival_mode(arrival_mode, path + ".train_arrival_mode");
  reader.read("seed", config.seed);
  reader.read("env_steps", config.env_steps);
  reader.read("num_arenas", config.num_arenas);
  reader.read("warmup_env_steps", config.warmup_env_steps);
  reader.read("updates_per_env_step", config.updates_per_env_step);
  reader.read("learning_starts", config.learning_starts);
  reader.read("eval_every", config.eval_every);
  reader.read("eval_episodes", config.eval_episodes);
  reader.read("buffer_capacity", config.buffer_capacity);
  reader.read("discriminator_every", config.discriminator_every);
  reader.read("progress_seconds", config.progress_seconds);
  reader.read("output_dir", config.output_dir);
  reader.read("init_checkpoint", config.init_checkpoint);

  common::FieldReader sac = reader.child("sac");
  sac.read("hidden_sizes", config.sac.hidden_sizes);
  sac.read("actor_learning_rate", config.sac.actor_learning_rate);
  sac.read("critic_learning_rate", config.sac.critic_learning_rate);
  sac.read("alpha_learning_rate", config.sac.alpha_learning_rate);
  sac.read("gamma", config.sac.gamma);
  sac.read("tau", config.sac.tau);
  sac.read("batch_size", config.sac.batch_size);
  sac.read("initial_alpha", config.sac.initial_alpha);
  sac.read("target_entropy", config.sac.target_entropy);
  sac.finish();

  common::FieldReader mixup = reader.child("mixup");
  mixup.read("enabled", config.mixup.enabled);
  mixup.read("initial_beta", config.mixup.initial_beta);
  mixup.read("adapt_beta", config.mixup.adapt_beta);
  mixup.read("max_reward_gap", config.mixup.max_reward_gap);
  mixup.read("max_slot_jump", config.mixup.max_slot_jump);
  mixup.finish();

  common::read_discriminator_sections(reader, config.energy, config.beta_solver);
  read_policy_selection(reader, config.select_policy);

  config.service = common::dds::read_service_config(reader);
  reader.finish();
  config.scenario = common::load_scenario_config(config.scenario_path);
  config.validate();
  return config;
}

struct LocalTrainer::Impl {
  explicit Impl(const TrainerConfig& c)
      : config(c),
        rollout(c.training_scenario(), rollout_config(c)),
        obs_dim(rollout.obs_dim()),
        learner(c.learner_core_config(), rollout.obs_spec(), obs_dim, common::Arena::kActionDim,
                common::derive_seed(c.seed, 2)),
        energy_rng(common::derive_seed(c.seed, 3)),
        discriminator(c.energy, solver_config(c), obs_dim, common::Arena::kActionDim, c.sac.batch_size,
                      energy_rng),
        rng(common::derive_seed(c.seed, 4)) {
    if (!c.init_checkpoint.empty()) {
      learner.sac().load_checkpoint(c.init_checkpoint);
      spdlog::info("starting from {}: {} earlier updates, alpha {:.4f}", c.init_checkpoint,
                   learner.sac().update_count(), learner.sac().alpha());
    }
  }

  // mixup.initial_beta is the one source of the starting beta.
  static common::BetaSolverConfig solver_config(const TrainerConfig& c) {
    common::BetaSolverConfig solver = c.beta_solver;
    solver.initial_beta = std::max(c.mixup.initial_beta, solver.beta_min);
    return solver;
  }
  // One-step chunks: every step reaches the buffer before the next update, as
  // in a single loop.
  static common::RolloutConfig rollout_config(const TrainerConfig& c) {
    common::RolloutConfig r;
    r.num_arenas = c.num_arenas;
    r.chunk_length = 1;
    r.seed = c.seed;
    return r;
  }

  void train_step() {
    learner.update(rng);
    ++updates;
    if (learner.adapts_beta() && updates % config.discriminator_every == 0) {
      learner.set_beta(discriminator.step(learner.buffer(), rng));
    }
  }

  TrainerConfig config;
  common::Rollout rollout;
  int obs_dim;
  LearnerCore learner;
  common::Rng energy_rng;
  common::DiscriminatorCore discriminator;
  common::Rng rng;
  std::int64_t updates = 0;
};

LocalTrainer::LocalTrainer(const TrainerConfig& config) : config_(config) {
  config_.validate();
  impl_ = std::make_unique<Impl>(config_);
}

LocalTrainer::~LocalTrainer() = default;

const Sac& LocalTrainer::sac() const { return impl_->learner.sac(); }
const LearnerCounters& LocalTrainer::learner_counters() const { return impl_->learner.counters(); }
const common::DiscriminatorCore& LocalTrainer::discriminator() const { return impl_->discriminator; }

void LocalTrainer::run(const std::function<void(const CurvePoint&)>& on_point) {
  Impl& m = *impl_;
  common::Rollout& rollout = m.rollout;
  LearnerCore& learner = m.learner;
  const int num_arenas = rollout.num_arenas();
  TrainingRun run(config_.output_dir, config_.eval_episodes, config_.seed, num_arenas,
                  config_.progress_seconds);
  common::GaussianMeanPolicy eval_policy(learner.sac().policy(), to_string(config_.algorithm));
  PolicySelector selector(config_.select_policy, config_.output_dir);

  std::int64_t env_steps = 0;
  std::int64_t next_eval = 0;
  double update_credit = 0.0;

  auto evaluate_now = [&] {
    CurvePoint p = run.evaluate(config_.scenario, eval_policy, env_steps, m.updates);
    p.beta = config_.algorithm == Algorithm::kMact ? learner.beta() : 0.0;
    p.energy = m.discriminator.last_energy();
    p.alpha = learner.sac().alpha();
    const SelectionCandidate c =
        selector.consider(config_.scenario, eval_policy, learner.sac(), env_steps, m.updates);
    run.record(p, fmt::format("beta {:.3f}{}", p.beta, PolicySelector::describe(c)), on_point);
  };

  spdlog::info("training {} on {} agents x {} arenas, obs dim {}, budget {} env steps, seed {}",
               to_string(config_.algorithm), rollout.agents_per_arena(), num_arenas, m.obs_dim,
               config_.env_steps, config_.seed);
  if (config_.warmup_env_steps == 0 && config_.init_checkpoint.empty()) {
    // A second-stage config (finetune_*) run without its start.
    spdlog::warn("warmup_env_steps is 0 and no init_checkpoint: fresh networks without random warm-up "
                 "(a second-stage config needs --init-checkpoint FILE)");
  }

  while (env_steps < config_.env_steps && !stop_requested_.load()) {
    if (env_steps >= next_eval) {
      evaluate_now();
      next_eval += config_.eval_every;
    }
    if (env_steps < config_.warmup_env_steps) {
      rollout.act_random(m.rng);
    } else {
      rollout.act_sample(learner.sac().policy(), m.rng);
    }
    rollout.step(learner.policy_version());
    for (const common::TransitionChunk& chunk : rollout.ready_chunks()) learner.ingest(chunk);
    for (const common::EpisodeResult& episode : rollout.finished_episodes()) {
      run.add_training_episode(episode.metrics.success);
    }
    rollout.clear_ready();
    env_steps += num_arenas;
    if (learner.buffer().size() >= config_.learning_starts) {
      update_credit += config_.updates_per_env_step * num_arenas;
      while (update_credit >= 1.0) {
        m.train_step();
        update_credit -= 1.0;
      }
    }
    double steps_per_second = 0.0;
    double updates_per_second = 0.0;
    if (run.progress_due(env_steps, m.updates, steps_per_second, updates_per_second)) {
      const SacStats& stats = learner.last_stats();
      spdlog::info("{:>9} env steps ({:4.1f}%)  {:6.0f} env steps/s  {:5.0f} updates/s  buffer {}  "
                   "q {:.2f}  alpha {:.4f}  entropy {:.2f}  beta {:.3f}  energy {:.2e}  M {:.2e}",
                   env_steps, 100.0 * static_cast<double>(env_steps) / static_cast<double>(config_.env_steps),
                   steps_per_second, updates_per_second, learner.buffer().size(), stats.mean_q,
                   learner.sac().alpha(), stats.entropy, learner.beta(), m.discriminator.last_energy(),
                   m.discriminator.tolerance());
      const LearnerCounters& counters = learner.counters();
      if (counters.mixed_rows > 0 && (config_.mixup.max_reward_gap || config_.mixup.max_slot_jump)) {
        spdlog::info("          mixup guard rejected {:.2f}% of the samples (left unmixed)",
                     100.0 * static_cast<double>(counters.unmixed_rows) /
                         static_cast<double>(counters.mixed_rows));
      }
    }
  }
  evaluate_now();
  selector.write_final(learner.sac().policy());
  learner.sac().save_checkpoint(config_.output_dir + "/checkpoint.bin");
  spdlog::info("done: {} env steps, {} updates, {:.0f} s; wrote {}/curve.csv, policy.bin, checkpoint.bin",
               env_steps, m.updates, run.seconds(), config_.output_dir);
}

}  // namespace mact::learner
