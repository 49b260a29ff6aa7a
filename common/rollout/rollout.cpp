#include "common/rollout/rollout.h"

#include <algorithm>
#include <random>

#include "common/check.h"
#include "common/util/config_error.h"

namespace mact::common {

void RolloutConfig::validate() const {
  const std::string c = "rollout";
  common::require(num_arenas >= 1 && num_arenas <= 1024, c, "num_arenas", num_arenas, "in [1, 1024]");
  common::require(chunk_length >= 1 && chunk_length <= 10000, c, "chunk_length", chunk_length,
                  "in [1, 10000]");
}

namespace {
const common::ScenarioConfig& validated(const common::ScenarioConfig& scenario,
                                        const RolloutConfig& config) {
  scenario.validate();
  config.validate();
  return scenario;
}
}  // namespace

Rollout::Rollout(const common::ScenarioConfig& scenario, const RolloutConfig& config)
    : config_(config),
      arenas_(validated(scenario, config), config.num_arenas, common::derive_seed(config.seed, 1)),
      agents_per_arena_(arenas_.arena(0).num_agents()),
      obs_(arenas_.total_agents(), arenas_.obs_dim()),
      actions_(arenas_.total_agents(), common::Arena::kActionDim),
      building_(static_cast<std::size_t>(arenas_.total_agents())),
      episodes_started_(static_cast<std::size_t>(config.num_arenas), 1) {
  std::copy_n(arenas_.observations(), obs_.size(), obs_.data());
  actions_.setZero();
}

void Rollout::act_random(common::Rng& rng) {
  std::uniform_real_distribution<float> uniform(-1.0f, 1.0f);
  for (int r = 0; r < actions_.rows(); ++r)
    for (int c = 0; c < actions_.cols(); ++c) actions_(r, c) = uniform(rng);
}

void Rollout::act_sample(const common::GaussianPolicy& policy, common::Rng& rng) {
  policy.act_sample(obs_, rng, actions_, policy_ws_);
}

common::TransitionChunk& Rollout::open_chunk(int row) {
  return building_[static_cast<std::size_t>(row)];
}

void Rollout::step(std::uint64_t policy_version) {
  last_policy_version_ = policy_version;
  arenas_.step(actions_.data());
  const float* next_obs = arenas_.observations();
  const int obs_dim = arenas_.obs_dim();
  constexpr int kAct = common::Arena::kActionDim;
  const auto od = static_cast<std::ptrdiff_t>(obs_dim);
  for (int k = 0; k < arenas_.num_arenas(); ++k) {
    const common::Arena& arena = arenas_.arena(k);
    const common::StepResult& result = arena.last_step();
    const int offset = arenas_.agent_offset(k);
    const bool arena_done = arena.done();
    const auto t = static_cast<std::uint32_t>(arena.step_count() - 1);
    const auto ku = static_cast<std::size_t>(k);
    const std::uint64_t episode_id = (static_cast<std::uint64_t>(k) << 32) + episodes_started_[ku];
    for (int i = 0; i < agents_per_arena_; ++i) {
      const auto u = static_cast<std::size_t>(i);
      if (!result.active_before[u]) continue;
      const int row = offset + i;
      common::TransitionChunk& chunk = open_chunk(row);
      if (chunk.rewards.empty()) {
        chunk.actor_id = config_.actor_id;
        chunk.incarnation = config_.incarnation;
        chunk.agent_id = static_cast<std::uint32_t>(row);
        chunk.episode_id = episode_id;
        chunk.first_step = t;
        chunk.obs_dim = obs_dim;
        chunk.act_dim = kAct;
        chunk.policy_version = policy_version;  // the oldest version in the chunk
        chunk.truncated = false;
      }
      const float* o = obs_.data() + row * od;
      chunk.obs.insert(chunk.obs.end(), o, o + obs_dim);
      const float* a = actions_.data() + static_cast<std::ptrdiff_t>(row) * kAct;
      chunk.actions.insert(chunk.actions.end(), a, a + kAct);
      chunk.rewards.push_back(result.reward[u]);
      const bool terminal = result.terminal[u] != 0;
      chunk.terminals.push_back(terminal ? 1 : 0);
      ++transitions_;
      const bool episode_end = terminal || result.truncated[u] != 0 || arena_done;
      if (episode_end || chunk.steps() >= config_.chunk_length) {
        const float* n = next_obs + row * od;
        chunk.next_obs_last.assign(n, n + obs_dim);
        chunk.truncated = episode_end && !terminal;
        ready_.push_back(std::move(chunk));
        if (!spare_.empty()) {
          chunk = std::move(spare_.back());
          spare_.pop_back();
        } else {
          chunk = common::TransitionChunk{};
        }
      }
    }
  }
  env_steps_ += arenas_.num_arenas();
  for (int k = 0; k < arenas_.num_arenas(); ++k) {
    if (arenas_.arena(k).done()) reset_arena(k);
  }
  std::copy_n(arenas_.observations(), obs_.size(), obs_.data());
}

void Rollout::reset_arena(int k) {
  const auto ku = static_cast<std::size_t>(k);
  const common::Arena& arena = arenas_.arena(k);
  EpisodeResult result;
  result.arena = k;
  result.episode_id = (static_cast<std::uint64_t>(k) << 32) + episodes_started_[ku];
  result.seed = arena.seed();
  result.policy_version = last_policy_version_;
  result.metrics = arena.metrics();
  finished_.push_back(std::move(result));
  // A chunk still open in this arena cannot continue: its episode is over.
  for (int i = 0; i < agents_per_arena_; ++i) {
    MACT_CHECK(building_[static_cast<std::size_t>(arenas_.agent_offset(k) + i)].rewards.empty())
        << "arena " << k << " agent " << i << ": open chunk at the end of its episode";
  }
  arenas_.reset(k, common::derive_seed(common::derive_seed(config_.seed, 100 + ku), episodes_started_[ku]++));
}

void Rollout::clear_ready() {
  for (common::TransitionChunk& c : ready_) {
    c.obs.clear();
    c.actions.clear();
    c.rewards.clear();
    c.terminals.clear();
    c.next_obs_last.clear();
    spare_.push_back(std::move(c));
  }
  ready_.clear();
  finished_.clear();
}

}  // namespace mact::common
