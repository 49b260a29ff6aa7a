#pragma once
/// The E-puck2 arena: N differential-drive robots, static cylinders and four
/// walls, simulated with Box2D 2.4 (kept out of this header).
///
///   Arena arena(config);
///   arena.reset(seed);
///   while (!arena.done()) {
///     policy(arena.observations(), actions);   // num_agents x obs_dim -> num_agents x 2
///     arena.step(actions);
///     const StepResult& r = arena.last_step();  // transitions where r.active_before[i]
///   }
///   EpisodeMetrics m = arena.metrics();
///
/// Free running (EpisodeConfig::free_running, for simulated real robots):
/// step() forever at the robots' actions; done() stays false.
///
/// Deterministic: the same config and seed give bitwise identical trajectories.
/// No globals; an Arena is cheap to hold many of (one Box2D world each).

#include <cstdint>
#include <memory>
#include <vector>

#include "common/sim/metrics.h"
#include "common/sim/observation.h"
#include "common/sim/scenario_config.h"
#include "common/sim/types.h"

namespace mact::common {

/// Per-agent results of the last step (index = agent). Valid after step().
struct StepResult {
  /// Eq. 5 reward of the step; 0 where active_before is 0.
  std::vector<float> reward;
  /// 1 if this transition is terminal (stop mode arrival with arrival_terminal).
  std::vector<std::uint8_t> terminal;
  /// 1 if this was the agent's last transition of the episode and it is not
  /// terminal (step limit; or arrival in stop mode with arrival_terminal off;
  /// or the end of a continue-mode episode): bootstrap from next_obs.
  std::vector<std::uint8_t> truncated;
  /// 1 if the agent acted in this step: only those produce a transition
  /// (obs before the step, action, reward, obs after, terminal).
  std::vector<std::uint8_t> active_before;
  /// 1 if the agent ended the step in a danger state (collisions > 0).
  std::vector<std::uint8_t> danger;
  /// What it is in danger with: a DangerKind mask (common/sim/reward.h), 0 = none.
  std::vector<std::uint8_t> danger_kinds;
  /// Collisions after the step (agents + obstacles + walls in danger range).
  std::vector<int> collisions;
  /// 1 if the agent has arrived at this step or before.
  std::vector<std::uint8_t> arrived;
};

class Arena {
 public:
  static constexpr int kActionDim = 2;

  /// Validates the config (throws ConfigError) and builds the arena; call
  /// reset() before the first step.
  explicit Arena(const ScenarioConfig& config);
  ~Arena();
  Arena(Arena&&) noexcept;
  Arena& operator=(Arena&&) noexcept;
  Arena(const Arena&) = delete;
  Arena& operator=(const Arena&) = delete;

  /// Starts a new episode; starts, goals, jitter and headings (and, with
  /// arena.random.enabled, the cylinders and the start layout) are fully
  /// determined by the seed.
  void reset(std::uint64_t seed);

  /// One control step: set_actions() then advance().
  /// `actions`: num_agents x 2 row-major (left, right) wheel speeds in [-1, 1]
  /// (clamped; times v_max). Entries of inactive agents are ignored.
  /// Precondition: reset() was called and !done().
  void step(const float* actions);
  /// Phase 1: sets every agent's velocity from its action (arrived agents: zero).
  void set_actions(const float* actions);
  /// Phase 2: one physics step, then rewards, terminals, metrics, observations.
  void advance();

  /// Agent slots: the rows of observations() and actions, config().agents.num_agents.
  int num_agents() const;
  /// Robots taking part in the current episode: agents 0..episode_agents()-1.
  /// num_agents() unless arena.random.agents draws fewer; the others sit the
  /// episode out (zero observation rows, never active, not in metrics()).
  int episode_agents() const;
  int obs_dim() const;
  const ObservationSpec& obs_spec() const;
  const ScenarioConfig& config() const;

  /// num_agents x obs_dim row-major, for the current state.
  const float* observations() const;
  /// Results of the last step.
  const StepResult& last_step() const;

  /// Every agent arrived (at least once, in continue mode), or the step limit
  /// was reached; never in free-running mode (EpisodeConfig::free_running).
  bool done() const;
  /// The episode ended and some agent's last transition was not terminal (in
  /// stop mode with arrival_terminal: the step limit was reached before all arrived).
  bool truncated() const;
  /// Steps since reset().
  int step_count() const;
  /// The seed of the current episode.
  std::uint64_t seed() const;

  /// Metrics of the current episode so far (final once done()).
  EpisodeMetrics metrics() const;

  /// Current state of agent i (metres, radians, m/s, rad/s).
  const AgentKinematics& agent_kinematics(int i) const;
  /// Has agent i arrived (at least once)?
  bool agent_arrived(int i) const;
  /// Is agent i still acting (not arrived in stop mode)?
  bool agent_active(int i) const;
  Vec2 goal(int i) const;
  Vec2 start(int i) const;
  /// The current episode's cylinders: config().arena.obstacles, or with
  /// arena.random.enabled the ones reset() drew (empty before the first reset).
  const std::vector<Obstacle>& obstacles() const;
  /// The current episode's start layout (kCircle for the fixed arena).
  StartLayout start_layout() const;
  double arena_half_size() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mact::common
