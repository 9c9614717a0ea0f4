// IK and FK benchmarks: kuka_kdl's closed form against KDL's own numeric solvers, and the batch API
// (ik/batch.hpp) against the scalar loops it replaces.
//
// One-call cases (CartToJnt/*, AllSolutions/opw, Fk/*): the same 10,000 seeded random targets inside the
// joint limits, from random seeds and from seeds 0.1 rad away (KDL's solvers: the first 1,000 of them,
// with the project's settings and with KDL's defaults). Two measures per case:
//   - mean: Google Benchmark's time for the whole batch of calls (back-to-back, throughput);
//   - median and p99 latency: a second pass timing each call on its own (steady_clock, its overhead
//     subtracted); the timer calls stop the CPU from overlapping consecutive calls, so these are
//     higher than the mean for sub-microsecond calls.
// Throughput cases (names starting scalar/, batch/, threads/): all solutions and nearest-to-seed for a
// target set, as a loop of CartToJntAll / CartToJnt (scalar), through ik::solveAllBatch /
// solveNearestBatch on one thread at each SIMD level (batch), and on two threads (threads); wall-clock
// time, items_per_second = poses per second, time_per_pose. Target sets: "uniform" (the 10,000 above),
// "mix" (10,000: 80 % inside the limits, 8 % out of reach, 6 % at or near the wrist singularity, 6 % at or
// near the stretched elbow) and "large_1M" (1,000,000 of the same mix: 96 MB of frames, beyond L2).
// KDL cases count "reported" (code >= 0) apart from "success" (the solution reaches the target to 1e-6 m).
// Summaries with the ratios are printed after Google Benchmark's table (medians over the repetitions).
//
//   build/tests/bench_ik [--benchmark_filter=...] [--model=kr16ks|kr6]
//   build/tests/bench_ik --benchmark_repetitions=5 --benchmark_report_aggregates_only=true   (docs/benchmarks.md)
#include <kuka_kdl/core/norm.hpp>
#include <kuka_kdl/ik/batch.hpp>
#include <kuka_kdl/ik/factory.hpp>
#include <kuka_kdl/model/robot_model.hpp>

#include <benchmark/benchmark.h>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/chainiksolverpos_nr_jl.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace {

using namespace kuka_kdl;
using Clock = std::chrono::steady_clock;

std::string g_model = "kr16ks";
constexpr int kTargets = 10000;
constexpr int kKdlTargets = 1000;  // KDL's numeric solvers: the first 1,000 targets (they take ms each)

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
  double max_error_mm = -1;  // largest position error of a solution the solver reports (code >= 0)
  double reported = -1;      // % of the calls whose code is >= 0 (-1: not counted)
};
std::map<std::string, Result> g_results;

// Per-call latency of \p call(i) for every target.
template <class F>
std::vector<double> latencies(F&& call, int n = kTargets) {
  std::vector<double> ns(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const auto a = Clock::now();
    call(i);
    const auto b = Clock::now();
    ns[static_cast<std::size_t>(i)] = std::chrono::duration<double, std::nano>(b - a).count();
  }
  return ns;
}

