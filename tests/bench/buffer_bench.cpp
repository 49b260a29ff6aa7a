// Continuous-transition buffer: sampling and ingest throughput at the MACT
// shapes (the shipped obs_dim 55, act_dim 2), batch 256. The buffer is filled
// the way the DDS transitions topic feeds it: 10 agents, 200-step episodes, 50-step chunks.
// Reports samples/s (items_per_second) and bytes per stored transition, and
// the checkpoint round trip (BM_WriteRead, bytes/s). See
// docs/BENCHMARKS.md ("Buffer").

#include <benchmark/benchmark.h>

#include <cstdint>
#include <random>
#include <sstream>

#include "common/nn/serialization.h"
#include "common/replay/continuous_buffer.h"
#include "common/replay/mixup.h"
#include "common/sim/observation.h"
#include "common/sim/scenario_config.h"

namespace mact::learner {
namespace {

// The shipped observation size (55: the default scenario's ObservationSpec).
const int kObsDim = common::make_observation_spec(common::ScenarioConfig{}).dim();
constexpr int kActDim = 2;
constexpr int kBatch = 256;
constexpr int kAgents = 10;
constexpr int kEpisodeSteps = 200;
constexpr int kChunkSteps = 50;

common::TransitionChunk make_chunk(common::Rng& rng) {
  std::uniform_real_distribution<float> uniform(-1.0f, 1.0f);
  common::TransitionChunk chunk;
  chunk.obs_dim = kObsDim;
  chunk.act_dim = kActDim;
  chunk.obs.resize(kChunkSteps * kObsDim);
  chunk.actions.resize(kChunkSteps * kActDim);
  chunk.rewards.resize(kChunkSteps);
  chunk.terminals.assign(kChunkSteps, 0);
  chunk.next_obs_last.resize(kObsDim);
  for (float& x : chunk.obs) x = uniform(rng);
  for (float& x : chunk.actions) x = uniform(rng);
  for (float& x : chunk.rewards) x = uniform(rng);
  for (float& x : chunk.next_obs_last) x = uniform(rng);
  return chunk;
}

// Feeds `steps` steps round-robin over the agents; consecutive chunks of an
// agent continue its segment (obs[0] is set to the previous next_obs_last).
class Feeder {
 public:
  explicit Feeder(common::Rng& rng) : chunk_(make_chunk(rng)) {}

  void feed(common::ContinuousTransitionBuffer& buffer, std::int64_t chunks) {
    for (std::int64_t c = 0; c < chunks; ++c) {
      const auto agent = static_cast<std::uint32_t>(count_ % kAgents);
      const std::int64_t round = count_ / kAgents;
      const auto chunk_in_episode = static_cast<std::uint32_t>(round % (kEpisodeSteps / kChunkSteps));
      chunk_.agent_id = agent;
      chunk_.episode_id = static_cast<std::uint64_t>(round / (kEpisodeSteps / kChunkSteps));
      chunk_.first_step = chunk_in_episode * kChunkSteps;
      chunk_.truncated = chunk_in_episode + 1 == kEpisodeSteps / kChunkSteps;
      // Same values each time: continuation needs obs[0] == previous next_obs_last.
      std::copy(chunk_.next_obs_last.begin(), chunk_.next_obs_last.end(), chunk_.obs.begin());
      buffer.add_chunk(chunk_);
      ++count_;
    }
  }

