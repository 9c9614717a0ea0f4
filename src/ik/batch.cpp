// Batch IK (kuka_kdl/ik/batch.hpp): targets in chunks through the fused SIMD kernel (the OPW method at a
// SIMD level: src/ik/simd/opw_fused_lanes.hpp), or through the method's batch kernel and then the
// solver's own post-kernel steps (free joints, limits, Status and Turn, the nearest branch) per target,
// on the library's worker pool (core::detail::parallelFor); the results written where the caller asked
// (solution sets, or plain arrays) on the worker that solved them.
#include <kuka_kdl/conventions/status_turn.hpp>
#include <kuka_kdl/core/constants.hpp>
#include <kuka_kdl/ik/batch.hpp>

#include "../core/parallel_for.hpp"
#include "kernels/kernel.hpp"
#include "simd/opw_batch.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

namespace kuka_kdl::ik {

struct detail::BatchAccess {
  using Solver = ChainIkSolverPos_Analytic;
  static int readiness(const Solver& s) noexcept { return s.readiness(); }
  static int checkInputs(const Solver& s, const KDL::Frame& f, const double* seed) noexcept {
    return s.checkInputs(f, seed);
  }
  static const Kernel& kernel(const Solver& s) noexcept { return s.kernel(); }
  static const Tolerances& tolerances(const Solver& s) noexcept { return s.options_.tolerances; }
  static int all(const Solver& s, const KDL::Frame& f, const double* seed, Branches& b, int count, IkSolutionSet& out,
                 SimdLevel level) noexcept {
    return s.allFromBranches(f, seed, b, count, out, level);
  }
  static int nearest(const Solver& s, const KDL::Frame& f, const double* seed, const Branches& b, int count, double* q,
                     SimdLevel level) noexcept {
    return s.nearestFromBranches(f, seed, b, count, q, level);
  }
  static BranchLimits limits(const Solver& s) noexcept { return s.branchLimits(); }
  static double wristSigma(const Solver& s) noexcept { return s.wrist_sigma_; }
  static bool inLimits(const Solver& s, const double* q) noexcept {
    bool in = true;
    for (unsigned j = 0; j < 6 && in; ++j) in = !(q[j] < s.q_min_[j] || q[j] > s.q_max_[j]);
    return in;
  }
};

namespace {

using Access = detail::BatchAccess;

constexpr std::size_t kChunk = 32;         // targets per kernel call: their branches stay in L1 (16 KiB)
constexpr std::size_t kTask = 8 * kChunk;  // targets a worker takes at a time

// One batch's inputs and outputs; a worker solves [begin, end) of it.
struct Job {
  const ChainIkSolverPos_Analytic* solver = nullptr;
  const KDL::Frame* frames = nullptr;  // the targets as frames, or
  FrameRows rows;                      // as matrices
  std::size_t n = 0;
  BatchSeeds seeds;
  IkSolutionSet* all_sets = nullptr;         // solveAllBatch into sets, or
  const BranchArrays* all_arrays = nullptr;  // into arrays
  const NearestArrays* nearest = nullptr;    // solveNearestBatch
  int* codes = nullptr;
  SimdLevel level = SimdLevel::scalar;
  double one_seed[6] = {};  // the single seed, copied: q may be the caller's seed array (solved in place)
  // The fused SIMD kernel (OPW at level sse2, avx2 or avx512): its plan, where it reads and where it writes.
  bool fused = false;
  detail::FusedPlan plan;
  detail::LaneInput lane_in{};
  detail::LaneOutput lane_out{};
  const double* seed(std::size_t i) const noexcept {
    return seeds.count == 0 ? nullptr : seeds.count == 1 ? one_seed : seeds.q + 6 * i;
  }
};

// A worker's scratch, made once per worker (not per target).
struct Workspace {
  std::uint32_t rare[kChunk];  // the targets the fused kernel leaves to the scalar solver
  std::size_t index[kChunk];
  KDL::Frame frames[kChunk];  // the chunk's targets made from rows
  KDL::Frame tips[kChunk];
  double seeds[6 * kChunk];
  Branches branches[kChunk];
  int counts[kChunk];
  IkSolutionSet set;  // one target's set on its way into the caller's arrays
};

// Set \p set of target \p i into the caller's arrays.
void scatter(const BranchArrays& a, std::size_t i, const IkSolutionSet& set) noexcept {
  for (std::size_t b = 0; b < 8; ++b) {
    const IkSolution& s = set.solutions[b];
    const std::size_t k = 8 * i + b;
    if (a.q)
      for (std::size_t j = 0; j < 6; ++j) a.q[6 * k + j] = s.valid ? s.q[j] : a.invalid_q;
    if (a.valid) a.valid[k] = s.valid;
    if (a.in_limits) a.in_limits[k] = s.in_limits;
    if (a.status) a.status[k] = s.status;
    if (a.turn) a.turn[k] = s.turn;
    if (a.singular) a.singular[k] = static_cast<std::uint8_t>(s.singular);
  }
}

// What a target whose inputs or solver fail gets (besides its code).
void writeFailure(const Job& job, std::size_t i, Workspace& w) noexcept {
  if (job.all_sets) job.all_sets[i] = IkSolutionSet{};
  if (job.all_arrays) scatter(*job.all_arrays, i, w.set = IkSolutionSet{});
  if (const NearestArrays* a = job.nearest) {
    if (a->status) a->status[i] = -1;
    if (a->branch) a->branch[i] = -1;
    if (a->turn) a->turn[i] = 0;
    if (a->in_limits) a->in_limits[i] = false;
  }
}

// The Status and branch of nearest solution \p q: the branch of CartToJntAll seeded with q that q is (mod 2π).
// The kernel's branches depend on the seed only through the free joints: re-solved only when there are any.
void classifyNearest(const Job& job, std::size_t i, const KDL::Frame& tip, const double* q, Branches& branches,
                     int count, Workspace& w) noexcept {
  const ChainIkSolverPos_Analytic& s = *job.solver;
  unsigned free = 0;
  for (const Branch& b : branches) free |= b.free;
  if (free) Access::kernel(s).solveBatch(job.level, &tip, 1, q, 6, &branches, &count, Access::tolerances(s));
  Access::all(s, tip, q, branches, count, w.set, job.level);
  const int branch = branchOf(w.set, q);
  const int status = branch < 0 ? -1 : w.set.solutions[static_cast<std::size_t>(branch)].status;
  if (job.nearest->status) job.nearest->status[i] = static_cast<std::int8_t>(status);
  if (job.nearest->branch) job.nearest->branch[i] = static_cast<std::int8_t>(branch);
}

// Target \p i after the kernel: its code, and its results where the caller wants them.
void finish(const Job& job, std::size_t i, const KDL::Frame& tip, Branches& branches, int count,
            Workspace& w) noexcept {
  const ChainIkSolverPos_Analytic& s = *job.solver;
  const double* seed = job.seed(i);
  if (job.all_sets) {
    job.codes[i] = Access::all(s, tip, seed, branches, count, job.all_sets[i], job.level);
  } else if (job.all_arrays) {
    job.codes[i] = Access::all(s, tip, seed, branches, count, w.set, job.level);
    scatter(*job.all_arrays, i, w.set);
  } else {
    const NearestArrays& a = *job.nearest;
    double* q = a.q + 6 * i;
    job.codes[i] = Access::nearest(s, tip, seed, branches, count, q, job.level);
    if (job.codes[i] < 0) return writeFailure(job, i, w);
    if (a.turn) a.turn[i] = conventions::kukaTurn(q);
    if (a.in_limits) a.in_limits[i] = Access::inLimits(s, q);
    if (a.status || a.branch) classifyNearest(job, i, tip, q, branches, count, w);
  }
}

// Solves targets [begin, end) (at most kChunk) through the method's kernel: the inputs checked, the good ones
// through the kernel together (in place when all are good, the common case; else gathered into \p w), then the
// solver's steps after the kernel per target.
void solveKernelChunk(const Job& job, std::size_t begin, std::size_t end, Workspace& w, SimdLevel level) noexcept {
  const ChainIkSolverPos_Analytic& s = *job.solver;
  const KDL::Frame* targets = job.frames ? job.frames + begin : w.frames;
  if (!job.frames)
    for (std::size_t i = begin; i < end; ++i) w.frames[i - begin] = frameFromRows(job.rows.data + job.rows.stride * i);
  std::size_t m = 0;
  for (std::size_t i = begin; i < end; ++i) {
    if (const int e = Access::checkInputs(s, targets[i - begin], job.seed(i))) {
      job.codes[i] = e;
      writeFailure(job, i, w);
      continue;
    }
    w.index[m++] = i;
  }
  const bool seeded = job.seeds.count != 0;
  const KDL::Frame* tips = targets;
  const double* seeds = seeded ? job.seed(begin) : nullptr;
  std::size_t stride = job.seeds.count == 1 ? 0 : 6;
  if (m < end - begin) {  // some failed their check: gather the others
    for (std::size_t k = 0; k < m; ++k) {
      w.tips[k] = targets[w.index[k] - begin];
      if (seeded) std::copy(job.seed(w.index[k]), job.seed(w.index[k]) + 6, w.seeds + 6 * k);
    }
    tips = w.tips;
    seeds = seeded ? w.seeds : nullptr;
    stride = 6;
  }
  Access::kernel(s).solveBatch(level, tips, m, seeds, stride, w.branches, w.counts, Access::tolerances(s));
  for (std::size_t k = 0; k < m; ++k) finish(job, w.index[k], tips[k], w.branches[k], w.counts[k], w);
}

// Solves targets [begin, end) (at most kChunk): all in the fused SIMD kernel but the few it lists (solved as
// the other methods' targets are), or through the method's kernel.
void solveChunk(const Job& job, std::size_t begin, std::size_t end, Workspace& w) noexcept {
  if (!job.fused) return solveKernelChunk(job, begin, end, w, job.level);
  const std::size_t n_rare = detail::opwFusedBatch(job.plan, job.lane_in, job.lane_out, begin, end, w.rare);
  for (std::size_t r = 0; r < n_rare; ++r)  // (rare for the SIMD kernel too: straight to the one-pose kernel)
    solveKernelChunk(job, w.rare[r], w.rare[r] + 1, w, SimdLevel::scalar);
}

// Runs \p job on the pool, kTask targets at a time, in chunks of kChunk.
unsigned runJob(const Job& job, const BatchOptions& options) {
  // Every worker's scratch made here, so that a failed allocation is the caller's exception.
  const std::unique_ptr<Workspace[]> space(new Workspace[core::detail::parallelWorkers(job.n, options.threads, kTask)]);
  const auto body = [&job, &space](std::size_t begin, std::size_t end, unsigned worker) {
    for (std::size_t c = begin; c < end; c += kChunk) solveChunk(job, c, std::min(end, c + kChunk), space[worker]);
  };
  return core::detail::parallelFor(job.n, options.threads, kTask, body, options.progress);
}

void checkArrays(const void* targets, std::size_t n, const BatchSeeds& seeds, const void* out, const int* codes,
                 const char* what) {
  if (n == 0) return;
  if (!targets || !out || !codes)
    throw std::invalid_argument(std::string("kuka_kdl::ik::") + what + ": null targets, output or codes array");
  if (seeds.count != 0 && seeds.count != 1 && seeds.count != n)
    throw std::invalid_argument(std::string("kuka_kdl::ik::") + what + ": " + std::to_string(seeds.count) +
                                " seeds for " + std::to_string(n) + " targets (0, 1 or one per target)");
  if (seeds.count != 0 && !seeds.q) throw std::invalid_argument(std::string("kuka_kdl::ik::") + what + ": null seeds");
}

void checkRows(const FrameRows& rows, std::size_t n, const char* what) {
  if (n > 0 && rows.stride < 16)
    throw std::invalid_argument(std::string("kuka_kdl::ik::") + what + ": a stride of " + std::to_string(rows.stride) +
                                " doubles between 4x4 targets (at least 16)");
}

void checkNeedsSeed(std::size_t n, const BatchSeeds& seeds) {
  if (n > 0 && seeds.count == 0)
    throw std::invalid_argument("kuka_kdl::ik::solveNearestBatch: a seed is needed (one, or one per target)");
}

// The fused kernel's plan and plain-data views of \p job, where the method has one (OPW) at this level.
void planFused(Job& job) noexcept {
  const ChainIkSolverPos_Analytic& s = *job.solver;
  const KernelModel* model = Access::kernel(s).fusedModel();
  job.fused = job.n > 0 && model &&
              detail::makeFusedPlan(*model, Access::tolerances(s), Access::limits(s), job.level, job.plan);
  if (!job.fused) return;
  using Out = detail::LaneOutput;
  const double* seeds = job.seeds.count == 0 ? nullptr : job.seeds.count == 1 ? job.one_seed : job.seeds.q;
  const std::size_t seed_stride = job.seeds.count == 1 ? 0 : 6;
  if (job.frames)
    job.lane_in = {reinterpret_cast<const double*>(job.frames), sizeof(KDL::Frame) / sizeof(double), false, seeds,
                   seed_stride};
  else
    job.lane_in = {job.rows.data, job.rows.stride, true, seeds, seed_stride};
  // Aligned wrists in the lanes (each lane's own seed for the nearest solution or per-target seeds).
  detail::planFreeWrist(job.plan, seeds, job.nearest || job.seeds.count > 1, Access::wristSigma(s));
  Out& o = job.lane_out;
  o = Out{};
  o.codes = job.codes;
  if (job.all_sets) {  // (the call's arrays: checked non-null for n > 0)
    o.mode = Out::all_sets;
    o.sets = reinterpret_cast<unsigned char*>(job.all_sets);
  } else if (const BranchArrays* a = job.all_arrays) {
    o.mode = Out::all_arrays;
    o.q = a->q, o.invalid_q = a->invalid_q, o.valid = a->valid, o.in_limits = a->in_limits;
    o.status = a->status, o.turn = a->turn, o.singular = a->singular;
  } else {
    const NearestArrays& n = *job.nearest;
    o.mode = Out::nearest;
    o.q = n.q, o.near_status = n.status, o.near_branch = n.branch, o.near_turn = n.turn;
    o.near_in_limits = n.in_limits;
  }
}

BatchSummary run(Job& job, const BatchOptions& options) {
  if (job.seeds.count == 1) std::copy(job.seeds.q, job.seeds.q + 6, job.one_seed);
  BatchSummary summary;
  summary.simd = job.level = effectiveSimdLevel(options.simd);
  summary.threads = 0;
  if (const int e = Access::readiness(*job.solver)) {
    const auto w = std::make_unique<Workspace>();
    for (std::size_t i = 0; i < job.n; ++i) {
      job.codes[i] = e;
      writeFailure(job, i, *w);
    }
    if (options.progress) options.progress(job.n, job.n);
  } else {
    planFused(job);
    summary.threads = runJob(job, options);
  }
  for (std::size_t i = 0; i < job.n; ++i) ++(job.codes[i] >= 0 ? summary.solved : summary.failed);
  return summary;
}

}  // namespace

namespace {

// |remainder(d, 2π)| < 1e-6. remainder() is d itself for |d| <= π (the quotient rounds to 0): only a larger
// difference pays for it, and the answer is the same bit for bit.
bool sameAngle(double d) noexcept {
  const double a = std::abs(d);
  return a <= core::kPi ? a < 1e-6 : std::abs(std::remainder(d, core::kTwoPi)) < 1e-6;
}

}  // namespace

KDL::Frame frameFromRows(const double* m) noexcept {
  return KDL::Frame(KDL::Rotation(m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]),
                    KDL::Vector(m[3], m[7], m[11]));
}