// Google Benchmark's loop over batches of all targets; returns the mean ns per call.
template <class F>
double batchMean(benchmark::State& state, F&& call, int n = kTargets) {
  const auto t0 = Clock::now();
  std::int64_t batches = 0;
  for (auto _ : state) {
    for (int i = 0; i < n; ++i) call(i);
    ++batches;
  }
  state.SetItemsProcessed(batches * n);
  return std::chrono::duration<double, std::nano>(Clock::now() - t0).count() / static_cast<double>(batches * n);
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

// KDL's numeric solvers as KDL constructs them by default: NR-JL with maxiter 100, eps 1e-6 (and the
// velocity solver's defaults: pinv eps 1e-5, 150 iterations), LMA with eps 1e-5, maxiter 500, eps_joints
// 1e-15. The project's factory (makeIkSolver) uses eps 1e-12 and 500 iterations for both.
struct KdlDefaultSolver {
  explicit KdlDefaultSolver(const KinematicChain& kc, bool lma_solver)
      : chain(kc.chain), fk(chain), vel(chain), lo(kc.lowerLimits()), hi(kc.upperLimits()) {
    if (lma_solver)
      lma = std::make_unique<KDL::ChainIkSolverPos_LMA>(chain);
    else
      nr = std::make_unique<KDL::ChainIkSolverPos_NR_JL>(chain, lo, hi, fk, vel);
  }
  KDL::ChainIkSolverPos& solver() { return nr ? static_cast<KDL::ChainIkSolverPos&>(*nr) : *lma; }
  KDL::Chain chain;
  KDL::ChainFkSolverPos_recursive fk;
  KDL::ChainIkSolverVel_pinv vel;
  KDL::JntArray lo, hi;
  std::unique_ptr<KDL::ChainIkSolverPos_NR_JL> nr;
  std::unique_ptr<KDL::ChainIkSolverPos_LMA> lma;
};

// CartToJnt of a named solver over all targets (KDL's: the first kKdlTargets), one seed set;
// \p kdl_defaults: KDL's solver built with KDL's default settings instead of the factory's.
void BM_CartToJnt(benchmark::State& state, const std::string& solver, bool near, bool kdl_defaults) {
  const Workload& w = workload();
  IkSolverHandle h = makeIkSolver(solver, w.kc);
  std::unique_ptr<KdlDefaultSolver> defaults;
  if (kdl_defaults) defaults = std::make_unique<KdlDefaultSolver>(w.kc, solver == "kdl-lma");
  KDL::ChainIkSolverPos& ik = defaults ? defaults->solver() : *h.solver;
  const int n = solver.rfind("kdl", 0) == 0 ? kKdlTargets : kTargets;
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
    codes[k] = ik.CartToJnt(seed, w.targets[k], result);
    for (unsigned j = 0; j < 6; ++j) out_flat[6 * k + j] = result(j);
    benchmark::DoNotOptimize(out_flat.data());
  };
  const double mean = batchMean(state, call, n);
  std::vector<double> ns = latencies(call, n);
  int ok = 0, reported = 0;
  double max_err = 0;
  KDL::JntArray q(6);
  for (int i = 0; i < n; ++i) {
    if (codes[static_cast<std::size_t>(i)] < 0) continue;
    for (unsigned j = 0; j < 6; ++j) q(j) = out_flat[static_cast<std::size_t>(6 * i + j)];
    ok += reaches(w.kc.chain, q, w.targets[static_cast<std::size_t>(i)]);
    ++reported;
    max_err = std::max(max_err, g_last_error);
  }
  const std::string key = solver + (kdl_defaults ? " (KDL defaults)" : "") +
                          (near ? " CartToJnt, seed 0.1 rad away" : " CartToJnt, random seed");
  record(state, key, ns, ok, mean);
  g_results[key].max_error_mm = 1000 * max_err;
  g_results[key].reported = 100.0 * reported / n;
  state.counters["max_error_mm"] = 1000 * max_err;
  state.counters["reported_%"] = 100.0 * reported / n;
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

// ---------------------------------------------------------------------------------------------------
// Throughput: scalar loops, the batch API at each SIMD level, and threads, on target sets with hard poses.

constexpr std::size_t kLarge = 1000000;
constexpr std::size_t kSlice = 65536;  // solveAllBatch on the large set: output reused per slice (34 MB)

struct TargetSet {
  std::vector<KDL::Frame> targets;
  std::vector<double> seeds;  // 6 per target: the generating q ± 0.1 rad; random in the limits when out of reach
  std::vector<double> rows;   // the targets as 4x4 row-major matrices (FrameRows)
};

// The 4x4 rows of \p set's targets.
void fillRows(TargetSet& set) {
  set.rows.assign(16 * set.targets.size(), 0.0);
  for (std::size_t i = 0; i < set.targets.size(); ++i) {
    double* m = set.rows.data() + 16 * i;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) m[4 * r + c] = set.targets[i].M(r, c);
      m[4 * r + 3] = set.targets[i].p(r);
    }
    m[15] = 1;
  }
}

