#pragma once
/// Counts env steps (steps of one arena, as the in-process trainer counts
/// them) from the chunks a learner accepts. Transitions / agents is not that
/// count: a robot that has arrived in stop mode, or that sits an episode out
/// (`arena.random.agents`), sends nothing while its arena steps on. Every
/// arena step has at least one active robot and all robots of an arena-episode
/// share its episode id, so the steps of an episode are the furthest step any
/// of its chunks reaches: a chunk adds what it reaches beyond that.
///
/// An episode first seen mid-way (a learner resumed from a checkpoint) counts
/// from its first chunk's first step. Episodes are forgotten oldest first
/// beyond `max_episodes` (a late chunk of a forgotten one counts its own steps).
/// Plain data, one thread.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <map>
#include <tuple>

#include "common/replay/transition_chunk.h"

namespace mact::learner {

class EnvStepCounter {
 public:
  explicit EnvStepCounter(std::size_t max_episodes = 65536) : max_episodes_(std::max<std::size_t>(max_episodes, 1)) {}

  /// The env steps this (accepted) chunk adds.
  std::int64_t add(const common::TransitionChunk& chunk) {
    auto [it, inserted] = reached_.try_emplace(key(chunk), chunk.first_step);
    if (inserted) {
      order_.push_back(it->first);
      if (order_.size() > max_episodes_) {
        reached_.erase(order_.front());
        order_.pop_front();
      }
    }
    const std::int64_t added = beyond(it->second, chunk);
    it->second = std::max<std::int64_t>(it->second, std::int64_t{chunk.first_step} + chunk.steps());
    return added;
  }

  /// What add(chunk) would return, without counting it.
  std::int64_t would_add(const common::TransitionChunk& chunk) const {
    const auto it = reached_.find(key(chunk));
    return beyond(it == reached_.end() ? chunk.first_step : it->second, chunk);
  }

  std::size_t episodes_tracked() const { return reached_.size(); }

 private:
  using Key = std::tuple<std::uint32_t, std::uint32_t, std::uint64_t>;  // actor, incarnation, episode
  static Key key(const common::TransitionChunk& c) { return {c.actor_id, c.incarnation, c.episode_id}; }
  /// The chunk's steps past `reached` (its episode's furthest step so far).
  static std::int64_t beyond(std::int64_t reached, const common::TransitionChunk& c) {
    const std::int64_t first = c.first_step;
    return std::max<std::int64_t>(0, first + c.steps() - std::max(reached, first));
  }
  std::size_t max_episodes_;
  std::map<Key, std::int64_t> reached_;  // the furthest step reached (exclusive)
  std::deque<Key> order_;                // first seen, oldest first
};

}  // namespace mact::learner