int branchOf(const IkSolutionSet& set, const double* q) noexcept {
  int branch = -1;
  for (const IkSolution& sol : set.solutions) {
    bool same = sol.valid;
    for (unsigned j = 0; j < 6 && same; ++j) same = sameAngle(sol.q[j] - q[j]);
    if (same) branch = sol.branch;
  }
  return branch;
}

BatchSummary solveAllBatch(const ChainIkSolverPos_Analytic& solver, const KDL::Frame* targets, std::size_t n,
                           IkSolutionSet* out, int* codes, const BatchSeeds& seeds, const BatchOptions& options) {
  checkArrays(targets, n, seeds, out, codes, "solveAllBatch");
  Job job;
  job.solver = &solver, job.frames = targets, job.n = n, job.seeds = seeds, job.all_sets = out, job.codes = codes;
  return run(job, options);
}

BatchSummary solveNearestBatch(const ChainIkSolverPos_Analytic& solver, const KDL::Frame* targets, std::size_t n,
                               const BatchSeeds& seeds, double* q_out, int* codes, const BatchOptions& options) {
  checkArrays(targets, n, seeds, q_out, codes, "solveNearestBatch");
  checkNeedsSeed(n, seeds);
  const NearestArrays arrays{q_out, codes};
  Job job;
  job.solver = &solver, job.frames = targets, job.n = n, job.seeds = seeds, job.nearest = &arrays, job.codes = codes;
  return run(job, options);
}

BatchSummary solveAllBatch(const ChainIkSolverPos_Analytic& solver, const FrameRows& targets, std::size_t n,
                           const BranchArrays& out, const BatchSeeds& seeds, const BatchOptions& options) {
  checkArrays(targets.data, n, seeds, out.codes, out.codes, "solveAllBatch");
  checkRows(targets, n, "solveAllBatch");
  Job job;
  job.solver = &solver, job.rows = targets, job.n = n, job.seeds = seeds, job.all_arrays = &out, job.codes = out.codes;
  return run(job, options);
}

BatchSummary solveNearestBatch(const ChainIkSolverPos_Analytic& solver, const FrameRows& targets, std::size_t n,
                               const BatchSeeds& seeds, const NearestArrays& out, const BatchOptions& options) {
  checkArrays(targets.data, n, seeds, out.q, out.codes, "solveNearestBatch");
  checkRows(targets, n, "solveNearestBatch");
  checkNeedsSeed(n, seeds);
  Job job;
  job.solver = &solver, job.rows = targets, job.n = n, job.seeds = seeds, job.nearest = &out, job.codes = out.codes;
  return run(job, options);
}

}  // namespace kuka_kdl::ik
