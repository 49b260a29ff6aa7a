#pragma once
/// The evaluation protocol (DESIGN.md, "Evaluation protocol"): a deterministic
/// policy on a fixed list of evaluation seeds that training never uses, in
/// stop mode (an arrived agent stops and stays as an obstacle), with the
/// paper's per-episode metrics. Learning curves, tables and the gateway's
/// checks all use this one definition.

#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "common/policy/policy.h"
#include "common/sim/metrics.h"
#include "common/sim/scenario_config.h"

namespace mact::common {

/// Base of the evaluation seed list; training seeds are derived from the run
/// seed with common::derive_seed and never take these values in practice.
inline constexpr std::uint64_t kEvaluationSeedBase = 0xE7A1'0000'0000'0000ULL;
/// Base of the validation seed list: the seeds a trainer chooses its shipped
/// policy on (learner/policy_selector.h). Disjoint from the evaluation seeds
/// (for fewer than 2^48 of either), so that choosing a policy never looks at
/// the episodes it is then measured on.
inline constexpr std::uint64_t kValidationSeedBase = 0x7A1D'0000'0000'0000ULL;

/// An agent that did not arrive but ended closer than this to its goal,
/// metres, counts as a near miss (EvaluationSummary::near_misses).
inline constexpr double kNearMissDistance = 0.05;

/// Agents of one episode that did not arrive and ended within kNearMissDistance.
int near_misses(const common::EpisodeMetrics& episode);

/// The first `count` evaluation seeds (count >= 0).
std::vector<std::uint64_t> evaluation_seeds(int count);
/// The first `count` validation seeds (count >= 0).
std::vector<std::uint64_t> validation_seeds(int count);

/// Means over episodes (each episode's per-agent means first, as the tables do).
struct EvaluationSummary {
  int episodes = 0;
  double success_rate = 0.0;         ///< share of episodes where every agent arrived
  double danger_rate = 0.0;          ///< mean of per-episode danger-state rates
  /// The same by what the agents were in danger with (EpisodeMetrics).
  double danger_rate_agents = 0.0;
  double danger_rate_obstacles = 0.0;
  double danger_rate_walls = 0.0;
  double collisions = 0.0;           ///< mean entries into a danger state per episode
  double mean_return = 0.0;          ///< mean episode return per agent
  double extra_distance = 0.0;       ///< mean over arrived agents, metres
  double extra_steps = 0.0;          ///< mean over arrived agents
  double path_length = 0.0;          ///< mean over agents, metres
  double arrived_share = 0.0;        ///< share of agents that arrived
  /// Agents per episode that did not arrive, and of them those that ended
  /// within kNearMissDistance of their goal (parked just outside the radius).
  double not_arrived = 0.0;
  double near_misses = 0.0;
  double last_arrival_time = 0.0;    ///< mean over successful episodes, seconds
  /// Mean of per-episode shares of agent-steps (before arrival) whose action
  /// the safety filter changed; 0 with the filter off.
  double filtered_rate = 0.0;
};

struct EvaluationResult {
  std::vector<std::uint64_t> seeds;
  std::vector<common::EpisodeMetrics> episodes;  ///< one per seed, same order
  EvaluationSummary summary;
};

/// Records one episode's trajectory (positions per step) for plots.
struct Trajectory {
  std::uint64_t seed = 0;
  int num_agents = 0;
  /// positions[t * num_agents + i] = agent i after step t (t = 0 is the start).
  std::vector<double> x;
  std::vector<double> y;
};

/// How evaluate() passes the arenas' observations through the policy. A
/// batched MLP product rounds a row differently depending on the rows around
/// it (the size of the batch and the row's place in it: Eigen's kernels), and
/// in closed loop one rounding difference grows into another episode.
enum class EvaluationBatching {
  /// One policy call per arena (its num_agents rows): each episode's metrics
  /// depend only on the policy and its seed, bit for bit, whatever
  /// max_parallel is and whichever episodes run beside it.
  kPerArena,
  /// One call over every busy arena: fewer, larger products, but an episode's
  /// metrics depend on max_parallel and on its neighbours in the batch. The
  /// trainers' learning curves use it (so their numbers stay those of the
  /// runs in docs/RESULTS.md).
  kAcrossArenas,
};

/// Runs `policy` on one episode per seed, `max_parallel` arenas at a time
/// (their observations batched as `batching` says). The scenario is used as
/// given, except that arrival_mode is forced to stop. `on_episode` (optional)
/// is called after each finished episode.
EvaluationResult evaluate(const common::ScenarioConfig& scenario, common::Policy& policy,
                          std::span<const std::uint64_t> seeds, int max_parallel = 16,
                          const std::function<void(const common::EpisodeMetrics&)>& on_episode = {},
                          EvaluationBatching batching = EvaluationBatching::kPerArena);

/// Runs one episode and returns its trajectory (and metrics through `metrics`).
Trajectory record_trajectory(const common::ScenarioConfig& scenario, common::Policy& policy,
                             std::uint64_t seed, common::EpisodeMetrics* metrics = nullptr);

/// Summary of a list of episodes.
EvaluationSummary summarize(std::span<const common::EpisodeMetrics> episodes);

}  // namespace mact::common
