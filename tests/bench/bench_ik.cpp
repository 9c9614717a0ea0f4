// IK and FK benchmarks: kuka_kdl's closed form against KDL's own numeric solvers, on the same 10,000
// seeded random targets, from random seeds and from seeds 0.1 rad away. Two measures per case:
//   - mean: Google Benchmark's time for the whole batch of 10,000 calls (back-to-back, throughput);
//   - median and p99 latency: a second pass timing each call on its own (steady_clock, its overhead
//     subtracted); the timer calls stop the CPU from overlapping consecutive calls, so these are
//     higher than the mean for sub-microsecond calls.
// A summary with the ratios to the closed form is printed after Google Benchmark's table.
//
//   build/tests/bench_ik [--benchmark_filter=...] [--model=kr16ks|kr6]
#include <kuka_kdl/ik/factory.hpp>
#include <kuka_kdl/core/norm.hpp>
#include <kuka_kdl/model/robot_model.hpp>

#include <benchmark/benchmark.h>
#include <kdl/chainfksolverpos_recursive.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <map>
#include <random>
#include <string>
#include <vector>

namespace {

using namespace kuka_kdl;
using Clock = std::chrono::steady_clock;

std::string g_model = "kr16ks";
constexpr int kTargets = 10000;

struct Workload {
  KinematicChain kc;
  std::vector<KDL::JntArray> q;  // generating configurations
  std::vector<KDL::Frame> targets;
  std::vector<KDL::JntArray> seed_random;  // uniform in the limits
  std::vector<KDL::JntArray> seed_near;    // q ± 0.1 rad
};

const Workload& workload() {
  static const Workload w = [] {
    Workload w;
    w.kc = RobotModel::fromFile(std::string(KUKA_KDL_URDF_DIR) + "/" + g_model + ".urdf").chain("base_link", "tool0");
    KDL::ChainFkSolverPos_recursive fk(w.kc.chain);
    std::mt19937_64 rng(20261212);
    for (int i = 0; i < kTargets; ++i) {
      KDL::JntArray q(6), s(6), n(6);
      for (unsigned j = 0; j < 6; ++j) {
        std::uniform_real_distribution<double> d(w.kc.joints[j].limits.lower, w.kc.joints[j].limits.upper);
        q(j) = d(rng);
        s(j) = d(rng);
        n(j) = q(j) + (rng() & 1 ? 0.1 : -0.1);
      }
      KDL::Frame f;
      fk.JntToCart(q, f);
      w.q.push_back(q);
      w.targets.push_back(f);
      w.seed_random.push_back(s);
      w.seed_near.push_back(n);
    }
    return w;
  }();
  return w;
}

double clockOverheadNs() {
  static const double overhead = [] {
    std::vector<double> t;
    for (int i = 0; i < 20000; ++i) {
      const auto a = Clock::now();
      const auto b = Clock::now();
      t.push_back(std::chrono::duration<double, std::nano>(b - a).count());
    }
    std::nth_element(t.begin(), t.begin() + t.size() / 2, t.end());
    return t[t.size() / 2];
  }();
  return overhead;
}

struct Result {
  double mean_ns = 0, median_ns = 0, p99_ns = 0, success = 0;
  double max_error_mm = -1;  // largest position error of a successful solution
};
std::map<std::string, Result> g_results;

// Per-call latency of \p call(i) for every target.
template <class F>
std::vector<double> latencies(F&& call) {
  std::vector<double> ns(kTargets);
  for (int i = 0; i < kTargets; ++i) {
    const auto a = Clock::now();
    call(i);
    const auto b = Clock::now();
    ns[static_cast<std::size_t>(i)] = std::chrono::duration<double, std::nano>(b - a).count();
  }
  return ns;
}

// Google Benchmark's loop over batches of all targets; returns the mean ns per call.
template <class F>
double batchMean(benchmark::State& state, F&& call) {
  const auto t0 = Clock::now();
  std::int64_t batches = 0;
  for (auto _ : state) {
    for (int i = 0; i < kTargets; ++i) call(i);
    ++batches;
  }
  state.SetItemsProcessed(batches * kTargets);
  return std::chrono::duration<double, std::nano>(Clock::now() - t0).count() / static_cast<double>(batches * kTargets);
}

void record(benchmark::State& state, const std::string& key, std::vector<double>& ns, int ok, double mean_ns) {
  const double o = clockOverheadNs();
  for (double& v : ns) v = std::max(0.0, v - o);
  std::sort(ns.begin(), ns.end());
  Result r;
  r.median_ns = ns[ns.size() / 2];
  r.p99_ns = ns[static_cast<std::size_t>(0.99 * static_cast<double>(ns.size()))];
  r.success = 100.0 * ok / static_cast<double>(ns.size());
  r.mean_ns = mean_ns;
  g_results[key] = r;
  state.counters["mean_ns"] = r.mean_ns;
  state.counters["median_ns"] = r.median_ns;
  state.counters["p99_ns"] = r.p99_ns;
  state.counters["success_%"] = r.success;
}

double g_last_error = 0;  // position error (m) of the last reaches() call

bool reaches(const KDL::Chain& chain, const KDL::JntArray& q, const KDL::Frame& target) {
  KDL::Frame f;
  KDL::ChainFkSolverPos_recursive(chain).JntToCart(q, f);
  g_last_error = core::norm(f.p - target.p);
  const KDL::Rotation d = f.M.Inverse() * target.M;
  const double s =
      0.5 * std::sqrt(std::pow(d(2, 1) - d(1, 2), 2) + std::pow(d(0, 2) - d(2, 0), 2) + std::pow(d(1, 0) - d(0, 1), 2));
  return g_last_error < 1e-6 && std::atan2(s, 0.5 * (d(0, 0) + d(1, 1) + d(2, 2) - 1)) < 1e-5;
}

// CartToJnt of a named solver over all targets, one seed set.
void BM_CartToJnt(benchmark::State& state, const std::string& solver, bool near) {
  const Workload& w = workload();
  IkSolverHandle h = makeIkSolver(solver, w.kc);
  const auto& seeds = near ? w.seed_near : w.seed_random;
  // Seeds and results in flat arrays, one KDL::JntArray each for the call (as a controller holds its
  // last solution): the harness should not measure 20,000 scattered heap blocks.
  std::vector<double> seed_flat(6 * kTargets), out_flat(6 * kTargets);
  for (int i = 0; i < kTargets; ++i)
    for (unsigned j = 0; j < 6; ++j)
      seed_flat[static_cast<std::size_t>(6 * i + j)] = seeds[static_cast<std::size_t>(i)](j);
  KDL::JntArray seed(6), result(6);
  std::vector<int> codes(kTargets);
  const auto call = [&](int i) {
    const auto k = static_cast<std::size_t>(i);
    for (unsigned j = 0; j < 6; ++j) seed(j) = seed_flat[6 * k + j];
    codes[k] = h.solver->CartToJnt(seed, w.targets[k], result);
    for (unsigned j = 0; j < 6; ++j) out_flat[6 * k + j] = result(j);
    benchmark::DoNotOptimize(out_flat.data());
  };
  const double mean = batchMean(state, call);
  std::vector<double> ns = latencies(call);
  int ok = 0;
  double max_err = 0;
  KDL::JntArray q(6);
  for (int i = 0; i < kTargets; ++i) {
    for (unsigned j = 0; j < 6; ++j) q(j) = out_flat[static_cast<std::size_t>(6 * i + j)];
    const bool good =
        codes[static_cast<std::size_t>(i)] >= 0 && reaches(w.kc.chain, q, w.targets[static_cast<std::size_t>(i)]);
    ok += good;
    if (good) max_err = std::max(max_err, g_last_error);
  }
  const std::string key = solver + (near ? " CartToJnt, seed 0.1 rad away" : " CartToJnt, random seed");
  record(state, key, ns, ok, mean);
  g_results[key].max_error_mm = 1000 * max_err;
  state.counters["max_error_mm"] = 1000 * max_err;
}

void BM_OpwAllSolutions(benchmark::State& state) {
  const Workload& w = workload();
  IkSolverHandle h = makeIkSolver("opw", w.kc);
  ChainIkSolverPos_Analytic& opw = *h.analytic();
  ik::IkSolutionSet set;
  int ok = 0;
  const auto call = [&](int i) {
    const int code = opw.CartToJntAll(w.targets[static_cast<std::size_t>(i)], set);
    benchmark::DoNotOptimize(set);
    ok += code >= 0 && set.valid_count > 0;
  };
  const double mean = batchMean(state, call);
  ok = 0;
  std::vector<double> ns = latencies(call);
  record(state, "opw all solutions", ns, ok, mean);
}

void BM_Fk(benchmark::State& state, bool closed_form) {
  const Workload& w = workload();
  IkSolverHandle h = makeIkSolver("opw", w.kc);
  const ik::OpwModel& m = h.analytic()->model();
  KDL::ChainFkSolverPos_recursive kdl(w.kc.chain);
  KDL::Frame f;
  Eigen::Isometry3d t;
  const auto call = [&](int i) {
    const KDL::JntArray& q = w.q[static_cast<std::size_t>(i)];
    if (closed_form) {
      t = ik::opwForward(m, q.data.data());
      benchmark::DoNotOptimize(t);
    } else {
      kdl.JntToCart(q, f);
      benchmark::DoNotOptimize(f);
    }
  };
  const double mean = batchMean(state, call);
  std::vector<double> ns = latencies(call);
  record(state, closed_form ? "opw closed-form FK" : "KDL ChainFkSolverPos_recursive FK", ns, kTargets, mean);
}

void printSummary() {
  std::printf("\nmodel %s, %d targets (seed 20261212); latency: per call, clock overhead %.0f ns subtracted\n",
              g_model.c_str(), kTargets, clockOverheadNs());
  std::printf("%-44s %9s %9s %11s %11s %12s %12s\n", "case", "success%", "mean ns", "median ns", "p99 ns",
              "mean vs opw", "max err mm");
  const auto opw_near = g_results.find("opw CartToJnt, seed 0.1 rad away");
  const auto opw_rand = g_results.find("opw CartToJnt, random seed");
  const auto opw_fk = g_results.find("opw closed-form FK");
  for (const auto& [k, r] : g_results) {
    std::string ratio;
    auto ref = k.find("FK") != std::string::npos        ? opw_fk
               : k.find("0.1 rad") != std::string::npos ? opw_near
                                                        : opw_rand;
    if (k.find("all solutions") == std::string::npos && ref != g_results.end() && ref->second.mean_ns > 0) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.1fx", r.mean_ns / ref->second.mean_ns);
      ratio = buf;
    }
    char err[32] = "";
    if (r.max_error_mm >= 0) std::snprintf(err, sizeof err, "%.1e", r.max_error_mm);
    std::printf("%-44s %9.2f %9.0f %11.0f %11.0f %12s %12s\n", k.c_str(), r.success, r.mean_ns, r.median_ns, r.p99_ns,
                ratio.c_str(), err);
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    if (std::strncmp(argv[i], "--model=", 8) == 0)
      g_model = argv[i] + 8;
    else
      args.push_back(argv[i]);
  }
  int n = static_cast<int>(args.size());
  for (const char* s : {"opw", "paul", "quadratic", "kdl-nr-jl", "kdl-lma"})
    for (const bool near : {true, false})
      benchmark::RegisterBenchmark((std::string("CartToJnt/") + s + (near ? "/near_seed" : "/random_seed")).c_str(),
                                   [s, near](benchmark::State& st) { BM_CartToJnt(st, s, near); })
          ->Iterations(std::string(s).rfind("kdl", 0) == 0 ? 1 : 20)
          ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("AllSolutions/opw", BM_OpwAllSolutions)->Iterations(20)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("Fk/opw_closed_form", [](benchmark::State& st) { BM_Fk(st, true); })
      ->Iterations(20)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("Fk/kdl_recursive", [](benchmark::State& st) { BM_Fk(st, false); })
      ->Iterations(20)
      ->Unit(benchmark::kMillisecond);
  benchmark::Initialize(&n, args.data());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  printSummary();
  return 0;
}
