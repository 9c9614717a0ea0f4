// kuka_kdl.IkSolver's C++ side, shared by py_ik.cpp (one target) and py_ik_batch.cpp (stacks of targets).
#pragma once

#include "bindings.hpp"

#include <kuka_kdl/ik/batch.hpp>
#include <kuka_kdl/ik/factory.hpp>

#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace kuka_kdl::python {

/// A solver made by ik::makeIkSolver for a chain (it owns its copy of the chain).
class PyIkSolver {
 public:
  PyIkSolver(const PyChain& chain, const std::string& method, const std::string& metric);

  const std::string& method() const noexcept { return handle_.name; }
  unsigned dof() const noexcept { return dof_; }
  const PyChain& chain() const noexcept { return chain_; }
  /// The analytic solver, or null for KDL's numeric ones.
  ik::ChainIkSolverPos_Analytic* analytic() const noexcept { return analytic_; }
  /// The analytic solver; raises TypeError naming \p call for a numeric one.
  ik::ChainIkSolverPos_Analytic& requireAnalytic(const char* call) const;
  KDL::ChainIkSolverPos& solver() const noexcept { return *handle_.solver; }
  /// Held around every call of a numeric solver (they keep state between calls; a batch runs without the GIL).
  std::mutex& numericMutex() const noexcept { return numeric_mutex_; }
  std::string codeText(int code) const { return handle_.solver->strError(code); }

 private:
  PyChain chain_;
  ik::IkSolverHandle handle_;
  ik::ChainIkSolverPos_Analytic* analytic_ = nullptr;
  unsigned dof_ = 0;
  mutable std::mutex numeric_mutex_;
};

/// The result of solve_all. A stack's arrays ((N, 8, 6), (N, 8) ...) are filled by the batch; one target's
/// ((8, 6), (8,) ...) are made from \c set when first read (a call that reads one of them pays for one).
struct PyIkSolutions {
  py::object q, valid, in_limits, status, turn, singular, code;
  py::object simd = py::none(), threads = py::none();  ///< batch only: what ran
  bool batch = false;
  std::shared_ptr<const ik::IkSolutionSet> set;  ///< one target: the solver's result
};

/// The array \p field ("q", "valid", ...) of \p r, made from r.set on first use.
py::object solutionsField(PyIkSolutions& r, py::object PyIkSolutions::*field);

/// The arrays of a stack of \p n solution sets ((n, 8, 6), (n, 8) ..., codes (n,)).
PyIkSolutions newSolutions(std::size_t n);
/// The data of the arrays of a stack's solutions, valid only while the GIL is held: another thread, or a
/// progress callback, may resize or replace an array's memory whenever the GIL is released (unless the
/// arrays are held meanwhile, as py_ik_batch.cpp does while the batch writes into them).
struct SolutionBuffers {
  double* q;
  bool *valid, *in_limits;
  std::uint8_t *status, *turn, *singular;
  int* code;
};
/// The arrays of \p s checked, as they are now, to be those of \p n targets (shapes (n, 8, 6), (n, 8) ...,
/// (n,); dtypes float64, bool, uint8, int32; C-contiguous, aligned, writable, no two sharing memory): their
/// data. Call it with the GIL before every write (an out= array may have changed since the last call).
/// \throws TypeError (not an array, another dtype) or ValueError naming \p who and the field ("solve_all:
/// out.q: expected shape (3, 8, 6) float64 C-contiguous writable, got (1, 8, 6) float64").
SolutionBuffers checkedBuffers(const PyIkSolutions& s, std::size_t n, const std::string& who);

/// kuka_kdl.load_solver_plugin and kuka_kdl.SolverPluginError (py_ik_plugins.cpp); bindIk calls it.
void bindIkPlugins(py::module_& m);

/// "automatic", "scalar", "sse2", "avx2", "avx512" -> the level; ValueError otherwise.
ik::SimdLevel simdFromName(const std::string& name);

/// How a stack of targets runs (IkSolver.solve / solve_all with T of shape (N, 4, 4)).
struct PyBatchOptions {
  unsigned threads = 1;  ///< 0: all cores
  ik::SimdLevel simd = ik::SimdLevel::automatic;
  py::object progress;  ///< None or a callable(done, total), called between chunks with the GIL
  py::object out;       ///< None, or the IkSolutions of an earlier stack of the same size, overwritten
};

/// solve() of a stack: (q (N, dof), codes (N,)), NaN rows where the code is an error; the GIL released
/// while the solver runs, Ctrl-C (and an exception from progress) stopping it between chunks.
/// \p targets: an (N, 4, 4) array (toMatrixArray), converted to frames chunk by chunk.
py::tuple solveStack(PyIkSolver& s, const DoubleArray& targets, py::handle seed, const PyBatchOptions& o);
/// solve_all() of a stack (analytic solvers).
/// solve_all() of a stack (analytic solvers): a new IkSolutions, or \p o.out overwritten and returned.
py::object solveAllStack(PyIkSolver& s, const DoubleArray& targets, py::handle seed, const PyBatchOptions& o);

/// The private _bench_* functions of tests/bench/bench_python.py.
void bindIkBenchmarks(py::module_& m);

}  // namespace kuka_kdl::python
