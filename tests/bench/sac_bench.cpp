// SAC update throughput (batch 256, the shipped obs_dim 55, act_dim 2, one
// thread; BM_SacUpdateThreads: 1 against 2 update threads, wall time)
// against the rate implied by this machine's measured GEMM rate:
//   implied updates/s = GEMM FLOP/s (Eigen, 256x256x256 float, measured here)
//                       / Sac::gemm_flops_per_update(...)
// Each benchmark reports updates/s (items_per_second), the achieved GFLOP/s of
// the update's matrix products, and pct_of_implied. See docs/BENCHMARKS.md.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <ctime>
#include <cstdio>
#include <random>

#include "common/nn/matrix.h"
#include "common/sim/observation.h"
#include "common/sim/scenario_config.h"
#include "learner/sac.h"

namespace mact::learner {
namespace {

// The shipped observation size (55: the default scenario's ObservationSpec).
const int kObsDim = common::make_observation_spec(common::ScenarioConfig{}).dim();
constexpr int kActDim = 2;
constexpr int kBatch = 256;

double g_gemm_flops_per_second = 0.0;

// CPU time of this thread: the machine is shared, and Google Benchmark's rates
// are per CPU second too, so both sides of the ratio see the same clock.
double thread_seconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

double measure_gemm_rate() {
  const common::RowMatrix a = common::RowMatrix::Random(256, 256);
  const common::RowMatrix b = common::RowMatrix::Random(256, 256);
  common::RowMatrix c(256, 256);
  for (int i = 0; i < 50; ++i) c.noalias() = a * b;  // warm up
  double best = 0.0;
  for (int round = 0; round < 5; ++round) {
    constexpr int kReps = 400;
    const double start = thread_seconds();
    for (int i = 0; i < kReps; ++i) {
      c.noalias() = a * b;
      benchmark::DoNotOptimize(c.data());
    }
    const double seconds = thread_seconds() - start;
    best = std::max(best, 2.0 * 256 * 256 * 256 * kReps / seconds);
  }
  return best;
}

common::TransitionBatch random_batch(common::Rng& rng) {
  common::TransitionBatch batch;
  batch.resize(kBatch, kObsDim, kActDim);
  std::uniform_real_distribution<float> uniform(-1.0f, 1.0f);
  for (auto* m : {&batch.obs, &batch.next_obs, &batch.action}) {
    for (Eigen::Index i = 0; i < m->size(); ++i) m->data()[i] = uniform(rng);
  }
  for (Eigen::Index i = 0; i < kBatch; ++i) batch.reward[i] = uniform(rng);
  batch.terminal.setZero();
  return batch;
}

// Five warm-up updates, then one update per benchmark iteration.
void run_updates(benchmark::State& state, Sac& sac) {
  common::Rng rng(2);
  const common::TransitionBatch batch = random_batch(rng);
  for (int i = 0; i < 5; ++i) sac.update(batch);
  for (auto _ : state) {
    const SacStats stats = sac.update(batch);
    benchmark::DoNotOptimize(stats);
  }
}

void BM_SacUpdate(benchmark::State& state) {
  const int width = static_cast<int>(state.range(0));
  SacConfig config;
  config.hidden_sizes = {width, width};
  config.batch_size = kBatch;
  Sac sac(kObsDim, kActDim, config, 1);
  run_updates(state, sac);
  const double flops = Sac::gemm_flops_per_update(kObsDim, kActDim, config.hidden_sizes, kBatch);
  const double implied = g_gemm_flops_per_second / flops;
  const auto iterations = static_cast<double>(state.iterations());
  state.SetItemsProcessed(state.iterations());
  state.counters["GFLOP/s"] = benchmark::Counter(iterations * flops * 1e-9, benchmark::Counter::kIsRate);
  state.counters["MFLOP/update"] = flops * 1e-6;
  state.counters["implied_upd/s"] = implied;
  state.counters["pct_of_implied"] =
      benchmark::Counter(iterations * 100.0 / implied, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SacUpdate)->Arg(64)->Arg(128)->Arg(256)->Unit(benchmark::kMillisecond);

// The shipped 128 x 128 with 1 or 2 update threads (Sac::set_update_threads;
// the learner process uses 2), in wall time: the helper's CPU time is not the
// caller's. On a busy machine the helper waits for a core; run it idle.
void BM_SacUpdateThreads(benchmark::State& state) {
  SacConfig config;
  config.hidden_sizes = {128, 128};
  config.batch_size = kBatch;
  Sac sac(kObsDim, kActDim, config, 1);
  sac.set_update_threads(static_cast<int>(state.range(0)));
  run_updates(state, sac);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SacUpdateThreads)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace mact::learner

int main(int argc, char** argv) {
  using mact::learner::Sac;
  mact::learner::g_gemm_flops_per_second = mact::learner::measure_gemm_rate();
  std::printf("measured GEMM rate (Eigen, float, 256x256x256, 1 thread, per CPU second): %.1f GFLOP/s\n",
              mact::learner::g_gemm_flops_per_second * 1e-9);
  for (const int width : {64, 128, 256}) {
    const double flops = Sac::gemm_flops_per_update(mact::learner::kObsDim, mact::learner::kActDim,
                                                     {width, width}, mact::learner::kBatch);
    std::printf("%3dx%-3d: %.1f MFLOP per update (batch 256) -> implied %.1f updates/s\n", width,
                width, flops * 1e-6, mact::learner::g_gemm_flops_per_second / flops);
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
