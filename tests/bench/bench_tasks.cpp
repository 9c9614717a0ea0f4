// Benchmarks of the library's worker pool and of the task tools on it (docs/benchmarks.md), each on 1 and 2
// threads (the Arg), wall-clock time (UseRealTime: the workers' time counts):
//   pool/empty/T         one parallelFor call with an empty body over two chunks: the pool's cost per call
//   pool/batch10k/T      ik::solveAllBatch (plain-data arrays, reused) on 10,000 seeded targets: does the
//                        batch's chunking keep two cores busy on a small batch?
//   reach/default/T      task::computeReachMap with the default options (kuka-kdl reach's default run, KR 16)
//   ik_batch/100k/T      ik --batch through its API: 100,000 frame lines read, parsed, solved (nearest) and
//                        formatted as CSV (ik::BatchReader, solveBatchBlock, BatchWriter), written nowhere
//   smoke                the CTest smoke case (bench_tasks.smoke)
// items_per_second: calls, targets or lines per second. The 2/1 ratios are the medians' quotient:
//   build/tests/bench_tasks --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <kuka_kdl/ik/batch.hpp>
#include <kuka_kdl/ik/batch_io.hpp>
#include <kuka_kdl/ik/chainiksolverpos_opw.hpp>
#include <kuka_kdl/model/robot_model.hpp>
#include <kuka_kdl/task/reach_map.hpp>

#include "src/core/parallel_for.hpp"  // the library's private pool

#include <benchmark/benchmark.h>
#include <kdl/chainfksolverpos_recursive.hpp>

#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <functional>
#include <fstream>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace kuka_kdl;

const KinematicChain& kr16() {
  static const KinematicChain kc =
      RobotModel::fromFile(std::string(KUKA_KDL_URDF_DIR) + "/kr16ks.urdf").chain("base_link", "tool0");
  return kc;
}

const ik::ChainIkSolverPos_OPW& opw() {
  static const ik::ChainIkSolverPos_OPW s(kr16().chain, kr16().lowerLimits(), kr16().upperLimits(),
                                          kr16().velocityLimits());
  return s;
}

// \p n targets, row-major 4x4, from seeded joint values inside the limits.
std::vector<double> targetRows(std::size_t n) {
  const KinematicChain& kc = kr16();
  KDL::ChainFkSolverPos_recursive fk(kc.chain);
  std::mt19937_64 rng(20261225);
  std::vector<double> rows;
  rows.reserve(16 * n);
  KDL::JntArray q(6);
  KDL::Frame f;
  for (std::size_t i = 0; i < n; ++i) {
    for (unsigned j = 0; j < 6; ++j)
      q(j) = std::uniform_real_distribution<double>(kc.lowerLimits()(j), kc.upperLimits()(j))(rng);
    fk.JntToCart(q, f);
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) rows.push_back(f.M(r, c));
      rows.push_back(f.p(r));
    }
    rows.insert(rows.end(), {0.0, 0.0, 0.0, 1.0});
  }
  return rows;
}

void BM_smoke(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(state.iterations());
}
BENCHMARK(BM_smoke)->Name("smoke");

void BM_PoolEmpty(benchmark::State& state) {
  const auto threads = static_cast<unsigned>(state.range(0));
  const core::detail::ChunkBody body = [](std::size_t, std::size_t, unsigned) {};
  for (auto _ : state) benchmark::DoNotOptimize(core::detail::parallelFor(2, threads, 1, body, {}, nullptr));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PoolEmpty)->Name("pool/empty")->Arg(1)->Arg(2)->UseRealTime();

void BM_Batch10k(benchmark::State& state) {
  constexpr std::size_t kN = 10000;
  static const std::vector<double> rows = targetRows(kN);
  std::vector<double> q(48 * kN);
  std::vector<std::uint8_t> flags(5 * 8 * kN);
  std::vector<int> codes(kN);
  ik::BranchArrays out;
  out.q = q.data(), out.codes = codes.data();
  out.valid = reinterpret_cast<bool*>(flags.data()), out.in_limits = reinterpret_cast<bool*>(flags.data() + 8 * kN);
  out.status = flags.data() + 16 * kN, out.turn = flags.data() + 24 * kN, out.singular = flags.data() + 32 * kN;
  ik::BatchOptions o;
  o.threads = static_cast<unsigned>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(ik::solveAllBatch(opw(), {rows.data(), 16}, kN, out, {}, o).solved);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kN));
}
BENCHMARK(BM_Batch10k)->Name("pool/batch10k")->Arg(1)->Arg(2)->UseRealTime();

void BM_ReachDefault(benchmark::State& state) {
  task::ReachOptions o;  // kuka-kdl reach's defaults: 0.1 m, 32 directions x 4 turns, the tip
  o.threads = static_cast<unsigned>(state.range(0));
  std::size_t targets = 0;
  for (auto _ : state) {
    const task::ReachMap map = task::computeReachMap(kr16(), o);
    if (!map.result) state.SkipWithError(map.result.message.c_str());
    targets = map.summary.targets;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * targets));
}
BENCHMARK(BM_ReachDefault)->Name("reach/default")->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

// The batch file of BM_IkBatch, written once into the temporary folder (removed at exit).
const std::string& batchFile() {
  static const struct File {
    std::string path = "/tmp/kuka_kdl_bench_tasks_" + std::to_string(::getpid()) + ".txt";
    File() {
      const std::vector<double> rows = targetRows(100000);
      std::ofstream out(path);
      out.precision(17);
      for (std::size_t i = 0; i < rows.size(); ++i) out << rows[i] << (i % 16 == 15 ? '\n' : ',');
    }
    ~File() { std::remove(path.c_str()); }
  } file;
  return file.path;
}

void BM_IkBatch(benchmark::State& state) {
  const auto threads = static_cast<unsigned>(state.range(0));
  const std::string& path = batchFile();
  ik::BatchTextOptions text;
  text.joint_names = {"a1", "a2", "a3", "a4", "a5", "a6"};
  text.threads = threads;
  ik::BatchOptions options;
  options.threads = threads;
  const double seed[6] = {};
  std::size_t lines = 0, bytes = 0;
  for (auto _ : state) {
    ik::BatchReader in(path, ik::PoseFormat::frame, threads);
    ik::BatchWriter writer(opw(), text);
    ik::BatchBlock block;
    lines = bytes = 0;
    while (in.read(block)) {
      ik::solveBatchBlock(opw(), false, seed, options, block);
      writer.format(block, [&bytes](std::string_view t) { bytes += t.size(); });
      lines += block.size();
    }
  }
  benchmark::DoNotOptimize(bytes);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * lines));
}
BENCHMARK(BM_IkBatch)->Name("ik_batch/100k")->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
