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
    const Key key{chunk.actor_id, chunk.incarnation, chunk.episode_id};
    const std::int64_t first = chunk.first_step;
    const std::int64_t end = first + chunk.steps();
    auto [it, inserted] = reached_.try_emplace(key, first);
    if (inserted) {
      order_.push_back(key);
      if (order_.size() > max_episodes_) {
        reached_.erase(order_.front());
        order_.pop_front();
      }
    }
    const std::int64_t added = std::max<std::int64_t>(0, end - std::max(it->second, first));
    it->second = std::max(it->second, end);
    return added;
  }

  /// What add(chunk) would return, without counting it.
  std::int64_t would_add(const common::TransitionChunk& chunk) const {
    const std::int64_t first = chunk.first_step;
    const std::int64_t end = first + chunk.steps();
    const auto it = reached_.find(Key{chunk.actor_id, chunk.incarnation, chunk.episode_id});
    return std::max<std::int64_t>(0, end - (it == reached_.end() ? first : std::max(it->second, first)));
  }

  std::size_t episodes_tracked() const { return reached_.size(); }

 private:
  using Key = std::tuple<std::uint32_t, std::uint32_t, std::uint64_t>;  // actor, incarnation, episode
  std::size_t max_episodes_;
  std::map<Key, std::int64_t> reached_;  // the furthest step reached (exclusive)
  std::deque<Key> order_;                // first seen, oldest first
};

}  // namespace mact::learner
