// Validation speed: the whole `kuka-kdl validate` of a shipped 6-DOF model (text checks, loading,
// structure, limits, inertias, N FK fidelity configurations, OPW extraction, 10·N IK round trips,
// N dynamics states), for N = 0 (no sampled checks), 1,000 and the default 10,000.
//
//   build/tests/bench_validate            (Release build; see docs/benchmarks.md)
#include <kuka_kdl/core/read_file.hpp>
#include <kuka_kdl/validation/validate.hpp>

#include <benchmark/benchmark.h>

#include <string>

namespace {

void validate(benchmark::State& st, const std::string& model) {
  const std::string path = std::string(KUKA_KDL_URDF_DIR) + "/" + model + ".urdf";
  std::string xml;  // as the CLI does: read, then validate the text
  if (!kuka_kdl::core::readFile(path, xml, kuka_kdl::core::kUrdfCap, "URDF file")) {
    st.SkipWithError("cannot read the shipped model");
    return;
  }
  kuka_kdl::validation::Options options;
  options.states = static_cast<int>(st.range(0));
  for (auto _ : st) {
    const kuka_kdl::validation::Report r = kuka_kdl::validation::validateString(xml, path, options);
    if (!r.valid(true)) st.SkipWithError("the shipped model does not validate");
    benchmark::DoNotOptimize(r.findings.data());
  }
  st.counters["states"] = static_cast<double>(options.states);
  st.counters["ik_round_trips"] = 10.0 * options.states;
}

BENCHMARK_CAPTURE(validate, kr16ks, std::string("kr16ks"))
    ->Arg(0)
    ->Arg(1000)
    ->Arg(10000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(validate, kr6, std::string("kr6"))->Arg(0)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
