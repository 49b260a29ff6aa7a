#include "learner/ppo_trainer.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "common/check.h"
#include "common/policy/learned_policy.h"
#include "common/rollout/evaluation.h"
#include "common/sim/arena_batch.h"
#include "common/util/config_error.h"
#include "common/util/yaml_fields.h"
#include "learner/training_run.h"

namespace mact::learner {

void PpoTrainerConfig::validate() const {
  const std::string c = "trainer";
  scenario.validate();
  common::require(env_steps > 0, c, "env_steps", static_cast<double>(env_steps), "> 0");
  common::require(num_arenas >= 1 && num_arenas <= 1024, c, "num_arenas", num_arenas, "in [1, 1024]");
  common::require(n_steps >= 1 && n_steps <= 100'000, c, "n_steps", n_steps, "in [1, 100000]");
  common::require(eval_every > 0, c, "eval_every", static_cast<double>(eval_every), "> 0");
  common::require(eval_episodes >= 1, c, "eval_episodes", eval_episodes, ">= 1");
  common::require_positive(c, "progress_seconds", progress_seconds);
  common::require(!output_dir.empty(), c, "output_dir", 0, "a non-empty path");
  ppo.validate();
  const double samples = static_cast<double>(n_steps) * num_arenas * scenario.agents.num_agents;
  common::require(samples >= ppo.minibatch_size, c, "n_steps", n_steps,
                  "such that n_steps * num_arenas * num_agents >= ppo.minibatch_size (" +
                      std::to_string(ppo.minibatch_size) + ")");
}

PpoTrainerConfig load_ppo_trainer_config(const std::string& path) {
  return read_ppo_trainer_config(common::load_yaml_file(path), path);
}

PpoTrainerConfig read_ppo_trainer_config(const YAML::Node& root, const std::string& path) {
  if (root.IsMap() && root["stages"]) {
    throw common::ConfigError(path + ".stages: a staged config is run by mact_train (learner/training_stages.h); "
                              "each stage's effective config is <output_dir>/<k>_<name>/config.yaml");
  }
  PpoTrainerConfig config;
  common::FieldReader reader(root, path);
  std::string algorithm = "ppo";
  reader.read("algorithm", algorithm);
  if (algorithm != "ppo") {
    throw common::ConfigError(path + ".algorithm = '" + algorithm + "': must be ppo in a PPO config");
  }
  reader.read("scenario", config.scenario_path);
  std::string arrival_mode = common::to_string(config.train_arrival_mode);
  reader.read("train_arrival_mode", arrival_mode);
  config.train_arrival_mode = common::parse_arrival_mode(arrival_mode, path + ".train_arrival_mode");
  reader.read("seed", config.seed);
  reader.read("env_steps", config.env_steps);
  reader.read("num_arenas", config.num_arenas);
  reader.read("n_steps", config.n_steps);
  reader.read("eval_every", config.eval_every);
  reader.read("eval_episodes", config.eval_episodes);
  reader.read("progress_seconds", config.progress_seconds);
  reader.read("output_dir", config.output_dir);
  reader.read("init_checkpoint", config.init_checkpoint);

  common::FieldReader ppo = reader.child("ppo");
  ppo.read("hidden_sizes", config.ppo.hidden_sizes);
  ppo.read("value_hidden_sizes", config.ppo.value_hidden_sizes);
  ppo.read("learning_rate", config.ppo.learning_rate);
  ppo.read("gamma", config.ppo.gamma);
  ppo.read("gae_lambda", config.ppo.gae_lambda);
  ppo.read("clip_range", config.ppo.clip_range);
  ppo.read("value_clip_range", config.ppo.value_clip_range);
  ppo.read("entropy_coef", config.ppo.entropy_coef);
  ppo.read("value_coef", config.ppo.value_coef);
  ppo.read("max_grad_norm", config.ppo.max_grad_norm);
  ppo.read("epochs", config.ppo.epochs);
  ppo.read("minibatch_size", config.ppo.minibatch_size);
  ppo.read("log_std_init", config.ppo.log_std_init);
  ppo.read("normalize_advantages", config.ppo.normalize_advantages);
  ppo.finish();

  reader.finish();
  config.scenario = common::load_scenario_config(config.scenario_path);
  config.validate();
  return config;
}

bool config_file_selects_ppo(const std::string& path) {
  const YAML::Node root = common::load_yaml_file(path);
  if (!root.IsMap() || !root["algorithm"]) return false;
  try {
    return root["algorithm"].as<std::string>() == "ppo";
  } catch (const YAML::Exception&) {
    throw common::ConfigError(path + ".algorithm: cannot be read as a string");
  }
}

struct PpoTrainer::Impl {
  explicit Impl(const PpoTrainerConfig& c)
      : arenas(training_scenario(c), c.num_arenas, common::derive_seed(c.seed, 1)),
        obs_dim(arenas.obs_dim()),
        total(arenas.total_agents()),
        ppo(obs_dim, common::Arena::kActionDim, with_hash(c.ppo, arenas.arena(0).obs_spec().hash()),
            common::derive_seed(c.seed, 2)),
        rollout(c.n_steps, total, obs_dim, common::Arena::kActionDim),
        pre_tanh(total, common::Arena::kActionDim),
        actions(total, common::Arena::kActionDim),
        next_value(total) {
    if (!c.init_checkpoint.empty()) {
      ppo.load_checkpoint(c.init_checkpoint);
      spdlog::info("starting from {}: {} earlier gradient steps", c.init_checkpoint, ppo.gradient_steps());
    }
  }

  static common::ScenarioConfig training_scenario(const PpoTrainerConfig& c) {
    common::ScenarioConfig scenario = c.scenario;
    scenario.episode.arrival_mode = c.train_arrival_mode;
    return scenario;
  }
  static PpoConfig with_hash(PpoConfig config, std::uint64_t hash) {
    config.obs_spec_hash = hash;
    return config;
  }

  common::ArenaBatch arenas;
  int obs_dim;
  int total;
  Ppo ppo;
  PpoRollout rollout;
  common::RowMatrix pre_tanh, actions;
  Eigen::VectorXf next_value;
  PpoStats last_stats;
  std::int64_t rollouts = 0;
};

PpoTrainer::PpoTrainer(const PpoTrainerConfig& config) : config_(config) {
  config_.validate();
  impl_ = std::make_unique<Impl>(config_);
}

PpoTrainer::~PpoTrainer() = default;

const Ppo& PpoTrainer::ppo() const { return impl_->ppo; }

void PpoTrainer::run(const std::function<void(const CurvePoint&)>& on_point) {
  Impl& m = *impl_;
  const int num_arenas = m.arenas.num_arenas();
  TrainingRun run(config_.output_dir, config_.eval_episodes, config_.seed, num_arenas,
                  config_.progress_seconds);
  const int n = m.arenas.arena(0).num_agents();
  const int total = m.total;
  const int obs_dim = m.obs_dim;
  common::GaussianMeanPolicy eval_policy(m.ppo.policy(), "ppo");

  std::int64_t env_steps = 0;
  std::int64_t next_eval = 0;

  auto evaluate_now = [&] {
    CurvePoint p = run.evaluate(config_.scenario, eval_policy, env_steps, m.ppo.gradient_steps());
    p.alpha = config_.ppo.entropy_coef;
    run.record(p, fmt::format("std {:.3f}", m.ppo.log_std().array().exp().mean()), on_point);
  };

  spdlog::info("training ppo on {} agents x {} arenas, obs dim {}, rollout {} steps x {} samples, "
               "budget {} env steps, seed {}",
               n, num_arenas, obs_dim, config_.n_steps, total, config_.env_steps, config_.seed);

  PpoRollout& ro = m.rollout;
  while (env_steps < config_.env_steps && !stop_requested_.load()) {
    // Shorten the last rollout so that training ends exactly at the budget.
    const std::int64_t remaining = (config_.env_steps - env_steps + num_arenas - 1) / num_arenas;
    const int steps = static_cast<int>(std::min<std::int64_t>(config_.n_steps, remaining));
    ro.clear();
    bool stopped = false;
    for (int t = 0; t < steps; ++t) {
      if (env_steps >= next_eval) {
        evaluate_now();
        next_eval += config_.eval_every;
      }
      if (stop_requested_.load()) {
        stopped = true;
        break;
      }
      const Eigen::Index first = ro.row(t, 0);
      ro.obs.middleRows(first, total) =
          Eigen::Map<const common::RowMatrix>(m.arenas.observations(), total, obs_dim);
      m.ppo.act(ro.obs.middleRows(first, total), m.pre_tanh, m.actions,
                ro.log_prob.segment(first, total), ro.value.segment(first, total));
      ro.pre_tanh.middleRows(first, total) = m.pre_tanh;
      m.arenas.step(m.actions.data());

      const bool last_step = t == steps - 1;
      bool need_bootstrap = last_step;
      for (int k = 0; k < num_arenas; ++k) {
        const common::Arena& arena = m.arenas.arena(k);
        const common::StepResult& step = arena.last_step();
        const int offset = m.arenas.agent_offset(k);
        const bool arena_done = arena.done();
        for (int i = 0; i < n; ++i) {
          const auto u = static_cast<std::size_t>(i);
          const auto row = static_cast<std::size_t>(first + offset + i);
          const bool active = step.active_before[u] != 0;
          const bool terminal = active && step.terminal[u] != 0;
          // The end of an agent's episode without a terminal bootstraps from
          // V(next_obs): step limit, continue-mode episode end, stop-mode
          // arrival without arrival_terminal.
          const bool truncated = active && !terminal && (step.truncated[u] != 0 || arena_done);
          ro.valid[row] = active ? 1 : 0;
          ro.terminal[row] = terminal ? 1 : 0;
          ro.truncated[row] = truncated ? 1 : 0;
          ro.reward[static_cast<Eigen::Index>(row)] = active ? step.reward[u] : 0.0f;
          need_bootstrap = need_bootstrap || truncated;
        }
      }
      if (need_bootstrap) {
        // V(next_obs) before any reset: used at truncations and at the segment end.
        m.ppo.values(Eigen::Map<const common::RowMatrix>(m.arenas.observations(), total, obs_dim),
                     m.next_value);
        ro.bootstrap_value.segment(first, total) = m.next_value;
      }
      ro.steps_filled = t + 1;
      env_steps += num_arenas;

      run.reset_finished(m.arenas);

      double steps_per_second = 0.0;
      double updates_per_second = 0.0;
      if (run.progress_due(env_steps, m.ppo.gradient_steps(), steps_per_second, updates_per_second)) {
        const PpoStats& s = m.last_stats;
        spdlog::info("{:>9} env steps ({:4.1f}%)  {:6.0f} env steps/s  {:5.0f} updates/s  rollouts {}  "
                     "pi loss {:.4f}  v loss {:.3f}  kl {:.4f}  clip {:.3f}  ev {:.2f}  std {:.3f}",
                     env_steps, 100.0 * static_cast<double>(env_steps) / static_cast<double>(config_.env_steps),
                     steps_per_second, updates_per_second, m.rollouts, s.policy_loss, s.value_loss, s.approx_kl, s.clip_fraction, s.explained_variance,
                     s.std);
      }
    }
    if (stopped || ro.steps_filled == 0) break;
    m.last_stats = m.ppo.update(ro);
    ++m.rollouts;
  }
  evaluate_now();
  m.ppo.policy().save(config_.output_dir + "/policy.bin");
  m.ppo.save_checkpoint(config_.output_dir + "/checkpoint.bin");
  spdlog::info("done: {} env steps, {} rollouts, {} gradient steps, {:.0f} s; wrote {}/curve.csv, "
               "policy.bin, checkpoint.bin",
               env_steps, m.rollouts, m.ppo.gradient_steps(), run.seconds(), config_.output_dir);
}

}  // namespace mact::learner
