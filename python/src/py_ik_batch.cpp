// IkSolver.solve and solve_all on stacks of targets: the library's batch IK (ik/batch.hpp) in chunks, the
// GIL released while a chunk is solved, signals and the progress callback handled between chunks.
#include "ik_solver.hpp"

#include <algorithm>
#include <chrono>
#include <limits>

namespace kuka_kdl::python {

namespace {

constexpr std::size_t kChunk = 1 << 16;  // targets per release of the GIL (~30 ms on one core)
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// Seeds of a stack: none, one (dof,) for every target, or one row per target (N, dof).
struct Seeds {
  DoubleArray rows;
  std::size_t count = 0;
  unsigned dof = 6;
  /// The seeds of the chunk of \p size targets from \p offset.
  ik::BatchSeeds chunk(std::size_t offset, std::size_t size) const {
    if (count == 0) return {};
    if (count == 1) return {rows.data(), 1};
    return {rows.data() + dof * offset, size};
  }
};

Seeds seedsOf(py::handle seed, std::size_t n, unsigned dof, const char* what) {
  Seeds s;
  s.dof = dof;
  if (seed.is_none()) return s;
  bool batch = false;
  s.rows = toJointRows(seed, dof, what, &batch);
  s.count = batch ? static_cast<std::size_t>(s.rows.shape(0)) : 1;
  if (batch && s.count != n)
    throw py::value_error(std::string(what) + ": " + std::to_string(s.count) + " seeds for " + std::to_string(n) +
                          " targets (give one seed (6,) or one per target (N, 6))");
  return s;
}

// Between chunks, with the GIL: Ctrl-C, then the caller's progress.
void betweenChunks(const PyBatchOptions& o, std::size_t done, std::size_t total) {
  if (PyErr_CheckSignals() != 0) throw py::error_already_set();
  if (!o.progress.is_none()) o.progress(done, total);
}

// The arrays of solve_all(out=...): an earlier stack's IkSolutions of the same size, or new ones.
PyIkSolutions reusableOutput(const py::object& given, std::size_t n) {
  if (given.is_none()) return newSolutions(n, true);
  if (!py::isinstance<PyIkSolutions>(given)) throw py::type_error("solve_all: out: expected an IkSolutions or None");
  const PyIkSolutions& r = given.cast<const PyIkSolutions&>();
  if (!r.batch || static_cast<std::size_t>(py::len(r.code)) != n)
    throw py::value_error("solve_all: out: the result of a stack of " + std::to_string(n) + " targets is needed");
  PyIkSolutions reused = r;  // the same arrays (shared references)
  return reused;
}

ik::BatchOptions cppOptions(const PyBatchOptions& o) {
  ik::BatchOptions b;
  b.threads = o.threads;
  b.simd = o.simd;
  return b;
}

// A numeric (KDL) solver on a stack: one target after the other, on one thread, without the GIL.
void numericChunk(PyIkSolver& s, const KDL::Frame* targets, std::size_t n, const ik::BatchSeeds& seeds, double* q,
                  int* codes) {
  const unsigned dof = s.dof();
  KDL::JntArray q0(dof), out(dof);
  std::lock_guard<std::mutex> lock(s.numericMutex());
  for (std::size_t i = 0; i < n; ++i) {
    const double* seed = seeds.q ? seeds.q + (seeds.count == 1 ? 0 : dof * i) : nullptr;
    for (unsigned j = 0; j < dof; ++j) q0(j) = seed ? seed[j] : 0.0;
    codes[i] = s.solver().CartToJnt(q0, targets[i], out);
    for (unsigned j = 0; j < dof; ++j) q[dof * i + j] = codes[i] < 0 ? kNan : out(j);
  }
}

}  // namespace

py::tuple solveStack(PyIkSolver& s, const DoubleArray& targets, py::handle seed, const PyBatchOptions& o) {
  const auto n = static_cast<std::size_t>(targets.shape(0));
  std::vector<KDL::Frame> frames(std::min(kChunk, n));
  const unsigned dof = s.dof();
  Seeds seeds = seedsOf(seed, n, dof, "solve: seed");
  if (seeds.count == 0) {  // the batch needs a seed: zeros
    seeds.rows = DoubleArray(static_cast<py::ssize_t>(dof));
    std::fill_n(seeds.rows.mutable_data(), dof, 0.0);
    seeds.count = 1;
  }
  py::array_t<double> q({static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(dof)});
  py::array_t<int> codes(static_cast<py::ssize_t>(n));
  const ik::BatchOptions b = cppOptions(o);
  for (std::size_t done = 0; done < n;) {
    const std::size_t m = std::min(kChunk, n - done);
    const ik::BatchSeeds sd = seeds.chunk(done, m);
    double* qo = q.mutable_data() + dof * done;
    int* co = codes.mutable_data() + done;
    {
      py::gil_scoped_release nogil;
      framesOf(targets, done, m, frames.data());
      if (s.analytic()) {
        std::fill_n(qo, dof * m, kNan);  // left unchanged on an error code
        ik::solveNearestBatch(*s.analytic(), frames.data(), m, sd, qo, co, b);
      } else {
        numericChunk(s, frames.data(), m, sd, qo, co);
      }
    }
    done += m;
    betweenChunks(o, done, n);
  }
  return py::make_tuple(std::move(q), std::move(codes));
}

PyIkSolutions solveAllStack(PyIkSolver& s, const DoubleArray& targets, py::handle seed, const PyBatchOptions& o) {
  const ik::ChainIkSolverPos_Analytic& a = s.requireAnalytic("solve_all");
  const auto n = static_cast<std::size_t>(targets.shape(0));
  std::vector<KDL::Frame> frames(std::min(kChunk, n));
  const Seeds seeds = seedsOf(seed, n, s.dof(), "solve_all: seed");
  PyIkSolutions out = reusableOutput(o.out, n);
  // The solver's own scratch sets; another thread's batch on this solver has them: then a private one.
  std::unique_lock<std::mutex> lock(s.scratchMutex(), std::try_to_lock);
  std::vector<ik::IkSolutionSet> own;
  std::vector<ik::IkSolutionSet>& sets = lock.owns_lock() ? s.scratch() : own;
  if (sets.size() < std::min(kChunk, n)) sets.resize(std::min(kChunk, n));
  std::vector<int> codes(sets.size());
  const ik::BatchOptions b = cppOptions(o);
  const SolutionBuffers buffers = buffersOf(out);
  ik::BatchSummary summary;
  for (std::size_t done = 0; done < n;) {
    const std::size_t m = std::min(kChunk, n - done);
    const ik::BatchSeeds sd = seeds.chunk(done, m);
    {
      py::gil_scoped_release nogil;
      framesOf(targets, done, m, frames.data());
      summary = ik::solveAllBatch(a, frames.data(), m, sets.data(), codes.data(), sd, b);
      writeSolutions(sets.data(), codes.data(), m, done, buffers);
    }
    done += m;
    betweenChunks(o, done, n);
  }
  out.simd = py::str(ik::simdLevelName(n ? summary.simd : ik::effectiveSimdLevel(o.simd)));
  out.threads = py::int_(n ? summary.threads : 1U);
  return out;
}

namespace {

double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

}  // namespace

void bindIkBenchmarks(py::module_& m) {
  using namespace pybind11::literals;
  // The C++ side of tests/bench/bench_python.py's ratios, timed in the same process on the same solver.
  m.def(
      "_bench_cpp_solve_all",
      [](PyIkSolver& s, py::handle t, std::size_t repeats) {
        const KDL::Frame target = toFrame(t, "T");
        ik::ChainIkSolverPos_Analytic& a = s.requireAnalytic("_bench_cpp_solve_all");
        ik::IkSolutionSet set;
        py::gil_scoped_release nogil;
        const auto start = std::chrono::steady_clock::now();
        for (std::size_t i = 0; i < repeats; ++i) a.CartToJntAll(target, set);
        return seconds(start) / static_cast<double>(repeats);
      },
      "solver"_a, "T"_a, "repeats"_a, "Seconds per CartToJntAll call in C++ (benchmarks only).");
  m.def(
      "_bench_cpp_solve_all_batch",
      [](PyIkSolver& s, py::handle t, unsigned threads, bool allocate) {
        bool batch = false;
        const std::vector<KDL::Frame> targets = toFrames(t, "T", &batch);
        const ik::ChainIkSolverPos_Analytic& a = s.requireAnalytic("_bench_cpp_solve_all_batch");
        ik::BatchOptions o;
        o.threads = threads;
        py::gil_scoped_release nogil;
        std::vector<ik::IkSolutionSet> out;
        std::vector<int> codes;
        if (!allocate) out.resize(targets.size()), codes.resize(targets.size());
        const auto start = std::chrono::steady_clock::now();
        if (allocate) out.resize(targets.size()), codes.resize(targets.size());
        ik::solveAllBatch(a, targets.data(), targets.size(), out.data(), codes.data(), {}, o);
        return seconds(start);
      },
      "solver"_a, "T"_a, "threads"_a = 1, "allocate"_a = false,
      "Seconds of ik::solveAllBatch on frames already in C++ (benchmarks only); allocate: the output vector "
      "allocated inside the timing, as a caller with fresh buffers pays it.");
}

}  // namespace kuka_kdl::python
