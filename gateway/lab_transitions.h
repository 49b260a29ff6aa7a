#pragma once
/// The real robots' transitions as an actor's: the gateway's control steps
/// turned into TransitionChunks for mact/transitions, so that a lab run feeds
/// the learner like any actor (gateway_config.h `transitions:`). Plain C++,
/// no DDS: GatewayService publishes what ready() holds.
///
///   LabTransitions lab(config.transitions, common::clock_incarnation(), config.scenario,
///                      config.safety.arrival_radius, core.obs_spec().dim(), core.num_robots());
///   core.step(now);  core.lab_steps(steps);  lab.record(steps);   // every control step
///   for (const common::TransitionChunk& c : lab.ready()) publish(c);
///   lab.clear_ready();
///   lab.finish();  // at exit: every open segment ends (truncated), then publish ready()
///
/// Transition t of a robot is its control step t under the policy (stop
/// reasons 0): obs = the observation row GatewayCore fed the policy, action =
/// the EXECUTED wheel speeds (the safety layer's output, clamped and ramped)
/// as an action (common::wheel_speed_to_action), so the learner trains on
/// what the robot did; its outcome is the robot's next control step: next
/// observation = that step's row, reward = eq. 5 (common::compute_reward,
/// collisions by common::count_collisions_by_kind) from the estimated
/// positions of the two steps, the other robots where the gateway saw them
/// and the lab's walls and obstacles from the scenario. A transition spans
/// exactly one control step, never a gap.
///
/// Episodes and segments, per robot (agent_id = robot index):
///   - arrival (the safety layer's latched kStopArrived at the outcome step)
///     ends the episode as the simulator's stop mode does: the arrival
///     transition is terminal iff scenario.episode.arrival_terminal (true in
///     the shipped scenarios; false: truncated). The arrival reward is paid
///     with the safety layer's arrival radius, the one that stopped the robot;
///   - any other stop (e-stop, geofence, no policy, a bad command) at the
///     outcome step: the transition is complete (its next observation was
///     built) and ends the segment truncated (it bootstraps);
///   - no observation at the outcome step (stale or no pose) and finish():
///     the outcome is unknown, the transition is dropped (counted) and the
///     segment ends truncated at the transition before it;
///   - a new segment is a new episode (episode ids 1, 2, ... per robot; step
///     indices from 0), so the learner's continuity checks never stitch
///     across a stop.
/// A chunk holds at most chunk_length steps of one segment and one policy
/// version (a hot swap splits the chunk, the segment continues). A full
/// chunk is held until the robot's next transition, so the last chunk of
/// every segment carries its end (terminal or truncated).
///
/// Policy versions: each chunk carries the version of the policy that chose
/// its actions, as GatewayCore has it: 0 for a pinned file (the learner takes
/// 0 as random warm-up: never refused as unknown, but dropped as stale when
/// it sets max_policy_lag and its version is further ahead), the learner's
/// own version for a live policy, and for a promoted one the version
/// mact_promote gave it (a promoted FILE defaults to Unix seconds, newer than
/// any learner's: every learner drops those chunks as kBadVersion unless the
/// file was promoted with a --version it has reached).

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "common/replay/transition_chunk.h"
#include "common/sim/scenario_config.h"
#include "common/sim/types.h"
#include "common/sim/wheels.h"
#include "gateway/safety.h"

namespace mact::gateway {

/// The gateway YAML's `transitions:` (deploy/configs/gateway.yaml).
struct LabTransitionsConfig {
  bool publish = false;  ///< publish the robots' transitions on mact/transitions
  /// TransitionChunk::actor_id of the lab, >= 1: pick one no simulated actor
  /// uses (mact_actor's --actor-id defaults to 1; a cluster numbers its actors 1, 2, ...).
  std::uint32_t actor_id = 1000;
  int chunk_length = 50;  ///< steps per chunk at most, in [1, 10000]

  /// Throws ConfigError naming `context`.field.
  void validate(const std::string& context) const;
};

/// One robot at one control step, as the recorder needs it (GatewayCore::lab_steps).
struct LabRobotStep {
  /// The observation row fed to the policy this step (obs_dim floats); empty
  /// when none was built (no fresh pose, no policy).
  std::span<const float> obs;
  bool has_position = false;
  common::Vec2 position;  ///< estimated centre, arena frame, metres (where last seen when stale)
  common::Vec2 goal;      ///< arena frame, metres
  std::uint8_t reasons = kStopNone;  ///< the safety layer's StopReason bits; kStopNone: acted under the policy
  common::WheelSpeeds speeds;        ///< what went to the wheels, m/s
  std::uint64_t policy_version = 0;  ///< of the policy that ran this step
};

struct LabTransitionsCounters {
  std::uint64_t chunks = 0;          ///< moved to ready()
  std::uint64_t transitions = 0;     ///< steps in those chunks
  std::uint64_t episodes = 0;        ///< segments started
  std::uint64_t arrivals = 0;        ///< episodes ended by an arrival
  std::uint64_t stops = 0;           ///< segments ended by any other stop, or by finish()
  std::uint64_t unknown_outcomes = 0;  ///< transitions dropped: no observation at their outcome step
};

class LabTransitions {
 public:
  /// `config` validated; `scenario`: the lab's (reward, danger distances,
  /// walls, obstacles, v_max, arrival_terminal); `arrival_radius`: the safety
  /// layer's, metres; obs_dim > 0; num_robots >= 1.
  LabTransitions(const LabTransitionsConfig& config, std::uint32_t incarnation,
                 const common::ScenarioConfig& scenario, double arrival_radius, int obs_dim, int num_robots);

  /// One control step: `steps` holds every robot, in robot order (num_robots entries).
  void record(std::span<const LabRobotStep> steps);
  /// Ends every open segment (truncated; pending transitions are dropped as
  /// unknown outcomes): at exit, after the last record().
  void finish();

  /// Chunks completed since the last clear_ready(), in completion order.
  const std::vector<common::TransitionChunk>& ready() const { return ready_; }
  void clear_ready() { ready_.clear(); }

  std::uint32_t incarnation() const { return incarnation_; }
  const LabTransitionsCounters& counters() const { return counters_; }

 private:
  struct Track {
    bool pending = false;         // a transition waiting for its outcome
    std::vector<float> obs;       // its observation
    float action[2] = {0.0f, 0.0f};
    common::Vec2 position;        // where it started
    std::uint64_t policy_version = 0;
    bool open = false;            // a segment is open (its episode id is episode_id)
    std::uint64_t episode_id = 0;
    std::uint32_t step = 0;       // episode step index of the pending transition
    common::TransitionChunk chunk;  // completed transitions not yet emitted
  };

  void complete(int robot, const LabRobotStep& outcome, std::span<const common::Vec2> positions, int self);
  void end_segment(Track& track, bool terminal);
  void emit(Track& track);

  LabTransitionsConfig config_;
  std::uint32_t incarnation_;
  common::ScenarioConfig scenario_;
  double arrival_radius_;
  int obs_dim_;
  std::vector<Track> tracks_;
  std::vector<common::TransitionChunk> ready_;
  LabTransitionsCounters counters_;
  std::vector<common::Vec2> positions_;  // scratch: the robots with a position this step
  std::vector<int> position_index_;      // robot -> index in positions_ (-1: none)
};

}  // namespace mact::gateway
