#include "gateway/lab_transitions.h"

#include <algorithm>
#include <cmath>

#include "common/check.h"
#include "common/sim/reward.h"
#include "common/util/config_error.h"

namespace mact::gateway {

void LabTransitionsConfig::validate(const std::string& context) const {
  common::require(actor_id >= 1, context, "actor_id", actor_id, ">= 1 (pick one no simulated actor uses)");
  common::require(chunk_length >= 1 && chunk_length <= 10000, context, "chunk_length", chunk_length,
                  "in [1, 10000]");
}

LabTransitions::LabTransitions(const LabTransitionsConfig& config, std::uint32_t incarnation,
                               const common::ScenarioConfig& scenario, double arrival_radius, int obs_dim,
                               int num_robots)
    : config_(config),
      incarnation_(incarnation),
      scenario_(scenario),
      arrival_radius_(arrival_radius),
      obs_dim_(obs_dim) {
  config_.validate("transitions");
  MACT_CHECK(obs_dim > 0) << "obs_dim = " << obs_dim;
  MACT_CHECK(num_robots >= 1) << "num_robots = " << num_robots;
  MACT_CHECK(std::isfinite(arrival_radius) && arrival_radius >= 0.0) << "arrival_radius = " << arrival_radius;
  tracks_.resize(static_cast<std::size_t>(num_robots));
  for (Track& t : tracks_) t.obs.resize(static_cast<std::size_t>(obs_dim));
  positions_.reserve(tracks_.size());
  position_index_.resize(tracks_.size());
}

void LabTransitions::record(std::span<const LabRobotStep> steps) {
  MACT_CHECK(steps.size() == tracks_.size()) << steps.size() << " steps for " << tracks_.size() << " robots";
  // Collisions count every robot the gateway placed this step (a stale one
  // where it was last seen), as its observations do.
  positions_.clear();
  for (std::size_t i = 0; i < steps.size(); ++i) {
    position_index_[i] = -1;
    if (!steps[i].has_position) continue;
    position_index_[i] = static_cast<int>(positions_.size());
    positions_.push_back(steps[i].position);
  }
  const double v_max = scenario_.agents.v_max;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    Track& t = tracks_[i];
    const LabRobotStep& s = steps[i];
    const bool observed = s.has_position && s.obs.size() == static_cast<std::size_t>(obs_dim_);
    if (t.pending) {
      t.pending = false;
      if (!observed) {
        // Stale or lost: where the robot went is unknown.
        ++counters_.unknown_outcomes;
        ++counters_.stops;
        end_segment(t, false);
      } else {
        complete(static_cast<int>(i), s, positions_, position_index_[i]);
        if (s.reasons & kStopArrived) {
          ++counters_.arrivals;
          end_segment(t, scenario_.episode.arrival_terminal);
        } else if (s.reasons != kStopNone) {
          ++counters_.stops;
          end_segment(t, false);
        }
      }
    }
    if (s.reasons == kStopNone && observed) {
      if (!t.open) {
        t.open = true;
        ++t.episode_id;
        t.step = 0;
        ++counters_.episodes;
      }
      t.pending = true;
      std::copy(s.obs.begin(), s.obs.end(), t.obs.begin());
      t.action[0] = common::wheel_speed_to_action(s.speeds.left, v_max);
      t.action[1] = common::wheel_speed_to_action(s.speeds.right, v_max);
      t.position = s.position;
      t.policy_version = s.policy_version;
    }
  }
}

void LabTransitions::finish() {
  for (Track& t : tracks_) {
    if (t.pending) {
      t.pending = false;
      ++counters_.unknown_outcomes;
      ++counters_.stops;
    }
    if (t.open) end_segment(t, false);
  }
}

void LabTransitions::complete(int robot, const LabRobotStep& outcome, std::span<const common::Vec2> positions,
                              int self) {
  Track& t = tracks_[static_cast<std::size_t>(robot)];
  const common::Vec2 g = outcome.goal;
  const double previous = std::hypot(g.x - t.position.x, g.y - t.position.y);
  const double d = std::hypot(g.x - outcome.position.x, g.y - outcome.position.y);
  const common::CollisionCounts counts = common::count_collisions_by_kind(scenario_, positions, self);
  const bool terminal_arrival = (outcome.reasons & kStopArrived) != 0 && scenario_.episode.arrival_terminal;
  const double reward = common::compute_reward(scenario_.reward, arrival_radius_,
                                               {previous, d, counts.total(), counts.proximity, terminal_arrival});

  common::TransitionChunk& c = t.chunk;
  if (!c.rewards.empty() && (c.steps() >= config_.chunk_length || c.policy_version != t.policy_version)) emit(t);
  if (c.rewards.empty()) {
    c.actor_id = config_.actor_id;
    c.incarnation = incarnation_;
    c.agent_id = static_cast<std::uint32_t>(robot);
    c.episode_id = t.episode_id;
    c.policy_version = t.policy_version;
    c.first_step = t.step;
    c.obs_dim = obs_dim_;
    c.act_dim = 2;
    c.truncated = false;
  }
  c.obs.insert(c.obs.end(), t.obs.begin(), t.obs.end());
  c.actions.insert(c.actions.end(), t.action, t.action + 2);
  c.rewards.push_back(static_cast<float>(reward));
  c.terminals.push_back(0);
  c.next_obs_last.assign(outcome.obs.begin(), outcome.obs.end());
  ++t.step;
}

void LabTransitions::end_segment(Track& t, bool terminal) {
  t.open = false;
  if (t.chunk.rewards.empty()) return;
  if (terminal) {
    t.chunk.terminals.back() = 1;
  } else {
    t.chunk.truncated = true;
  }
  emit(t);
}

void LabTransitions::emit(Track& t) {
  ++counters_.chunks;
  counters_.transitions += static_cast<std::uint64_t>(t.chunk.steps());
  ready_.push_back(std::move(t.chunk));
  t.chunk = common::TransitionChunk{};
}

}  // namespace mact::gateway