// \p n targets of the mix, by i % 100: 0-79 joint values uniform in the limits; 80-87 out of reach (2.5 to
// 4 m from the base, random orientation); 88-93 A5 exactly 0 (88) or ±10^-u, u uniform in [5, 13]
// (the wrist singularity); 94-99 the same for A3 about its stretched value (the elbow singularity).
TargetSet makeMix(std::size_t n) {
  const Workload& w = workload();
  IkSolverHandle h = makeIkSolver("opw", w.kc);
  const double stretched = h.analytic()->model().q3Stretched();
  KDL::ChainFkSolverPos_recursive fk(w.kc.chain);
  std::mt19937_64 rng(20261215 + n);
  std::uniform_real_distribution<double> u01(0, 1);
  TargetSet set;
  set.targets.resize(n);
  set.seeds.resize(6 * n);
  KDL::JntArray q(6);
  for (std::size_t i = 0; i < n; ++i) {
    for (unsigned j = 0; j < 6; ++j) {
      const auto& l = w.kc.joints[j].limits;
      q(j) = l.lower + (l.upper - l.lower) * u01(rng);
      set.seeds[6 * i + j] = q(j) + (rng() & 1 ? 0.1 : -0.1);
    }
    const std::size_t k = i % 100;
    const double tiny = (k == 88 || k == 94) ? 0.0 : (rng() & 1 ? 1 : -1) * std::pow(10.0, -5 - 8 * u01(rng));
    if (k >= 88 && k < 94) q(4) = tiny;
    if (k >= 94) q(2) = stretched + tiny;
    if (k < 80 || k >= 88) {
      fk.JntToCart(q, set.targets[i]);
      continue;
    }
    const double r = 2.5 + 1.5 * u01(rng), az = 2 * M_PI * u01(rng), el = M_PI * (u01(rng) - 0.5);
    set.targets[i] =
        KDL::Frame(KDL::Rotation::RPY(2 * M_PI * u01(rng), M_PI * (u01(rng) - 0.5), 2 * M_PI * u01(rng)),
                   KDL::Vector(r * std::cos(el) * std::cos(az), r * std::cos(el) * std::sin(az), r * std::sin(el)));
    for (unsigned j = 0; j < 6; ++j) set.seeds[6 * i + j] = q(j);
  }
  return set;
}

const TargetSet& targetSet(const std::string& name) {
  static std::map<std::string, std::unique_ptr<TargetSet>> sets;
  auto& s = sets[name];
  if (!s) {
    s = std::make_unique<TargetSet>();
    if (name == "uniform") {
      const Workload& w = workload();
      s->targets = w.targets;
      for (const KDL::JntArray& q : w.seed_near) s->seeds.insert(s->seeds.end(), q.data.data(), q.data.data() + 6);
    } else {
      *s = makeMix(name == "large_1M" ? kLarge : static_cast<std::size_t>(kTargets));
    }
    fillRows(*s);
  }
  return *s;
}

// The throughput counters of a case that solved \p n poses per iteration; \p solved of them in the last.
void throughput(benchmark::State& state, std::size_t n, std::size_t solved) {
  state.SetItemsProcessed(static_cast<std::int64_t>(n) * static_cast<std::int64_t>(state.iterations()));
  state.counters["time_per_pose"] = benchmark::Counter(
      static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["solved_%"] = 100.0 * static_cast<double>(solved) / static_cast<double>(n);
}

// Google Benchmark's console output, and the ns per pose of every throughput run for the summary: each
// repetition's, or the median aggregate when only aggregates are reported.
class ThroughputReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      const std::string name = r.run_name.function_name;
      const auto ips = r.counters.find("items_per_second");
      if (ips == r.counters.end() || ips->second.value <= 0 || name.find('/') == std::string::npos) continue;
      if (name.rfind("scalar/", 0) != 0 && name.rfind("batch/", 0) != 0 && name.rfind("threads/", 0) != 0 &&
          name.rfind("sets/", 0) != 0)
        continue;
      const double ns = 1e9 / ips->second.value;
      if (r.run_type == Run::RT_Iteration) per_pose[name].push_back(ns);
      if (r.run_type == Run::RT_Aggregate && r.aggregate_name == "median") median_of[name] = ns;
    }
    ConsoleReporter::ReportRuns(runs);
  }
  std::map<std::string, std::vector<double>> per_pose;  // case -> ns per pose of each repetition
  std::map<std::string, double> median_of;              // case -> the median aggregate
};

