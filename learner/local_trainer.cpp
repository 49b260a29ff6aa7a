#include "learner/local_trainer.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <memory>
#include <random>

#include "actor/evaluation.h"
#include "common/check.h"
#include "common/policy/learned_policy.h"
#include "common/sim/arena_batch.h"
#include "common/sim/observation.h"
#include "common/util/config_error.h"
#include "common/util/yaml_fields.h"
#include "learner/continuous_buffer.h"
#include "learner/training_run.h"

namespace mact::learner {

const char* to_string(Algorithm algorithm) {
  return algorithm == Algorithm::kSac ? "sac" : "mact";
}

Algorithm parse_algorithm(const std::string& text, const std::string& field) {
  if (text == "sac") return Algorithm::kSac;
  if (text == "mact") return Algorithm::kMact;
  throw common::ConfigError(field + " = '" + text + "': must be sac or mact");
}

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
}

TrainerConfig load_trainer_config(const std::string& path) {
  TrainerConfig config;
  const YAML::Node root = common::load_yaml_file(path);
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

  common::FieldReader energy = reader.child("energy_model");
  energy.read("hidden_sizes", config.energy.hidden_sizes);
  energy.read("learning_rate", config.energy.learning_rate);
  energy.read("batch_size", config.energy.batch_size);
  energy.read("normalize_targets", config.energy.normalize_targets);
  energy.finish();
  common::FieldReader beta = reader.child("beta_solver");
  beta.read("tolerance", config.beta_solver.tolerance);
  beta.read("beta_min", config.beta_solver.beta_min);
  beta.read("learning_rate", config.beta_solver.learning_rate);
  beta.read("max_log_step", config.beta_solver.max_log_step);
  beta.finish();

  reader.finish();
  config.scenario = common::load_scenario_config(config.scenario_path);
  config.validate();
  return config;
}

struct LocalTrainer::Impl {
  explicit Impl(const TrainerConfig& c)
      : config(c),
        arenas(training_scenario(c), c.num_arenas, common::derive_seed(c.seed, 1)),
        obs_dim(arenas.obs_dim()),
        sac(obs_dim, common::Arena::kActionDim, with_hash(c.sac, arenas.arena(0).obs_spec().hash()),
            common::derive_seed(c.seed, 2)),
        buffer(buffer_config(c, obs_dim)),
        energy_rng(common::derive_seed(c.seed, 3)),
        energy_model(c.energy, obs_dim, common::Arena::kActionDim, energy_rng),
        beta_solver(solver_config(c)),
        rng(common::derive_seed(c.seed, 4)),
        mix_guard(make_mix_guard(c.mixup, arenas.arena(0).obs_spec())) {
    beta = c.algorithm == Algorithm::kMact ? c.mixup.mix_beta(c.mixup.initial_beta) : 0.0f;
    if (!c.init_checkpoint.empty()) {
      sac.load_checkpoint(c.init_checkpoint);
      spdlog::info("starting from {}: {} earlier updates, alpha {:.4f}", c.init_checkpoint,
                   sac.update_count(), sac.alpha());
    }
  }

  static MixGuard make_mix_guard(const MixupConfig& mixup, const common::ObservationSpec& spec) {
    MixGuard guard;
    guard.max_reward_gap = mixup.reward_gap_limit();
    if (mixup.max_slot_jump) {
      const std::vector<float> limits = common::slot_jump_limits(spec, *mixup.max_slot_jump);
      guard.max_obs_jump = Eigen::Map<const Eigen::VectorXf>(limits.data(),
                                                             static_cast<Eigen::Index>(limits.size()));
    }
    return guard;
  }

  // mixup.initial_beta is the one source of the starting beta.
  static discriminator::BetaSolverConfig solver_config(const TrainerConfig& c) {
    discriminator::BetaSolverConfig solver = c.beta_solver;
    solver.initial_beta = std::max(c.mixup.initial_beta, solver.beta_min);
    return solver;
  }

