#include "common/rollout/evaluation.h"

#include <algorithm>
#include <memory>

#include "common/check.h"
#include "common/sim/arena.h"
#include "common/util/rng.h"

namespace mact::common {

namespace {

common::ScenarioConfig evaluation_scenario(const common::ScenarioConfig& scenario) {
  common::ScenarioConfig config = scenario;
  config.episode.arrival_mode = common::ArrivalMode::kStop;
  return config;
}

std::vector<std::uint64_t> consecutive_seeds(std::uint64_t base, int count) {
  MACT_CHECK(count >= 0) << "count = " << count;
  std::vector<std::uint64_t> seeds(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) seeds[static_cast<std::size_t>(i)] = base + static_cast<std::uint64_t>(i);
  return seeds;
}

}  // namespace

std::vector<std::uint64_t> evaluation_seeds(int count) { return consecutive_seeds(kEvaluationSeedBase, count); }

std::vector<std::uint64_t> validation_seeds(int count) { return consecutive_seeds(kValidationSeedBase, count); }

int near_misses(const common::EpisodeMetrics& episode) {
  int count = 0;
  for (const common::AgentMetrics& a : episode.agents) {
    if (!a.arrived && a.final_goal_distance < kNearMissDistance) ++count;
  }
  return count;
}

EvaluationSummary summarize(std::span<const common::EpisodeMetrics> episodes) {
  EvaluationSummary s;
  s.episodes = static_cast<int>(episodes.size());
  if (episodes.empty()) return s;
  int arrived_agents = 0;
  int total_agents = 0;
  int successes = 0;
  for (const auto& e : episodes) {
    s.success_rate += e.success ? 1.0 : 0.0;
    s.danger_rate += e.danger_rate;
    s.near_misses += near_misses(e);
    s.danger_rate_agents += e.danger_rate_agents;
    s.danger_rate_obstacles += e.danger_rate_obstacles;
    s.danger_rate_walls += e.danger_rate_walls;
    s.collisions += e.collisions;
    s.mean_return += e.mean_return;
    int agent_steps = 0;
    for (const auto& a : e.agents) {
      agent_steps += a.steps_before_arrival;
      s.path_length += a.path_length;
      ++total_agents;
      if (a.arrived) {
        ++arrived_agents;
        s.extra_distance += a.extra_distance;
        s.extra_steps += a.extra_steps;
      } else {
        s.not_arrived += 1.0;
      }
    }
    if (agent_steps > 0) s.filtered_rate += static_cast<double>(e.filtered_steps) / agent_steps;
    if (e.success) {
      ++successes;
      s.last_arrival_time += e.last_arrival_time;
    }
  }
  const double n = static_cast<double>(episodes.size());
  s.success_rate /= n;
  s.danger_rate /= n;
  s.not_arrived /= n;
  s.near_misses /= n;
  s.danger_rate_agents /= n;
  s.danger_rate_obstacles /= n;
  s.danger_rate_walls /= n;
  s.collisions /= n;
  s.mean_return /= n;
  s.filtered_rate /= n;
  s.path_length /= std::max(1, total_agents);
  s.arrived_share = static_cast<double>(arrived_agents) / std::max(1, total_agents);
  if (arrived_agents > 0) {
    s.extra_distance /= arrived_agents;
    s.extra_steps /= arrived_agents;
  }
  if (successes > 0) s.last_arrival_time /= successes;
  return s;
}

EvaluationResult evaluate(const common::ScenarioConfig& scenario, common::Policy& policy,
                          std::span<const std::uint64_t> seeds, int max_parallel,
                          const std::function<void(const common::EpisodeMetrics&)>& on_episode,
                          EvaluationBatching batching) {
  MACT_CHECK(max_parallel >= 1) << "max_parallel = " << max_parallel;
  const common::ScenarioConfig config = evaluation_scenario(scenario);
  EvaluationResult result;
  result.seeds.assign(seeds.begin(), seeds.end());
  result.episodes.resize(seeds.size());

  struct Slot {
    std::unique_ptr<common::Arena> arena;
    std::size_t episode = 0;
    bool busy = false;
  };
  const std::size_t parallel = std::min<std::size_t>(static_cast<std::size_t>(max_parallel), seeds.size());
  std::vector<Slot> slots(parallel);
  std::size_t next_episode = 0;
  auto start_next = [&](Slot& slot) {
    if (next_episode >= seeds.size()) {
      slot.busy = false;
      return;
    }
    if (!slot.arena) slot.arena = std::make_unique<common::Arena>(config);
    slot.episode = next_episode++;
    slot.arena->reset(seeds[slot.episode]);
    slot.busy = true;
  };
  for (auto& slot : slots) start_next(slot);
  if (parallel == 0) return result;

  const int n = slots.front().arena->num_agents();
  const int obs_dim = slots.front().arena->obs_dim();
  common::RowMatrix obs;
  common::RowMatrix actions;
  common::RowMatrix arena_obs;
  common::RowMatrix arena_actions;
  const auto act = [&](const common::RowMatrix& in, common::RowMatrix& out) {
    policy.act(in, out);
    MACT_CHECK(out.rows() == in.rows() && out.cols() == common::Arena::kActionDim)
        << policy.name() << " returned " << out.rows() << "x" << out.cols();
  };
  while (true) {
    int busy = 0;
    for (const auto& slot : slots) busy += slot.busy ? 1 : 0;
    if (busy == 0) break;
    obs.resize(busy * n, obs_dim);
    int row = 0;
    for (const auto& slot : slots) {
      if (!slot.busy) continue;
      std::copy_n(slot.arena->observations(), n * obs_dim, obs.data() + static_cast<std::ptrdiff_t>(row) * obs_dim);
      row += n;
    }
    if (batching == EvaluationBatching::kAcrossArenas) {
      act(obs, actions);
    } else {
      actions.resize(busy * n, common::Arena::kActionDim);
      for (int first = 0; first < busy * n; first += n) {
        arena_obs = obs.middleRows(first, n);
        act(arena_obs, arena_actions);
        actions.middleRows(first, n) = arena_actions;
      }
    }
    row = 0;
    for (auto& slot : slots) {
      if (!slot.busy) continue;
      slot.arena->step(actions.data() + static_cast<std::ptrdiff_t>(row) * common::Arena::kActionDim);
      row += n;
      if (slot.arena->done()) {
        result.episodes[slot.episode] = slot.arena->metrics();
        if (on_episode) on_episode(result.episodes[slot.episode]);
        start_next(slot);
      }
    }
  }
  result.summary = summarize(result.episodes);
  return result;
}

Trajectory record_trajectory(const common::ScenarioConfig& scenario, common::Policy& policy,
                             std::uint64_t seed, common::EpisodeMetrics* metrics) {
  common::Arena arena(evaluation_scenario(scenario));
  arena.reset(seed);
  Trajectory trajectory;
  trajectory.seed = seed;
  trajectory.num_agents = arena.episode_agents();
  auto record = [&] {
    for (int i = 0; i < arena.episode_agents(); ++i) {
      trajectory.x.push_back(arena.agent_kinematics(i).x);
      trajectory.y.push_back(arena.agent_kinematics(i).y);
    }
  };
  record();
  common::RowMatrix obs(arena.num_agents(), arena.obs_dim());
  common::RowMatrix actions;
  while (!arena.done()) {
    std::copy_n(arena.observations(), obs.size(), obs.data());
    policy.act(obs, actions);
    arena.step(actions.data());
    record();
  }
  if (metrics) *metrics = arena.metrics();
  return trajectory;
}

}  // namespace mact::common