// The scalar path: CartToJntAll (into one reused set) or CartToJnt (seed i) per target, in a loop.
void BM_Scalar(benchmark::State& state, const std::string& set_name, bool all) {
  const TargetSet& set = targetSet(set_name);
  IkSolverHandle h = makeIkSolver("opw", workload().kc);
  ChainIkSolverPos_Analytic& opw = *h.analytic();
  const std::size_t n = set.targets.size();
  ik::IkSolutionSet out;
  KDL::JntArray seed(6), q(6);
  std::size_t solved = 0;
  for (auto _ : state) {
    solved = 0;
    for (std::size_t i = 0; i < n; ++i) {
      int code;
      if (all) {
        code = opw.CartToJntAll(set.targets[i], out);
        benchmark::DoNotOptimize(out);
      } else {
        for (unsigned j = 0; j < 6; ++j) seed(j) = set.seeds[6 * i + j];
        code = opw.CartToJnt(seed, set.targets[i], q);
        benchmark::DoNotOptimize(q.data.data());
      }
      solved += code >= 0;
    }
  }
  throughput(state, n, solved);
}

// Where a batch of all solutions writes: solution sets (the convenience view) or the plain arrays.
struct AllOutput {
  explicit AllOutput(std::size_t n, bool sets)
      : sets(sets ? n : 0), q(sets ? 0 : 48 * n), flags(sets ? 0 : 4 * 8 * n), singular(sets ? 0 : 8 * n) {}
  std::vector<ik::IkSolutionSet> sets;
  std::vector<double> q;
  std::vector<std::uint8_t> flags, singular;
  ik::BatchSummary solve(const ChainIkSolverPos_Analytic& s, const TargetSet& set, std::size_t b, std::size_t m,
                         int* codes, const ik::BatchOptions& options) {
    if (!sets.empty()) return ik::solveAllBatch(s, set.targets.data() + b, m, sets.data(), codes, {}, options);
    const std::size_t k = 8 * m;
    bool* valid = reinterpret_cast<bool*>(flags.data());
    ik::BranchArrays a{q.data(), valid, valid + k, flags.data() + 2 * k, flags.data() + 3 * k, singular.data(), codes};
    return ik::solveAllBatch(s, ik::FrameRows{set.rows.data() + 16 * b, 16}, m, a, {}, options);
  }
};

// The batch API: solveAllBatch (no seed; the large set in slices of kSlice into one reused output: solution
// sets, or with \p sets false the plain arrays from 4x4 rows) or solveNearestBatch (seed i), at SIMD level
// \p level on \p threads threads.
void BM_Batch(benchmark::State& state, const std::string& set_name, bool all, ik::SimdLevel level, unsigned threads,
              bool sets) {
  const TargetSet& set = targetSet(set_name);
  IkSolverHandle h = makeIkSolver("opw", workload().kc);
  const ChainIkSolverPos_Analytic& opw = *h.analytic();
  const std::size_t n = set.targets.size();
  AllOutput out(all ? std::min(n, kSlice) : 0, sets);
  std::vector<double> q(all ? 0 : 6 * n);
  std::vector<int> codes(n);
  ik::BatchOptions options;
  options.threads = threads;
  options.simd = level;
  ik::BatchSummary summary;
  for (auto _ : state) {
    if (!all) {
      summary =
          ik::solveNearestBatch(opw, set.targets.data(), n, {set.seeds.data(), n}, q.data(), codes.data(), options);
      benchmark::DoNotOptimize(q.data());
      continue;
    }
    std::size_t solved = 0;
    for (std::size_t b = 0; b < n; b += kSlice) {
      const std::size_t m = std::min(kSlice, n - b);
      solved += out.solve(opw, set, b, m, codes.data() + b, options).solved;
      benchmark::ClobberMemory();
    }
    summary.solved = solved;
    summary.simd = ik::effectiveSimdLevel(level);
  }
  throughput(state, n, summary.solved);
  state.SetLabel(std::string(ik::simdLevelName(summary.simd)) + ", " + std::to_string(threads) + " thread(s)" +
                 (all ? sets ? ", solution sets" : ", plain arrays" : ""));
}