  static common::ScenarioConfig training_scenario(const TrainerConfig& c) {
    common::ScenarioConfig scenario = c.scenario;
    scenario.episode.arrival_mode = c.train_arrival_mode;
    return scenario;
  }
  static SacConfig with_hash(SacConfig sac_config, std::uint64_t hash) {
    sac_config.obs_spec_hash = hash;
    return sac_config;
  }
  static ContinuousBufferConfig buffer_config(const TrainerConfig& c, int dim) {
    ContinuousBufferConfig b;
    b.capacity = c.buffer_capacity;
    b.obs_dim = dim;
    b.act_dim = common::Arena::kActionDim;
    return b;
  }

  bool use_mixup() const { return config.algorithm == Algorithm::kMact && config.mixup.enabled; }

  void train_step() {
    const int batch = config.sac.batch_size;
    if (use_mixup() && beta > 0.0f) {
      buffer.sample_with_successor(batch, rng, batch_t, batch_t1);
      int unmixed = 0;
      mix(batch_t, batch_t1, beta, rng, mixed, nullptr, mix_guard, &unmixed);
      unmixed_rows += unmixed;
      mixed_rows += batch;
      last_stats = sac.update(mixed);
    } else {
      buffer.sample(batch, rng, batch_t);
      last_stats = sac.update(batch_t);
    }
    ++updates;
    if (use_mixup() && config.mixup.adapt_beta && updates % config.discriminator_every == 0) {
      buffer.sample_pairs(batch, rng, disc_t, disc_t1);
      energy_model.train_step(disc_t);
      last_energy = energy_model.estimate_energy(disc_t, disc_t1, beta_solver.beta(), rng);
      beta = beta_solver.update(last_energy);
    }
  }

  TrainerConfig config;
  common::ArenaBatch arenas;
  int obs_dim;
  Sac sac;
  ContinuousTransitionBuffer buffer;
  common::Rng energy_rng;
  discriminator::EnergyModel energy_model;
  discriminator::BetaSolver beta_solver;
  common::Rng rng;
  MixGuard mix_guard;
  std::int64_t mixed_rows = 0;    // samples drawn for mixup
  std::int64_t unmixed_rows = 0;  // of those, rejected by mix_guard
  float beta = 0.0f;
  float last_energy = 0.0f;
  std::int64_t updates = 0;
  SacStats last_stats;
  TransitionBatch batch_t, batch_t1, mixed, disc_t, disc_t1;
};

LocalTrainer::LocalTrainer(const TrainerConfig& config) : config_(config) {
  config_.validate();
  impl_ = std::make_unique<Impl>(config_);
}

LocalTrainer::~LocalTrainer() = default;

const Sac& LocalTrainer::sac() const { return impl_->sac; }

