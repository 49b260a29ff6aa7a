#pragma once
/// A run of consecutive steps of ONE agent in ONE episode, as an actor sends
/// it to the learner (the core form of the DDS transitions message; the DDS
/// adapter converts the generated type into this struct). Plain data, no DDS.
///
/// Step k of the chunk (0 <= k < steps) is episode step first_step + k with
/// observation obs[k], action actions[k], reward rewards[k] and terminal flag
/// terminals[k]. Its next observation is obs[k + 1], or next_obs_last for the
/// last step. Untrusted when it comes from the network: the buffer validates
/// every field (ContinuousTransitionBuffer::add_chunk) before storing it.

#include <cstdint>
#include <vector>

namespace mact::common {

struct TransitionChunk {
  std::uint32_t actor_id = 0;     ///< the actor process that produced the steps
  /// Grows each time an actor with this id starts: a higher one is a new
  /// sequence (episode ids start again), a lower one is stale.
  std::uint32_t incarnation = 0;
  /// The agent within that actor, unique over its arenas (arena * agents + agent).
  std::uint32_t agent_id = 0;
  std::uint64_t episode_id = 0;   ///< non-decreasing per (actor_id, incarnation, agent_id)
  /// Version of the policy that chose the actions (0: random warm-up actions).
  std::uint64_t policy_version = 0;
  std::uint32_t first_step = 0;  ///< episode step index of obs[0]
  int obs_dim = 0;               ///< floats per observation
  int act_dim = 0;               ///< floats per action
  std::vector<float> obs;        ///< steps x obs_dim, row-major
  std::vector<float> actions;    ///< steps x act_dim, row-major, each in [-1, 1]
  std::vector<float> rewards;    ///< steps; its size defines `steps`
  /// steps; 1 where the step ends the episode with no bootstrap (collision,
  /// goal), else 0. Only the last step of a chunk may be terminal.
  std::vector<std::uint8_t> terminals;
  /// The last step ends the episode by time-out: it bootstraps (terminal 0),
  /// but no further steps of this episode follow.
  bool truncated = false;
  std::vector<float> next_obs_last;  ///< obs_dim: next observation of the last step

  int steps() const { return static_cast<int>(rewards.size()); }
};

}  // namespace mact::common
