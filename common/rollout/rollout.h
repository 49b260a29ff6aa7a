#pragma once
/// The actor's rollout (Acme's Actor + Adder, without transport): several
/// training arenas stepped together, batched action selection, and the steps
/// of every agent cut into TransitionChunks of consecutive steps of ONE agent
/// in ONE episode, plus one result per finished episode. Plain C++: the actor
/// process publishes the chunks on mact/transitions, the in-process trainer
/// hands them straight to the learner's buffer.
///
///   Rollout rollout(scenario, config);
///   rollout.act_random(rng);            // or act_sample(policy, rng)
///   rollout.step(policy_version);
///   for (TransitionChunk& c : rollout.ready_chunks()) send(c);
///   rollout.clear_ready();
///
/// Agent ids are arena * agents_per_arena + agent, so two arenas never share
/// a sequence; episode ids are (arena << 32) + k, k >= 1, unique per
/// (actor, incarnation). Episode k of arena a uses the scenario seed
/// derive_seed(derive_seed(seed, 100 + a), k); the arenas' first episodes
/// derive_seed(derive_seed(seed, 1), a).

#include <cstdint>
#include <vector>

#include "common/nn/gaussian_policy.h"
#include "common/nn/matrix.h"
#include "common/replay/transition_chunk.h"
#include "common/sim/arena_batch.h"
#include "common/sim/metrics.h"
#include "common/sim/scenario_config.h"
#include "common/util/rng.h"

namespace mact::common {

/// Definition of a Rollout; validate() throws common::ConfigError naming the field.
struct RolloutConfig {
  int num_arenas = 4;            ///< arenas stepped together, in [1, 1024]
  /// Steps per chunk, in [1, 10000]; a chunk also ends with its agent's
  /// episode. 1 reproduces the in-process trainer's step-by-step feed.
  int chunk_length = 1;
  std::uint32_t actor_id = 0;    ///< copied into every chunk
  std::uint32_t incarnation = 0; ///< copied into every chunk and episode result
  std::uint64_t seed = 1;        ///< run seed of the training episodes

  void validate() const;
};

/// One finished training episode of one arena.
struct EpisodeResult {
  int arena = 0;
  std::uint64_t episode_id = 0;
  std::uint64_t seed = 0;              ///< scenario seed of the episode
  std::uint64_t policy_version = 0;    ///< policy in use at its last step
  common::EpisodeMetrics metrics;
};

class Rollout {
 public:
  /// Builds the arenas from `scenario` (validated; the caller picks the
  /// training arrival mode) and resets them.
  Rollout(const common::ScenarioConfig& scenario, const RolloutConfig& config);

  int num_arenas() const { return arenas_.num_arenas(); }
  int agents_per_arena() const { return agents_per_arena_; }
  int total_agents() const { return arenas_.total_agents(); }
  int obs_dim() const { return arenas_.obs_dim(); }
  std::uint64_t obs_spec_hash() const { return arenas_.arena(0).obs_spec().hash(); }
  const common::ObservationSpec& obs_spec() const { return arenas_.arena(0).obs_spec(); }
  const RolloutConfig& config() const { return config_; }

  /// Current observations, total_agents x obs_dim (refreshed by step()).
  const common::RowMatrix& observations() const { return obs_; }
  /// The actions step() applies next: total_agents x 2, in [-1, 1].
  common::RowMatrix& actions() { return actions_; }

  /// Uniform random actions in [-1, 1] (warm-up, or no policy yet).
  void act_random(common::Rng& rng);
  /// Actions sampled from the tanh-Gaussian policy (SAC exploration).
  /// Precondition: the policy's input size is obs_dim().
  void act_sample(const common::GaussianPolicy& policy, common::Rng& rng);

  /// Applies actions(), records each active agent's step into its chunk,
  /// moves full or ended chunks to ready_chunks(), records finished episodes
  /// and resets their arenas. `policy_version` chose the actions (0: random).
  void step(std::uint64_t policy_version);

  /// Env steps done (one step of one arena each).
  std::int64_t env_steps() const { return env_steps_; }
  /// Agent transitions recorded so far.
  std::int64_t transitions() const { return transitions_; }

  /// Chunks completed since the last clear_ready(), in completion order.
  std::vector<common::TransitionChunk>& ready_chunks() { return ready_; }
  /// Episodes finished since the last clear_ready().
  const std::vector<EpisodeResult>& finished_episodes() const { return finished_; }
  /// Empties both lists (chunk storage is recycled).
  void clear_ready();

 private:
  void reset_arena(int k);
  common::TransitionChunk& open_chunk(int row);

  RolloutConfig config_;
  common::ArenaBatch arenas_;
  int agents_per_arena_;
  common::RowMatrix obs_;
  common::RowMatrix actions_;
  common::PolicyWorkspace policy_ws_;
  std::vector<common::TransitionChunk> building_;  // one per agent row
  std::vector<common::TransitionChunk> ready_;
  std::vector<common::TransitionChunk> spare_;     // cleared chunks whose storage is reused
  std::vector<EpisodeResult> finished_;
  std::vector<std::uint64_t> episodes_started_;    // per arena, k of the current episode
  std::uint64_t last_policy_version_ = 0;
  std::int64_t env_steps_ = 0;
  std::int64_t transitions_ = 0;
};

}  // namespace mact::common