// `ik --batch`'s nearest solution with its Status, one thread: as 0.7 did it (solveNearestBatch, then
// solveAllBatch seeded with the answer to classify it: \p one_solve false) or by the plain-data call that
// gives the Status with the answer (\p one_solve true, the targets as 4x4 rows).
void BM_Classified(benchmark::State& state, bool one_solve) {
  const TargetSet& set = targetSet("mix");
  IkSolverHandle h = makeIkSolver("opw", workload().kc);
  const ChainIkSolverPos_Analytic& opw = *h.analytic();
  const std::size_t n = set.targets.size();
  std::vector<double> rows(16 * n), q(6 * n);
  for (std::size_t i = 0; i < n; ++i)
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) rows[16 * i + 4 * r + c] = set.targets[i].M(r, c);
      rows[16 * i + 4 * r + 3] = set.targets[i].p(r);
    }
  std::vector<int> codes(n), set_codes(n);
  std::vector<std::int8_t> status(n);
  std::vector<ik::IkSolutionSet> sets(one_solve ? 0 : n);
  ik::BatchSummary summary;
  for (auto _ : state) {
    if (one_solve) {
      const ik::NearestArrays out{q.data(), codes.data(), status.data()};
      summary = ik::solveNearestBatch(opw, ik::FrameRows{rows.data(), 16}, n, {set.seeds.data(), n}, out);
    } else {
      summary = ik::solveNearestBatch(opw, set.targets.data(), n, {set.seeds.data(), n}, q.data(), codes.data());
      ik::solveAllBatch(opw, set.targets.data(), n, sets.data(), set_codes.data(), {q.data(), n});
      for (std::size_t i = 0; i < n; ++i)  // the classification 0.7's writer threads made from the sets
        if (codes[i] >= 0) status[i] = static_cast<std::int8_t>(ik::branchOf(sets[i], q.data() + 6 * i));
    }
    benchmark::DoNotOptimize(q.data());
  }
  throughput(state, n, summary.solved);
  state.SetLabel(one_solve ? "one plain-data solve" : "two solves (0.7)");
}