void LocalTrainer::run(const std::function<void(const CurvePoint&)>& on_point) {
  Impl& m = *impl_;
  const int num_arenas = m.arenas.num_arenas();
  TrainingRun run(config_.output_dir, config_.eval_episodes, config_.seed, num_arenas,
                  config_.progress_seconds);
  const int n = m.arenas.arena(0).num_agents();
  const int total = m.arenas.total_agents();
  const int obs_dim = m.obs_dim;
  common::GaussianMeanPolicy eval_policy(m.sac.policy(), to_string(config_.algorithm));

  common::RowMatrix obs(total, obs_dim);
  common::RowMatrix actions(total, common::Arena::kActionDim);
  std::uniform_real_distribution<float> uniform(-1.0f, 1.0f);
  common::PolicyWorkspace policy_ws;

  std::int64_t env_steps = 0;
  std::int64_t next_eval = 0;
  double update_credit = 0.0;

  auto evaluate_now = [&] {
    CurvePoint p = run.evaluate(config_.scenario, eval_policy, env_steps, m.updates);
    p.beta = config_.algorithm == Algorithm::kMact ? m.beta : 0.0;
    p.energy = m.last_energy;
    p.alpha = m.sac.alpha();
    run.record(p, fmt::format("beta {:.3f}", p.beta), on_point);
  };

  spdlog::info("training {} on {} agents x {} arenas, obs dim {}, budget {} env steps, seed {}",
               to_string(config_.algorithm), n, num_arenas, obs_dim, config_.env_steps, config_.seed);

  while (env_steps < config_.env_steps && !stop_requested_.load()) {
    if (env_steps >= next_eval) {
      evaluate_now();
      next_eval += config_.eval_every;
    }
    std::copy_n(m.arenas.observations(), obs.size(), obs.data());
    if (env_steps < config_.warmup_env_steps) {
      for (int r = 0; r < actions.rows(); ++r)
        for (int c = 0; c < actions.cols(); ++c) actions(r, c) = uniform(m.rng);
    } else {
      m.sac.policy().act_sample(obs, m.rng, actions, policy_ws);
    }
    m.arenas.step(actions.data());
    const float* next_obs = m.arenas.observations();
    for (int k = 0; k < num_arenas; ++k) {
      common::Arena& arena = m.arenas.arena(k);
      const common::StepResult& step = arena.last_step();
      const int offset = m.arenas.agent_offset(k);
      const bool arena_done = arena.done();
      const auto t = static_cast<std::uint32_t>(arena.step_count() - 1);
      for (int i = 0; i < n; ++i) {
        const auto u = static_cast<std::size_t>(i);
        if (!step.active_before[u]) continue;
        const int row = offset + i;
        const bool terminal = step.terminal[u] != 0;
        const bool episode_end = terminal || step.truncated[u] != 0 || arena_done;
        constexpr int kAct = common::Arena::kActionDim;
        m.buffer.add_step(0, static_cast<std::uint32_t>(row), run.episode_id(k), t,
                          {obs.data() + static_cast<std::ptrdiff_t>(row) * obs_dim, static_cast<std::size_t>(obs_dim)},
                          {actions.data() + static_cast<std::ptrdiff_t>(row) * kAct, kAct}, step.reward[u], terminal,
                          {next_obs + static_cast<std::ptrdiff_t>(row) * obs_dim, static_cast<std::size_t>(obs_dim)},
                          episode_end);
      }
    }
    env_steps += num_arenas;
    run.reset_finished(m.arenas);
    if (m.buffer.size() >= config_.learning_starts) {
      update_credit += config_.updates_per_env_step * num_arenas;
      while (update_credit >= 1.0) {
        m.train_step();
        update_credit -= 1.0;
      }
    }
    double steps_per_second = 0.0;
    double updates_per_second = 0.0;
    if (run.progress_due(env_steps, m.updates, steps_per_second, updates_per_second)) {
      spdlog::info("{:>9} env steps ({:4.1f}%)  {:6.0f} env steps/s  {:5.0f} updates/s  buffer {}  "
                   "q {:.2f}  alpha {:.4f}  entropy {:.2f}  beta {:.3f}  energy {:.2e}",
                   env_steps, 100.0 * static_cast<double>(env_steps) / static_cast<double>(config_.env_steps),
                   steps_per_second, updates_per_second, m.buffer.size(), m.last_stats.mean_q,
                   m.sac.alpha(), m.last_stats.entropy, m.beta, m.last_energy);
      if (m.mixed_rows > 0 && (config_.mixup.max_reward_gap || config_.mixup.max_slot_jump)) {
        spdlog::info("          mixup guard rejected {:.2f}% of the samples (left unmixed)",
                     100.0 * static_cast<double>(m.unmixed_rows) / static_cast<double>(m.mixed_rows));
      }
    }
  }
  evaluate_now();
  m.sac.policy().save(config_.output_dir + "/policy.bin");
  m.sac.save_checkpoint(config_.output_dir + "/checkpoint.bin");
  spdlog::info("done: {} env steps, {} updates, {:.0f} s; wrote {}/curve.csv, policy.bin, checkpoint.bin",
               env_steps, m.updates, run.seconds(), config_.output_dir);
}

}  // namespace mact::learner