 private:
  common::TransitionChunk chunk_;
  std::int64_t count_ = 0;
};

common::ContinuousTransitionBuffer& filled_buffer(std::int64_t capacity) {
  static common::ContinuousTransitionBuffer* buffer = nullptr;
  static std::int64_t built_capacity = 0;
  if (buffer == nullptr || built_capacity != capacity) {
    delete buffer;
    common::ContinuousBufferConfig config;
    config.capacity = capacity;
    config.obs_dim = kObsDim;
    config.act_dim = kActDim;
    buffer = new common::ContinuousTransitionBuffer(config);
    built_capacity = capacity;
    common::Rng rng(1);
    Feeder feeder(rng);
    feeder.feed(*buffer, 2 * capacity / kChunkSteps);  // full, and wrapped once
  }
  return *buffer;
}

void report(benchmark::State& state, const common::ContinuousTransitionBuffer& buffer) {
  state.SetItemsProcessed(state.iterations() * kBatch);
  state.counters["bytes_per_transition"] = buffer.bytes_per_transition();
  state.counters["MB_reserved"] = static_cast<double>(buffer.bytes_reserved()) / 1e6;
}

void BM_SamplePairs(benchmark::State& state) {
  const common::ContinuousTransitionBuffer& buffer = filled_buffer(state.range(0));
  common::Rng rng(2);
  common::TransitionBatch t;
  common::TransitionBatch t1;
  for (auto _ : state) {
    buffer.sample_pairs(kBatch, rng, t, t1);
    benchmark::DoNotOptimize(t.obs.data());
    benchmark::DoNotOptimize(t1.obs.data());
  }
  report(state, buffer);
}
BENCHMARK(BM_SamplePairs)->Arg(100'000)->Arg(1'000'000);

// Arg 1 = 1: with a mixup guard that checks every observation feature of both
// steps (the slot guard checks 3 (K + M) of them) and the reward gap: the
// guard's cost.
void BM_SamplePairsAndMix(benchmark::State& state) {
  const common::ContinuousTransitionBuffer& buffer = filled_buffer(state.range(0));
  common::Rng rng(3);
  common::TransitionBatch t;
  common::TransitionBatch t1;
  common::TransitionBatch mixed;
  common::MixGuard guard;
  if (state.range(1) != 0) {
    guard.max_reward_gap = 0.5f;
    guard.max_obs_jump = Eigen::VectorXf::Constant(kObsDim, 0.25f);
  }
  int unmixed = 0;
  for (auto _ : state) {
    buffer.sample_pairs(kBatch, rng, t, t1);
    mix(t, t1, 0.5f, rng, mixed, nullptr, guard, &unmixed);
    benchmark::DoNotOptimize(mixed.obs.data());
  }
  report(state, buffer);
}
BENCHMARK(BM_SamplePairsAndMix)->Args({1'000'000, 0})->Args({1'000'000, 1});

void BM_Sample(benchmark::State& state) {
  const common::ContinuousTransitionBuffer& buffer = filled_buffer(state.range(0));
  common::Rng rng(4);
  common::TransitionBatch t;
  for (auto _ : state) {
    buffer.sample(kBatch, rng, t);
    benchmark::DoNotOptimize(t.obs.data());
  }
  report(state, buffer);
}
BENCHMARK(BM_Sample)->Arg(1'000'000);

void BM_AddChunk(benchmark::State& state) {
  common::ContinuousBufferConfig config;
  config.capacity = 100'000;
  config.obs_dim = kObsDim;
  config.act_dim = kActDim;
  common::ContinuousTransitionBuffer buffer(config);
  common::Rng rng(5);
  Feeder feeder(rng);
  feeder.feed(buffer, config.capacity / kChunkSteps);  // steady state: evicting
  for (auto _ : state) feeder.feed(buffer, 1);
  state.SetItemsProcessed(state.iterations() * kChunkSteps);  // steps/s
  state.counters["dropped"] = static_cast<double>(buffer.counters().dropped_total());
}
BENCHMARK(BM_AddChunk);

// Checkpoint round trip of a full, wrapped 100k-record buffer through memory:
// write() then read() into a second buffer (bytes/s counts the stream once).
// Arg: the checksum, 0 = FNV-1a over bytes, 1 = over 8-byte words (the
// learner's checkpoint since format 2).
void BM_WriteRead(benchmark::State& state) {
  const common::ContinuousTransitionBuffer& buffer = filled_buffer(100'000);
  common::ContinuousTransitionBuffer restored(buffer.config());
  const common::ChecksumKind kind = state.range(0) == 1 ? common::ChecksumKind::kWords : common::ChecksumKind::kBytes;
  std::size_t stream_bytes = 0;
  for (auto _ : state) {
    std::stringstream stream(std::ios::in | std::ios::out | std::ios::binary);
    common::BinaryWriter writer(stream);
    writer.set_checksum_kind(kind);
    buffer.write(writer);
    stream_bytes = static_cast<std::size_t>(stream.tellp());
    common::BinaryReader reader(stream, "bench");
    reader.set_checksum_kind(kind);
    restored.read(reader);
  }
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(stream_bytes));
  state.counters["MB_stream"] = static_cast<double>(stream_bytes) / 1e6;
}
BENCHMARK(BM_WriteRead)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace mact::learner

BENCHMARK_MAIN();
