// Benchmarks of the library's worker pool and of the task tools on it (docs/benchmarks.md): filled in by
// the 0.9 pool work; the smoke case keeps the executable runnable.
#include <benchmark/benchmark.h>

namespace {
void BM_smoke(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(state.iterations());
}
BENCHMARK(BM_smoke)->Name("smoke");
}  // namespace

BENCHMARK_MAIN();
