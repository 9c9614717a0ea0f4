// IkSolver.solve and solve_all on stacks of targets: the library's plain-data batch IK (ik/batch.hpp) in
// chunks, reading the targets' array and writing the result arrays directly (on the worker threads), the GIL
// released while a chunk is solved, signals and the progress callback handled between chunks.
#include "ik_solver.hpp"

#include <algorithm>
#include <chrono>
#include <initializer_list>
#include <limits>
#include <vector>

namespace kuka_kdl::python {

namespace {

// Targets per release of the GIL, between which Ctrl-C and progress are handled: ~15 ms of an analytic
// solver on one core; KDL's numeric solvers take ~1 ms per target, so theirs is far smaller.
constexpr std::size_t kChunk = 1 << 16;
constexpr std::size_t kNumericChunk = 256;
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
  // A copy: the seeds are read without the GIL, while another thread could resize the caller's array.
  s.rows = DoubleArray(py::array(toJointRows(seed, dof, what, &batch)).attr("copy")());
  s.count = batch ? static_cast<std::size_t>(s.rows.shape(0)) : 1;
  if (batch && s.count != n)
    throw py::value_error(std::string(what) + ": " + std::to_string(s.count) + " seeds for " + std::to_string(n) +
                          " targets (give one seed (6,) or one per target (N, 6))");
  return s;
}

// Between chunks, with the GIL: Ctrl-C, then the caller's progress.
void betweenChunks(const PyBatchOptions& o, std::size_t done, std::size_t total) {
  checkSignals();
  if (!o.progress.is_none()) o.progress(done, total);
}

// solve_all(out=...): an earlier stack's IkSolutions, its arrays checked to fit n targets (checkedBuffers,
// again before every write).
py::object checkedOutput(const py::object& given, std::size_t n) {
  if (!py::isinstance<PyIkSolutions>(given))
    throw py::type_error("solve_all: out: expected an IkSolutions or None, got " +
                         std::string(py::str(given.get_type().attr("__name__"))));
  const PyIkSolutions& r = given.cast<const PyIkSolutions&>();
  if (!r.batch)
    throw py::value_error("solve_all: out: expected the IkSolutions of a stack of " + std::to_string(n) +
                          " targets, got that of one target");
  checkedBuffers(r, n, "solve_all");
  return given;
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

// Arrays the workers read or write without the GIL, held for that time: a reference each (a progress
// callback or another thread that replaces out.q meanwhile does not free it) and a weak reference each
// (numpy refuses to resize an array that has one, even with refcheck=False). Made and ended with the GIL.
class HeldArrays {
 public:
  explicit HeldArrays(std::initializer_list<py::handle> arrays) {
    for (const py::handle a : arrays) {
      strong_.push_back(py::reinterpret_borrow<py::object>(a));
      weak_.emplace_back(a);
    }
  }

 private:
  std::vector<py::object> strong_;
  std::vector<py::weakref> weak_;
};

// NaN for the joint values of the targets with an error code, which the batch leaves as they were: a pass
// over the codes after the batch (4 bytes a target, the rare failures written), not a fill of every q
// before it (48 bytes a target, the fresh array's pages first touched on the calling thread).
void invalidateFailures(double* q, unsigned dof, const int* codes, std::size_t n) noexcept {
  for (std::size_t i = 0; i < n; ++i)
    if (codes[i] < 0) std::fill_n(q + dof * i, dof, kNan);
}

// Rows \p offset … of \p out (from checkedBuffers, the GIL held since) as the batch's output arrays.
ik::BranchArrays branchArrays(const SolutionBuffers& out, std::size_t offset) {
  ik::BranchArrays a;
  a.q = out.q + 48 * offset;
  a.valid = out.valid + 8 * offset, a.in_limits = out.in_limits + 8 * offset;
  a.status = out.status + 8 * offset, a.turn = out.turn + 8 * offset, a.singular = out.singular + 8 * offset;
  a.codes = out.code + offset;
  a.invalid_q = kNan;
  return a;
}

}  // namespace

py::tuple solveStack(PyIkSolver& s, const DoubleArray& targets, py::handle seed, const PyBatchOptions& o) {
  const auto n = static_cast<std::size_t>(targets.shape(0));
  const std::size_t chunk = s.analytic() ? kChunk : kNumericChunk;
  const unsigned dof = s.dof();
  Seeds seeds = seedsOf(seed, n, dof, "solve: seed");
  if (seeds.count == 0) {  // the batch needs a seed: zeros
    seeds.rows = DoubleArray(static_cast<py::ssize_t>(dof));
    std::fill_n(seeds.rows.mutable_data(), dof, 0.0);
    seeds.count = 1;
  }
  py::array_t<double> q({static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(dof)});
  py::array_t<int> codes(static_cast<py::ssize_t>(n));
  double* const q_data = q.mutable_data();
  int* const code_data = codes.mutable_data();
  std::vector<KDL::Frame> frames(s.analytic() ? 0 : std::min(kNumericChunk, n));
  const ik::BatchOptions b = cppOptions(o);
  for (std::size_t done = 0; done < n;) {
    const std::size_t end = std::min(done + chunk, n), m = end - done;
    const ik::BatchSeeds sd = seeds.chunk(done, m);
    if (s.analytic()) {
      const HeldArrays held{targets};  // the caller's targets, read in place
      const ik::FrameRows rows{targets.data() + 16 * done, 16};
      py::gil_scoped_release nogil;
      ik::solveNearestBatch(*s.analytic(), rows, m, sd, ik::NearestArrays{q_data + dof * done, code_data + done}, b);
      invalidateFailures(q_data + dof * done, dof, code_data + done, m);
    } else {
      framesOf(targets, done, m, frames.data());  // (the caller's array, read with the GIL)
      py::gil_scoped_release nogil;
      numericChunk(s, frames.data(), m, sd, q_data + dof * done, code_data + done);
    }
    done = end;
    betweenChunks(o, done, n);
  }
  return py::make_tuple(std::move(q), std::move(codes));
}

py::object solveAllStack(PyIkSolver& s, const DoubleArray& targets, py::handle seed, const PyBatchOptions& o) {
  const ik::ChainIkSolverPos_Analytic& a = s.requireAnalytic("solve_all");
  const auto n = static_cast<std::size_t>(targets.shape(0));
  const Seeds seeds = seedsOf(seed, n, s.dof(), "solve_all: seed");
  py::object result = o.out.is_none() ? py::cast(newSolutions(n)) : checkedOutput(o.out, n);
  PyIkSolutions& out = result.cast<PyIkSolutions&>();
  const ik::BatchOptions b = cppOptions(o);
  ik::BatchSummary summary;
  for (std::size_t done = 0; done < n;) {
    const std::size_t end = std::min(done + kChunk, n), m = end - done;
    // With the GIL, the arrays as they are now: a progress callback could have replaced or resized one.
    const ik::BranchArrays arrays = branchArrays(checkedBuffers(out, n, "solve_all"), done);
    const ik::FrameRows rows{targets.data() + 16 * done, 16};
    {  // (held only while solved: the progress callback may resize them, and the next check refuses that)
      const HeldArrays held{targets, out.q, out.valid, out.in_limits, out.status, out.turn, out.singular, out.code};
      py::gil_scoped_release nogil;
      summary = ik::solveAllBatch(a, rows, m, arrays, seeds.chunk(done, m), b);
    }
    done = end;
    betweenChunks(o, done, n);
  }
  out.simd = py::str(ik::simdLevelName(n ? summary.simd : ik::effectiveSimdLevel(o.simd)));
  out.threads = py::int_(n ? summary.threads : 1U);
  return result;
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
        // (with the GIL: CartToJntAll writes the solver's error member, which no other call may share)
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
