// Batch IK (kuka_kdl/ik/batch.hpp): targets in chunks through the method's batch kernel, then the
// solver's own post-kernel steps (free joints, limits, Status and Turn, the nearest branch) per target,
// on worker threads that take chunks from a shared counter.
#include <kuka_kdl/ik/batch.hpp>

#include "kernels/kernel.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <memory>
#include <stdexcept>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

namespace kuka_kdl::ik {

struct detail::BatchAccess {
  using Solver = ChainIkSolverPos_Analytic;
  static int readiness(const Solver& s) noexcept { return s.readiness(); }
  static int checkInputs(const Solver& s, const KDL::Frame& f, const double* seed) noexcept {
    return s.checkInputs(f, seed);
  }
  static const Kernel& kernel(const Solver& s) noexcept { return s.kernel(); }
  static const Tolerances& tolerances(const Solver& s) noexcept { return s.options_.tolerances; }
  static int all(const Solver& s, const KDL::Frame& f, const double* seed, Branches& b, int count,
                 IkSolutionSet& out, SimdLevel level) noexcept {
    return s.allFromBranches(f, seed, b, count, out, level);
  }
  static int nearest(const Solver& s, const KDL::Frame& f, const double* seed, const Branches& b, int count,
                     double* q, SimdLevel level) noexcept {
    return s.nearestFromBranches(f, seed, b, count, q, level);
  }
};

namespace {

using Access = detail::BatchAccess;

constexpr std::size_t kChunk = 32;         // targets per kernel call: their branches stay in L1 (16 KiB)
constexpr std::size_t kTask = 8 * kChunk;  // targets a worker takes at a time

// One batch's inputs and outputs; a worker solves [begin, end) of it.
struct Job {
  const ChainIkSolverPos_Analytic* solver;
  const KDL::Frame* targets;
  std::size_t n;
  BatchSeeds seeds;
  IkSolutionSet* all_out;  // solveAllBatch
  double* q_out;           // solveNearestBatch
  int* codes;
  SimdLevel level;
  double one_seed[6];  // the single seed, copied: q_out may be the caller's seed array (solved in place)
  const double* seed(std::size_t i) const noexcept {
    return seeds.count == 0 ? nullptr : seeds.count == 1 ? one_seed : seeds.q + 6 * i;
  }
};

// A worker's scratch, made once per worker (not per target).
struct Workspace {
  std::size_t index[kChunk];
  KDL::Frame tips[kChunk];
  double seeds[6 * kChunk];
  Branches branches[kChunk];
  int counts[kChunk];
};

// Solves targets [begin, end) (at most kChunk): the inputs checked, the good ones through the kernel
// together (in place when all are good, the common case; else gathered into \p w).
void solveChunk(const Job& job, std::size_t begin, std::size_t end, Workspace& w) noexcept {
  const ChainIkSolverPos_Analytic& s = *job.solver;
  std::size_t m = 0;
  for (std::size_t i = begin; i < end; ++i) {
    if (const int e = Access::checkInputs(s, job.targets[i], job.seed(i))) {
      job.codes[i] = e;
      if (job.all_out) job.all_out[i] = IkSolutionSet{};
      continue;
    }
    w.index[m++] = i;
  }
  const bool seeded = job.seeds.count != 0;
  const KDL::Frame* tips = job.targets + begin;
  const double* seeds = seeded ? job.seed(begin) : nullptr;
  std::size_t stride = job.seeds.count == 1 ? 0 : 6;
  if (m < end - begin) {  // some failed their check: gather the others
    for (std::size_t k = 0; k < m; ++k) {
      w.tips[k] = job.targets[w.index[k]];
      if (seeded) std::copy(job.seed(w.index[k]), job.seed(w.index[k]) + 6, w.seeds + 6 * k);
    }
    tips = w.tips;
    seeds = seeded ? w.seeds : nullptr;
    stride = 6;
  }
  Access::kernel(s).solveBatch(job.level, tips, m, seeds, stride, w.branches, w.counts, Access::tolerances(s));
  for (std::size_t k = 0; k < m; ++k) {
    const std::size_t i = w.index[k];
    const double* seed = job.seed(i);
    job.codes[i] = job.all_out ? Access::all(s, tips[k], seed, w.branches[k], w.counts[k], job.all_out[i], job.level)
                               : Access::nearest(s, tips[k], seed, w.branches[k], w.counts[k], job.q_out + 6 * i,
                                                 job.level);
  }
}

void solveRange(const Job& job, std::size_t begin, std::size_t end, Workspace& w) noexcept {
  for (std::size_t c = begin; c < end; c += kChunk) solveChunk(job, c, std::min(end, c + kChunk), w);
}

unsigned workerCount(unsigned requested, std::size_t n) {
  unsigned w = requested == 0 ? std::max(1u, std::thread::hardware_concurrency()) : requested;
  const std::size_t tasks = (n + kTask - 1) / kTask;  // no more workers than tasks
  return static_cast<unsigned>(std::max<std::size_t>(1, std::min<std::size_t>(w, tasks)));
}

// Runs \p job on the workers: each takes the next kTask targets until none is left; the calling thread
// is one of them and reports progress between its tasks.
unsigned runJob(const Job& job, const BatchOptions& options) {
  std::atomic<std::size_t> next{0}, done{0};
  const unsigned wanted = workerCount(options.threads, job.n);
  // Every worker's scratch made here, so that a failed allocation is the caller's exception.
  const std::unique_ptr<Workspace[]> space(new Workspace[wanted]);
  const auto work = [&job, &next, &done](Workspace* w, const std::function<void()>& between) {
    for (;;) {
      const std::size_t b = next.fetch_add(kTask, std::memory_order_relaxed);
      if (b >= job.n) return;
      const std::size_t e = std::min(job.n, b + kTask);
      solveRange(job, b, e, *w);
      done.fetch_add(e - b, std::memory_order_relaxed);
      if (between) between();
    }
  };
  std::size_t reported = 0;
  const std::size_t step = std::max<std::size_t>(1, job.n / 100);
  const std::function<void()> report = [&] {
    const std::size_t d = done.load(std::memory_order_relaxed);
    if (d >= reported + step && d < job.n) options.progress(reported = d, job.n);
  };
  const std::function<void()> mine = options.progress ? report : std::function<void()>();
  std::vector<std::thread> workers;
  workers.reserve(wanted);
  for (unsigned t = 1; t < wanted; ++t) {
    try {
      workers.emplace_back(work, &space[t], std::function<void()>());
    } catch (...) {  // no more threads to be had: the ones running share the work
      break;
    }
  }
  std::exception_ptr failure;  // from the progress callback: the workers stop after their task, then it is rethrown
  try {
    work(&space[0], mine);
  } catch (...) {
    failure = std::current_exception();
    next.store(job.n);
  }
  for (std::thread& t : workers) t.join();
  if (failure) std::rethrow_exception(failure);
  if (options.progress) options.progress(job.n, job.n);
  return static_cast<unsigned>(workers.size() + 1);
}

void checkArrays(const KDL::Frame* targets, std::size_t n, const BatchSeeds& seeds, const void* out,
                 const int* codes, const char* what) {
  if (n == 0) return;
  if (!targets || !out || !codes)
    throw std::invalid_argument(std::string("kuka_kdl::ik::") + what + ": null targets, output or codes array");
  if (seeds.count != 0 && seeds.count != 1 && seeds.count != n)
    throw std::invalid_argument(std::string("kuka_kdl::ik::") + what + ": " + std::to_string(seeds.count) +
                                " seeds for " + std::to_string(n) + " targets (0, 1 or one per target)");
  if (seeds.count != 0 && !seeds.q) throw std::invalid_argument(std::string("kuka_kdl::ik::") + what + ": null seeds");
}

BatchSummary run(Job& job, const BatchOptions& options) {
  if (job.seeds.count == 1) std::copy(job.seeds.q, job.seeds.q + 6, job.one_seed);
  BatchSummary summary;
  summary.simd = job.level = effectiveSimdLevel(options.simd);
  summary.threads = 0;
  if (const int e = Access::readiness(*job.solver)) {
    for (std::size_t i = 0; i < job.n; ++i) {
      job.codes[i] = e;
      if (job.all_out) job.all_out[i] = IkSolutionSet{};
    }
    if (options.progress) options.progress(job.n, job.n);
  } else {
    summary.threads = runJob(job, options);
  }
  for (std::size_t i = 0; i < job.n; ++i) ++(job.codes[i] >= 0 ? summary.solved : summary.failed);
  return summary;
}

}  // namespace

BatchSummary solveAllBatch(const ChainIkSolverPos_Analytic& solver, const KDL::Frame* targets, std::size_t n,
                           IkSolutionSet* out, int* codes, const BatchSeeds& seeds, const BatchOptions& options) {
  checkArrays(targets, n, seeds, out, codes, "solveAllBatch");
  Job job{&solver, targets, n, seeds, out, nullptr, codes, SimdLevel::scalar, {}};
  return run(job, options);
}

BatchSummary solveNearestBatch(const ChainIkSolverPos_Analytic& solver, const KDL::Frame* targets, std::size_t n,
                               const BatchSeeds& seeds, double* q_out, int* codes, const BatchOptions& options) {
  checkArrays(targets, n, seeds, q_out, codes, "solveNearestBatch");
  if (n > 0 && seeds.count == 0)
    throw std::invalid_argument("kuka_kdl::ik::solveNearestBatch: a seed is needed (one, or one per target)");
  Job job{&solver, targets, n, seeds, nullptr, q_out, codes, SimdLevel::scalar, {}};
  return run(job, options);
}

}  // namespace kuka_kdl::ik
