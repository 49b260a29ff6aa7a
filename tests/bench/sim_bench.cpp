// Simulator throughput: 10-agent env steps per second on one core, including
// observation building, random actions and resets when an episode ends.
//   build-sim/tests/bench/sim_bench --benchmark_min_time=2

#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "common/sim/arena.h"
#include "common/sim/arena_batch.h"
#include "common/sim/observation.h"
#include "common/util/rng.h"

namespace mact::common {
namespace {

ScenarioConfig bench_config(int velocity_iterations, int position_iterations) {
  ScenarioConfig config;
  config.physics.velocity_iterations = velocity_iterations;
  config.physics.position_iterations = position_iterations;
  return config;
}

void run_arena_steps(benchmark::State& state, const ScenarioConfig& config) {
  Arena arena(config);
  std::uint64_t episode = 0;
  arena.reset(derive_seed(1, episode));
  Rng rng(7);
  std::uniform_real_distribution<float> action(-1.0F, 1.0F);
  // Pre-drawn actions so the RNG is not what is measured.
  std::vector<float> actions(4096 * 20);
  for (float& a : actions) a = action(rng);
  std::size_t cursor = 0;
  float checksum = 0.0F;
  for (auto _ : state) {
    arena.step(actions.data() + cursor);
    cursor = (cursor + 20) % actions.size();
    checksum += arena.observations()[0];
    if (arena.done()) arena.reset(derive_seed(1, ++episode));
  }
  benchmark::DoNotOptimize(checksum);
  state.SetItemsProcessed(state.iterations());
  state.counters["agent_steps/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * arena.num_agents(),
                         benchmark::Counter::kIsRate);
  state.counters["episodes"] = static_cast<double>(episode);
}

// Args: velocity iterations, position iterations.
void BM_ArenaStep10Agents(benchmark::State& state) {
  run_arena_steps(state,
                  bench_config(static_cast<int>(state.range(0)), static_cast<int>(state.range(1))));
}
BENCHMARK(BM_ArenaStep10Agents)->Args({6, 2})->Args({8, 3})->Args({4, 1});

// The second training stage's reward (docs/RESULTS.md section 7): the
// proximity cost on, so every step also sums the band load of every agent.
void BM_ArenaStep10AgentsProximity(benchmark::State& state) {
  ScenarioConfig config = bench_config(6, 2);
  config.reward.c_collision = -1.0;
  config.reward.c_proximity = -0.2;
  config.reward.proximity_margin = 0.04;
  run_arena_steps(state, config);
}
BENCHMARK(BM_ArenaStep10AgentsProximity);

// Throughput of a batch of 16 arenas (one contiguous observation buffer).
void BM_ArenaBatch16x10Agents(benchmark::State& state) {
  const ScenarioConfig config = bench_config(6, 2);
  constexpr int kArenas = 16;
  ArenaBatch batch(config, kArenas, 3);
  Rng rng(11);
  std::uniform_real_distribution<float> action(-1.0F, 1.0F);
  std::vector<float> actions(static_cast<std::size_t>(batch.total_agents()) * 2 * 64);
  for (float& a : actions) a = action(rng);
  std::size_t cursor = 0;
  std::uint64_t next_seed = 1000;
  const std::size_t stride = static_cast<std::size_t>(batch.total_agents()) * 2;
  for (auto _ : state) {
    batch.step(actions.data() + cursor);
    cursor = (cursor + stride) % actions.size();
    for (int k = 0; k < kArenas; ++k) {
      if (batch.arena(k).done()) batch.reset(k, ++next_seed);
    }
    benchmark::DoNotOptimize(batch.observations());
  }
  state.SetItemsProcessed(state.iterations() * kArenas);
  state.counters["agent_steps/s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * batch.total_agents(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ArenaBatch16x10Agents);

// The observation builder alone: one agent among 10, 5 obstacles.
void BM_BuildObservation(benchmark::State& state) {
  const ScenarioConfig config;
  const ObservationSpec spec = make_observation_spec(config);
  std::vector<NeighbourState> agents(10);
  Rng rng(5);
  std::uniform_real_distribution<double> pos(-0.5, 0.5);
  for (auto& a : agents) {
    a.kinematics.x = pos(rng);
    a.kinematics.y = pos(rng);
    a.kinematics.heading = 3.0 * pos(rng);
  }
  std::vector<float> out(static_cast<std::size_t>(spec.dim()));
  ObservationInput input;
  input.agents = agents;
  input.obstacles = config.arena.obstacles;
  input.goal = {0.5, 0.5};
  int i = 0;
  for (auto _ : state) {
    input.self = agents[static_cast<std::size_t>(i)].kinematics;
    input.self_index = i;
    build_observation(spec, input, out.data());
    benchmark::DoNotOptimize(out.data());
    i = (i + 1) % 10;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_BuildObservation);

// Cost of a reset (new Box2D world, starts, goals, observations).
void BM_ArenaReset(benchmark::State& state) {
  Arena arena{ScenarioConfig{}};
  std::uint64_t seed = 0;
  for (auto _ : state) {
    arena.reset(++seed);
    benchmark::DoNotOptimize(arena.observations());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ArenaReset);

}  // namespace
}  // namespace mact::common

BENCHMARK_MAIN();