// The throughput cases; the SIMD levels this CPU lacks are left out (their names would lie).
void registerThroughputCases() {
  const auto reg = [](const std::string& name, auto&& f) {
    benchmark::RegisterBenchmark(name.c_str(), f)->UseRealTime()->Unit(benchmark::kMicrosecond);
  };
  reg("classified/nearest/mix/two_solves", [](benchmark::State& st) { BM_Classified(st, false); });
  reg("classified/nearest/mix/one_solve", [](benchmark::State& st) { BM_Classified(st, true); });
  for (const char* set : {"uniform", "mix", "large_1M"})
    for (const bool all : {true, false}) {
      const std::string kind = all ? "all_solutions" : "nearest";
      const std::string s = set;
      const std::string scalar = "scalar/" + kind + "/" + s;
      reg(scalar, [=](benchmark::State& st) { BM_Scalar(st, s, all); });
      std::vector<ik::SimdLevel> levels{ik::SimdLevel::automatic};
      if (s != "large_1M")
        for (const ik::SimdLevel l :
             {ik::SimdLevel::scalar, ik::SimdLevel::sse2, ik::SimdLevel::avx2, ik::SimdLevel::avx512})
          if (ik::effectiveSimdLevel(l) == l) levels.push_back(l);
      for (const ik::SimdLevel l : levels) {
        const std::string name = "batch/" + kind + "/" + s + "/" + ik::simdLevelName(l) + "/threads:1";
        reg(name, [=](benchmark::State& st) { BM_Batch(st, s, all, l, 1, false); });
      }
      if (all) {
        const std::string sets = "sets/" + kind + "/" + s + "/automatic/threads:1";
        reg(sets, [=](benchmark::State& st) { BM_Batch(st, s, all, ik::SimdLevel::automatic, 1, true); });
      }
      if (s == "uniform") continue;
      const std::string two = "threads/" + kind + "/" + s + "/automatic/threads:2";
      reg(two, [=](benchmark::State& st) { BM_Batch(st, s, all, ik::SimdLevel::automatic, 2, false); });
    }
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

// Per throughput case: the median ns per pose over the repetitions, the ratio of the scalar loop's time
// to it (the speed-up), and for the two-thread cases the ratio of the one-thread batch's time to it.
void printThroughputSummary(const ThroughputReporter& rep) {
  std::map<std::string, double> ns;
  for (const auto& [name, v] : rep.per_pose) ns[name] = median(v);
  for (const auto& [name, m] : rep.median_of) ns[name] = m;
  if (ns.empty()) return;
  std::printf("\nthroughput, model %s; medians over the repetitions; speed-up = scalar loop time / case time\n",
              g_model.c_str());
  std::printf("%-52s %12s %14s %10s %12s\n", "case", "ns/pose", "Mposes/s", "speed-up", "vs 1 thread");
  const auto ratio = [&ns](const std::string& ref, double t) {
    const auto r = ns.find(ref);
    char text[32] = "";
    if (r != ns.end() && t > 0) std::snprintf(text, sizeof text, "%.2fx", r->second / t);
    return std::string(text);
  };
  for (const auto& [name, t] : ns) {
    const std::size_t a = name.find('/'), b = name.find('/', name.find('/', a + 1) + 1);
    const std::string kind_set = name.substr(a, b == std::string::npos ? std::string::npos : b - a);
    const std::string one = name.rfind("threads/", 0) == 0 ? ratio("batch" + kind_set + "/automatic/threads:1", t) : "";
    std::printf("%-52s %12.1f %14.2f %10s %12s\n", name.c_str(), t, 1e3 / t, ratio("scalar" + kind_set, t).c_str(),
                one.c_str());
  }
}

void printSummary() {
  std::printf("\nmodel %s, %d targets (seed 20261212); latency: per call, clock overhead %.0f ns subtracted\n",
              g_model.c_str(), kTargets, clockOverheadNs());
  std::printf("%-56s %9s %9s %11s %11s %11s %12s %12s\n", "case", "reported%", "success%", "mean ns", "median ns",
              "p99 ns", "mean vs opw", "max err mm");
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
    char err[32] = "", rep[32] = "";
    if (r.max_error_mm >= 0) std::snprintf(err, sizeof err, "%.1e", r.max_error_mm);
    if (r.reported >= 0) std::snprintf(rep, sizeof rep, "%.2f", r.reported);
    std::printf("%-56s %9s %9.2f %9.0f %11.0f %11.0f %12s %12s\n", k.c_str(), rep, r.success, r.mean_ns, r.median_ns,
                r.p99_ns, ratio.c_str(), err);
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
    for (const bool defaults : {false, true}) {
      const bool kdl = std::string(s).rfind("kdl", 0) == 0;
      if (defaults && !kdl) continue;
      for (const bool near : {true, false})
        benchmark::RegisterBenchmark(
            (std::string("CartToJnt/") + s + (defaults ? "-kdl-defaults" : "") + (near ? "/near_seed" : "/random_seed"))
                .c_str(),
            [s, near, defaults](benchmark::State& st) { BM_CartToJnt(st, s, near, defaults); })
            ->Iterations(kdl ? 1 : 20)
            ->Unit(benchmark::kMillisecond);
    }
  benchmark::RegisterBenchmark("AllSolutions/opw", BM_OpwAllSolutions)->Iterations(20)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("Fk/opw_closed_form", [](benchmark::State& st) { BM_Fk(st, true); })
      ->Iterations(20)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("Fk/kdl_recursive", [](benchmark::State& st) { BM_Fk(st, false); })
      ->Iterations(20)
      ->Unit(benchmark::kMillisecond);
  registerThroughputCases();
  benchmark::Initialize(&n, args.data());
  ThroughputReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  printSummary();
  printThroughputSummary(reporter);
  return 0;
}
