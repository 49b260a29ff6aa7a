// Learning-core micro-benchmarks: the single-thread float GEMM rate of Eigen at
// the shapes of the SAC update, and batched actor inference for 10 agents.
// See docs/BENCHMARKS.md "Learning core".

#include <benchmark/benchmark.h>

#include "common/nn/gaussian_policy.h"
#include "common/nn/matrix.h"
#include "common/nn/mlp.h"
#include "common/sim/observation.h"
#include "common/sim/scenario_config.h"
#include "common/util/rng.h"

namespace mact::common {
namespace {

// The shipped observation size (55: the default scenario's ObservationSpec).
const int kObsDim = make_observation_spec(ScenarioConfig{}).dim();

// C (m x n) = A (m x k) * B (k x n), all row-major float, as Mlp::forward does.
void BM_Gemm(benchmark::State& state) {
  const auto m = state.range(0), k = state.range(1), n = state.range(2);
  const RowMatrix a = RowMatrix::Random(m, k);
  const RowMatrix b = RowMatrix::Random(k, n);
  RowMatrix c(m, n);
  for (auto _ : state) {
    c.noalias() = a * b;
    benchmark::DoNotOptimize(c.data());
    benchmark::ClobberMemory();
  }
  state.counters["GFLOP/s"] = benchmark::Counter(
      2.0 * static_cast<double>(m * n * k) * static_cast<double>(state.iterations()) * 1e-9,
      benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Gemm)
    ->Args({256, 256, 256})  // hidden layer forward / dX / dW at batch 256
    ->Args({256, kObsDim, 256})  // first actor layer forward
    ->Args({kObsDim, 256, 256})  // first actor layer dW = X^T dZ
    ->Args({256, 64, 64})
    ->Args({256, 128, 128});

// Deterministic actions for one arena of 10 agents (kObsDim, act_dim 2),
// hidden width = range(0) x 2 layers. items/s = agent-actions/s.
void BM_ActorInference10Agents(benchmark::State& state) {
  const int width = static_cast<int>(state.range(0));
  Rng rng(1);
  const GaussianPolicy policy(kObsDim, 2, {width, width}, 0, rng);
  const RowMatrix obs = RowMatrix::Random(10, kObsDim);
  RowMatrix actions;
  PolicyWorkspace ws;
  for (auto _ : state) {
    policy.act_deterministic(obs, actions, ws);
    benchmark::DoNotOptimize(actions.data());
  }
  state.SetItemsProcessed(state.iterations() * 10);
}
BENCHMARK(BM_ActorInference10Agents)->Arg(64)->Arg(128)->Arg(256);

// One agent at a time (batch 1), for the gateway.
void BM_ActorInferenceBatch1(benchmark::State& state) {
  const int width = static_cast<int>(state.range(0));
  Rng rng(1);
  const GaussianPolicy policy(kObsDim, 2, {width, width}, 0, rng);
  const RowMatrix obs = RowMatrix::Random(1, kObsDim);
  RowMatrix actions;
  PolicyWorkspace ws;
  for (auto _ : state) {
    policy.act_deterministic(obs, actions, ws);
    benchmark::DoNotOptimize(actions.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ActorInferenceBatch1)->Arg(64)->Arg(256);

}  // namespace
}  // namespace mact::common

BENCHMARK_MAIN();
