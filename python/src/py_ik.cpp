// kuka_kdl.IkSolver: the library's position IK solvers by name (ik::makeIkSolver), one target at a time;
// the stacks of targets are in py_ik_batch.cpp.
#include "ik_solver.hpp"

#include <kuka_kdl/conventions/status_turn.hpp>

#include <kdl/solveri.hpp>

#include <pybind11/stl.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>

namespace kuka_kdl::python {

namespace {

using namespace pybind11::literals;
using Analytic = ik::ChainIkSolverPos_Analytic;

PyObject* g_solver_error = nullptr;  // kuka_kdl.IkSolverError

ik::DistanceMetric metricFromName(const std::string& name) {
  if (name == "l2") return ik::DistanceMetric::l2;
  if (name == "max-abs") return ik::DistanceMetric::max_abs;
  if (name == "time") return ik::DistanceMetric::time;
  if (name == "max_abs") {  // the spelling before 0.6: the CLI's --metric max-abs is the one name now
    if (PyErr_WarnEx(PyExc_DeprecationWarning,
                     "IkSolver: metric 'max_abs' is deprecated, use 'max-abs' (as the CLI's --metric)", 1) < 0)
      throw py::error_already_set();
    return ik::DistanceMetric::max_abs;
  }
  throw py::value_error("IkSolver: metric '" + name + "': expected 'l2', 'max-abs' or 'time'");
}

[[noreturn]] void raiseSolverError(const ik::IkSolverHandle& h) {
  py::object exc = py::reinterpret_borrow<py::object>(g_solver_error)(messageText(h.error));
  exc.attr("code") = h.code;
  exc.attr("property") = messageText(h.property);
  PyErr_SetObject(g_solver_error, exc.ptr());
  throw py::error_already_set();
}

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

}  // namespace

PyIkSolver::PyIkSolver(const PyChain& chain, const std::string& method, const std::string& metric) : chain_(chain) {
  const auto& names = ik::ikSolverNames();
  if (std::find(names.begin(), names.end(), method) == names.end()) {
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "'" : ", '") + n + "'";
    raiseText("IkSolver: unknown method '" + method + "'; expected one of " + list);
  }
  ik::SolverOptions options;
  options.metric = metricFromName(metric);
  handle_ = ik::makeIkSolver(method, *chain.chain, options);
  if (!handle_) raiseSolverError(handle_);
  analytic_ = handle_.analytic();
  dof_ = chain.chain->dof();
}

Analytic& PyIkSolver::requireAnalytic(const char* call) const {
  if (!analytic_)
    raiseText(std::string(call) + ": '" + method() +
                  "' is one of KDL's numeric solvers; only the analytic ones (opw, paul, quadratic) give every "
                  "branch, Status and Turn",
              PyExc_TypeError);
  return *analytic_;
}

ik::SimdLevel simdFromName(const std::string& name) {
  for (ik::SimdLevel l : {ik::SimdLevel::automatic, ik::SimdLevel::scalar, ik::SimdLevel::sse2, ik::SimdLevel::avx2,
                          ik::SimdLevel::avx512})
    if (name == ik::simdLevelName(l)) return l;
  throw py::value_error("simd '" + name + "': expected 'automatic', 'scalar', 'sse2', 'avx2' or 'avx512'");
}

PyIkSolutions newSolutions(std::size_t n) {
  PyIkSolutions s;
  s.batch = true;
  const auto rows = static_cast<py::ssize_t>(n);
  s.q = py::array_t<double>({rows, py::ssize_t{8}, py::ssize_t{6}});
  s.valid = py::array_t<bool>({rows, py::ssize_t{8}});
  s.in_limits = py::array_t<bool>({rows, py::ssize_t{8}});
  s.status = py::array_t<std::uint8_t>({rows, py::ssize_t{8}});
  s.turn = py::array_t<std::uint8_t>({rows, py::ssize_t{8}});
  s.singular = py::array_t<std::uint8_t>({rows, py::ssize_t{8}});
  s.code = py::array_t<int>(rows);
  return s;
}

namespace {

// One array of an out= IkSolutions: what it must be, and its memory once checked.
struct OutField {
  const char* name;
  const py::object* array;
  py::dtype dtype;
  std::vector<py::ssize_t> shape;
  void* data = nullptr;
  std::size_t bytes = 0;
};

std::string shapeOf(const std::vector<py::ssize_t>& shape) {
  std::string s = "(";
  for (std::size_t i = 0; i < shape.size(); ++i) s += (i ? ", " : "") + std::to_string(shape[i]);
  return s + (shape.size() == 1 ? ",)" : ")");
}

// The field's array checked as it is now (shape, dtype, C-contiguous, aligned, writable): its data pointer.
void checkField(OutField& f, const std::string& who) {
  const std::string expected = who + ": out." + f.name + ": expected shape " + shapeOf(f.shape) + " " +
                               std::string(py::str(f.dtype)) + " C-contiguous writable, got ";
  if (!py::isinstance<py::array>(*f.array))
    throw py::type_error(expected + std::string(py::str(f.array->get_type().attr("__name__"))));
  auto a = py::reinterpret_borrow<py::array>(*f.array);
  const std::vector<py::ssize_t> shape(a.shape(), a.shape() + a.ndim());
  const int flags = a.flags();
  using api = py::detail::npy_api;
  std::string problems;
  if (!(flags & api::NPY_ARRAY_C_CONTIGUOUS_)) problems += " not C-contiguous";
  if (misaligned(a)) problems += " not aligned";
  if (!(flags & api::NPY_ARRAY_WRITEABLE_)) problems += " not writable";
  const std::string got = shapeOf(shape) + " " + std::string(py::str(a.dtype())) + problems;
  if (!api::get().PyArray_EquivTypes_(a.dtype().ptr(), f.dtype.ptr())) throw py::type_error(expected + got);
  if (shape != f.shape || !problems.empty()) throw py::value_error(expected + got);
  f.data = a.mutable_data();
  f.bytes = static_cast<std::size_t>(a.nbytes());
}

}  // namespace

SolutionBuffers checkedBuffers(const PyIkSolutions& s, std::size_t n, const std::string& who) {
  const auto rows = static_cast<py::ssize_t>(n);
  OutField f[] = {{"q", &s.q, py::dtype::of<double>(), {rows, 8, 6}},
                  {"valid", &s.valid, py::dtype::of<bool>(), {rows, 8}},
                  {"in_limits", &s.in_limits, py::dtype::of<bool>(), {rows, 8}},
                  {"status", &s.status, py::dtype::of<std::uint8_t>(), {rows, 8}},
                  {"turn", &s.turn, py::dtype::of<std::uint8_t>(), {rows, 8}},
                  {"singular", &s.singular, py::dtype::of<std::uint8_t>(), {rows, 8}},
                  {"code", &s.code, py::dtype::of<int>(), {rows}}};
  for (OutField& field : f) checkField(field, who);
  // No two arrays may share memory (one would overwrite the other's results).
  for (const OutField& a : f)
    for (const OutField& b : f) {
      const auto* pa = static_cast<const char*>(a.data);
      const auto* pb = static_cast<const char*>(b.data);
      if (&a < &b && a.bytes && b.bytes && pa < pb + b.bytes && pb < pa + a.bytes)
        throw py::value_error(who + ": out." + b.name + ": shares memory with out." + a.name);
    }
  return {static_cast<double*>(f[0].data),       static_cast<bool*>(f[1].data),
          static_cast<bool*>(f[2].data),         static_cast<std::uint8_t*>(f[3].data),
          static_cast<std::uint8_t*>(f[4].data), static_cast<std::uint8_t*>(f[5].data),
          static_cast<int*>(f[6].data)};
}

namespace {

template <typename T, typename Get>
py::object eightOf(const ik::IkSolutionSet& set, Get get) {
  py::array_t<T> a(8);
  T* d = a.mutable_data();
  for (int b = 0; b < 8; ++b) d[b] = static_cast<T>(get(set.solutions[b]));
  return std::move(a);
}

}  // namespace

py::object solutionsField(PyIkSolutions& r, py::object PyIkSolutions::*field) {
  py::object& f = r.*field;
  if (f || !r.set) return f;
  const ik::IkSolutionSet& set = *r.set;
  if (field == &PyIkSolutions::q) {
    py::array_t<double> q({8, 6});
    double* d = q.mutable_data();
    for (int b = 0; b < 8; ++b)
      for (int j = 0; j < 6; ++j) d[6 * b + j] = set.solutions[b].valid ? set.solutions[b].q[j] : kNan;
    f = std::move(q);
  } else if (field == &PyIkSolutions::valid) {
    f = eightOf<bool>(set, [](const ik::IkSolution& s) { return s.valid; });
  } else if (field == &PyIkSolutions::in_limits) {
    f = eightOf<bool>(set, [](const ik::IkSolution& s) { return s.in_limits; });
  } else if (field == &PyIkSolutions::status) {
    f = eightOf<std::uint8_t>(set, [](const ik::IkSolution& s) { return s.status; });
  } else if (field == &PyIkSolutions::turn) {
    f = eightOf<std::uint8_t>(set, [](const ik::IkSolution& s) { return s.turn; });
  } else if (field == &PyIkSolutions::singular) {
    f = eightOf<std::uint8_t>(set, [](const ik::IkSolution& s) { return s.singular; });
  }
  return f;
}

namespace {

// The (q, code) a one-target call returns: q as an array, NaN where the code is an error.
py::tuple jointsAndCode(const KDL::JntArray& q, int code) {
  py::array_t<double> out = jointsArray(q);
  if (code < 0) std::fill_n(out.mutable_data(), q.rows(), kNan);
  return py::make_tuple(std::move(out), code);
}

// solve() of one target: KDL's CartToJnt from the seed (NaN joint values on an error code).
py::tuple solveOne(PyIkSolver& s, const KDL::Frame& target, py::handle seed) {
  KDL::JntArray q0 = seed.is_none() ? KDL::JntArray(s.dof()) : toJoints(seed, s.dof(), "solve: seed");
  KDL::JntArray q(s.dof());
  int code = 0;
  if (s.analytic()) {
    code = s.analytic()->CartToJnt(q0, target, q);
  } else {  // (waiting for another thread's stack on this solver must not hold the GIL)
    py::gil_scoped_release nogil;
    std::lock_guard<std::mutex> lock(s.numericMutex());
    code = s.solver().CartToJnt(q0, target, q);
  }
  return jointsAndCode(q, code);
}

PyIkSolutions solveAllOne(PyIkSolver& s, const KDL::Frame& target, py::handle seed) {
  Analytic& a = s.requireAnalytic("solve_all");
  auto set = std::make_shared<ik::IkSolutionSet>();
  int code = 0;
  if (seed.is_none()) {
    code = a.CartToJntAll(target, *set);
  } else {
    const KDL::JntArray q0 = toJoints(seed, s.dof(), "solve_all: seed");
    code = a.CartToJntAll(target, *set, &q0);
  }
  PyIkSolutions out;
  out.code = py::int_(code);
  out.set = std::move(set);
  return out;
}

// Status and Turn of one row of 6 joint values on this arm (the OPW model measured on the chain).
std::pair<std::uint8_t, std::uint8_t> statusTurnOf(const Analytic& a, const double* q) {
  const ik::OpwModel& m = a.model();
  double t[6];
  for (int i = 0; i < 6; ++i) t[i] = m.sign[i] * q[i] + m.offset[i];
  // The wrist centre's x in the A1 frame: (a1, b, c1) + Ry(t2)·(c2, 0, 0) + Ry(t2 + t3)·(c3, 0, −a2).
  const double x = m.g.a1 + m.g.c2 * std::cos(t[1]) + m.g.c3 * std::cos(t[1] + t[2]) - m.g.a2 * std::sin(t[1] + t[2]);
  return {conventions::kukaStatus(x < 0, q[2] >= m.q3Stretched(), q[4] < 0), conventions::kukaTurn(q)};
}

// (Status, Turn) of q (6,) as ints; of a stack (N, 6) as two (N,) uint8 arrays.
py::tuple statusTurn(const PyIkSolver& s, py::handle q_obj) {
  const Analytic& a = s.requireAnalytic("status_turn");
  bool batch = false;
  const DoubleArray rows = toJointRows(q_obj, s.dof(), "status_turn: q", &batch);
  warnJointUnits(s.chain(), rows, "status_turn: q");
  if (!batch) {
    const auto st = statusTurnOf(a, rows.data());
    return py::make_tuple(static_cast<int>(st.first), static_cast<int>(st.second));
  }
  const py::ssize_t n = rows.shape(0);
  py::array_t<std::uint8_t> status(n), turn(n);
  for (py::ssize_t i = 0; i < n; ++i) {
    const auto st = statusTurnOf(a, rows.data() + 6 * i);
    status.mutable_data()[i] = st.first;
    turn.mutable_data()[i] = st.second;
  }
  return py::make_tuple(std::move(status), std::move(turn));
}

// solve_status_turn: the configuration a KUKA controller takes for T with this Status and Turn; a stack
// (N, 4, 4) gives (q (N, 6), codes (N,)).
py::tuple solveStatusTurn(PyIkSolver& s, py::handle t, py::handle status_arg, py::handle turn_arg) {
  Analytic& a = s.requireAnalytic("solve_status_turn");
  const int status = intArgument<int>(status_arg, "solve_status_turn: status", 0, 7);
  const int turn = intArgument<int>(turn_arg, "solve_status_turn: turn", 0, 63);
  bool batch = false;
  const DoubleArray targets = toMatrixArray(t, "solve_status_turn: T", &batch);
  warnTargetUnits(s.chain(), targets, "solve_status_turn: T");
  const std::size_t n = batch ? static_cast<std::size_t>(targets.shape(0)) : 1;
  std::vector<KDL::Frame> frames(n);
  framesOf(targets, 0, n, frames.data());
  KDL::JntArray q(s.dof());
  if (!batch)
    return jointsAndCode(
        q, a.CartToJntStatusTurn(frames[0], static_cast<std::uint8_t>(status), static_cast<std::uint8_t>(turn), q));
  py::array_t<double> qs({static_cast<py::ssize_t>(n), py::ssize_t{6}});
  py::array_t<int> codes(static_cast<py::ssize_t>(n));
  for (std::size_t i = 0; i < n; ++i) {
    const int code =
        a.CartToJntStatusTurn(frames[i], static_cast<std::uint8_t>(status), static_cast<std::uint8_t>(turn), q);
    for (unsigned j = 0; j < 6; ++j) qs.mutable_data()[6 * i + j] = code < 0 ? kNan : q(j);
    codes.mutable_data()[i] = code;
  }
  return py::make_tuple(std::move(qs), std::move(codes));
}

py::str solverRepr(const PyIkSolver& s) {
  return messageText("IkSolver('" + s.method() + "', chain '" + s.chain().chain->base + "' -> '" +
                     s.chain().chain->tip + "')");
}

std::string solutionsRepr(PyIkSolutions& r) {
  std::ostringstream o;
  if (r.batch) {
    o << "IkSolutions(" << py::len(r.code) << " targets, codes=" << std::string(py::repr(r.code)) << ")";
    return o.str();
  }
  o << "IkSolutions(code=" << std::string(py::str(r.code)) << ",\n";
  auto text = [&](py::object PyIkSolutions::*f) { return std::string(py::repr(solutionsField(r, f))); };
  o << "  q=" << text(&PyIkSolutions::q) << ",\n  valid=" << text(&PyIkSolutions::valid)
    << ",\n  in_limits=" << text(&PyIkSolutions::in_limits) << ",\n  status=" << text(&PyIkSolutions::status)
    << ", turn=" << text(&PyIkSolutions::turn) << ")";
  return o.str();
}

template <py::object PyIkSolutions::*F>
auto field() {
  return [](PyIkSolutions& r) { return solutionsField(r, F); };
}

void bindSolutions(py::module_& m) {
  py::class_<PyIkSolutions>(m, "IkSolutions",
                            "Every branch of an analytic IK solution in the fixed order 4*shoulder + 2*elbow + wrist "
                            "(docs/ik.md). Unpacks as (q, valid, status, turn, in_limits, code).")
      .def_property_readonly("q", field<&PyIkSolutions::q>(),
                             "(8, 6) or (N, 8, 6) joint values (rad); NaN where not valid")
      .def_property_readonly("valid", field<&PyIkSolutions::valid>(),
                             "(8,) or (N, 8) bool: the branch reaches the target")
      .def_property_readonly("in_limits", field<&PyIkSolutions::in_limits>(), "... and is inside every joint limit")
      .def_property_readonly("status", field<&PyIkSolutions::status>(), "KUKA Status of each branch (uint8)")
      .def_property_readonly("turn", field<&PyIkSolutions::turn>(), "KUKA Turn of each branch (uint8)")
      .def_property_readonly("singular", field<&PyIkSolutions::singular>(),
                             "singularity bits (uint8: 1 wrist, 2 shoulder, 4 elbow)")
      .def_readonly("code", &PyIkSolutions::code, "the solver's code: int, or (N,) int32 for a stack")
      .def_readonly("simd", &PyIkSolutions::simd, "stacks: the SIMD level that ran")
      .def_readonly("threads", &PyIkSolutions::threads, "stacks: the threads that ran")
      .def("__iter__",
           [](PyIkSolutions& r) {
             return py::iter(
                 py::make_tuple(solutionsField(r, &PyIkSolutions::q), solutionsField(r, &PyIkSolutions::valid),
                                solutionsField(r, &PyIkSolutions::status), solutionsField(r, &PyIkSolutions::turn),
                                solutionsField(r, &PyIkSolutions::in_limits), r.code));
           })
      .def("__repr__", &solutionsRepr);
}

PyBatchOptions batchOptions(const std::string& who, py::handle threads, const std::string& simd, py::object progress,
                            py::object out = py::none()) {
  const auto n = intArgument<unsigned>(threads, who + ": threads", 0, 256);  // 0: all cores
  if (!progress.is_none() && !PyCallable_Check(progress.ptr()))
    throw py::type_error(who + ": progress: expected None or a callable(done, total)");
  return PyBatchOptions{n, simdFromName(simd), std::move(progress), std::move(out)};
}

// The codes of a stack's solve, one per target; null (check every target) if a progress callback replaced
// the result's array with one of another size.
const int* codesFor(const py::array_t<int>& codes, const DoubleArray& targets) {
  return codes.ndim() == 1 && codes.shape(0) == targets.shape(0) ? codes.data() : nullptr;
}

py::object solve(PyIkSolver& s, py::handle t, py::handle seed, py::handle threads, const std::string& simd,
                 py::object progress) {
  PyBatchOptions o = batchOptions("solve", threads, simd, std::move(progress));
  bool batch = false;
  const DoubleArray targets = toMatrixArray(t, "solve: T", &batch);
  const bool after = batch && s.analytic();  // a stack: its targets checked after the solve, by their codes
  if (!after) warnTargetUnits(s.chain(), targets, "solve: T");
  if (!seed.is_none()) warnJointUnits(s.chain(), seed, "solve: seed");
  if (!batch) {
    KDL::Frame f;
    framesOf(targets, 0, 1, &f);
    return solveOne(s, f, seed);
  }
  py::tuple result = solveStack(s, targets, seed, o);
  if (after) {
    const auto codes = result[1].cast<py::array_t<int>>();
    warnTargetUnits(s.chain(), targets, "solve: T", codesFor(codes, targets));
  }
  return result;
}

py::object solveAll(PyIkSolver& s, py::handle t, py::handle seed, py::handle threads, const std::string& simd,
                    py::object progress, py::object out) {
  s.requireAnalytic("solve_all");
  PyBatchOptions o = batchOptions("solve_all", threads, simd, std::move(progress), std::move(out));
  bool batch = false;
  const DoubleArray targets = toMatrixArray(t, "solve_all: T", &batch);
  if (!batch) warnTargetUnits(s.chain(), targets, "solve_all: T");
  if (!seed.is_none()) warnJointUnits(s.chain(), seed, "solve_all: seed");
  if (!batch) {
    if (!o.out.is_none()) throw py::value_error("solve_all: out: only for a stack of targets (N, 4, 4)");
    KDL::Frame f;
    framesOf(targets, 0, 1, &f);
    return py::cast(solveAllOne(s, f, seed));
  }
  py::object result = solveAllStack(s, targets, seed, o);
  // A stack's targets checked after the solve, by their codes (warnTargetUnits): no pass over the frames.
  const auto codes = result.cast<PyIkSolutions&>().code.cast<py::array_t<int>>();
  warnTargetUnits(s.chain(), targets, "solve_all: T", codesFor(codes, targets));
  return result;
}

void bindSolve(py::class_<PyIkSolver>& c) {
  c.def("solve", &solve, "T"_a, "seed"_a = py::none(), py::kw_only(), "threads"_a = 1, "simd"_a = "automatic",
        "progress"_a = py::none(),
        "The solution nearest to the seed (KDL's CartToJnt): T (4, 4) -> (q (dof,), code); T (N, 4, 4) -> "
        "(q (N, dof), codes (N,)), seed (dof,) or (N, dof) (None: zeros). q is NaN where code < 0. Stacks run "
        "without the GIL on `threads` threads (0: all cores; analytic solvers; KDL's numeric ones run on one).");
  c.def("solve_all", &solveAll, "T"_a, "seed"_a = py::none(), py::kw_only(), "threads"_a = 1, "simd"_a = "automatic",
        "progress"_a = py::none(), "out"_a = py::none(),
        "Every branch (analytic solvers): T (4, 4) -> IkSolutions with q (8, 6), valid, status, turn, in_limits "
        "(8,) and code; T (N, 4, 4) -> (N, 8, 6), (N, 8) ... and codes (N,), on the C++ batch path without the GIL. "
        "seed: the reference for free joints at singularities. out: the IkSolutions of an earlier stack of the "
        "same size, overwritten and returned (no new memory: a fresh 1e6-target result is ~0.4 GB that the OS "
        "must map on first touch); a cancelled call leaves it partly overwritten.");
  c.def("solve_status_turn", &solveStatusTurn, "T"_a, "status"_a, "turn"_a,
        "The configuration a KUKA controller takes for an E6POS with this Status and Turn: T (4, 4) -> (q, code); "
        "T (N, 4, 4) -> (q (N, 6), codes (N,)), one Status and Turn for every target; q is NaN where code < 0.");
}

void bindCodes(py::class_<PyIkSolver>& c) {
  c.attr("E_NOERROR") = static_cast<int>(KDL::SolverI::E_NOERROR);
  c.attr("E_SIZE_MISMATCH") = static_cast<int>(KDL::SolverI::E_SIZE_MISMATCH);
  c.attr("E_NOT_UP_TO_DATE") = static_cast<int>(KDL::SolverI::E_NOT_UP_TO_DATE);
  c.attr("E_MAX_ITERATIONS_EXCEEDED") = static_cast<int>(KDL::SolverI::E_MAX_ITERATIONS_EXCEEDED);
  c.attr("W_SINGULAR") = Analytic::W_SINGULAR;
  for (const auto& info : Analytic::kCodes) c.attr(info.name) = info.code;
}

}  // namespace

void bindIk(py::module_& m) {
  g_solver_error = PyErr_NewExceptionWithDoc(
      "kuka_kdl.IkSolverError",
      "No solver of that method for this chain. Attributes: code (E_NOT_OPW_CHAIN, E_SIZE_MISMATCH), property "
      "(with E_NOT_OPW_CHAIN: the failed property, e.g. 'axes_2_3_parallel'); str() is the library's message.",
      PyExc_ValueError, nullptr);
  m.add_object("IkSolverError", py::handle(g_solver_error));
  m.def(
      "ik_solver_names", [] { return messageTexts(ik::ikSolverNames()); },
      "The methods IkSolver accepts: the five built-ins in a fixed order, then those of the loaded solver plugins.");
  m.def(
      "detected_simd_level", [] { return std::string(ik::simdLevelName(ik::detectedSimdLevel())); },
      "The SIMD level the batch IK uses on this CPU ('avx512', 'avx2', 'sse2' or 'scalar'; env KUKA_KDL_SIMD lowers "
      "it).");
  bindSolutions(m);
  py::class_<PyIkSolver> c(m, "IkSolver",
                           "A position IK solver for a chain: 'opw', 'paul', 'quadratic' (closed forms: every branch, "
                           "Status and Turn), KDL's 'kdl-nr-jl', 'kdl-lma', or a solver plugin's (load_solver_plugin). "
                           "metric: how solve() picks the solution nearest to the seed ('l2', 'max_abs', 'time').");
  c.def(py::init<const PyChain&, const std::string&, const std::string&>(), "chain"_a, "method"_a = "opw",
        "metric"_a = "l2")
      .def_property_readonly(
          "method", [](const PyIkSolver& s) { return messageText(s.method()); }, "The method's name ('opw', ...).")
      .def_property_readonly("dof", &PyIkSolver::dof, "The chain's number of joints.")
      .def_property_readonly("chain", &PyIkSolver::chain, "The chain the solver was made for.")
      .def_property_readonly(
          "analytic", [](const PyIkSolver& s) { return s.analytic() != nullptr; },
          "True for the closed forms (opw, paul, quadratic).")
      .def(
          "str_error",
          [](const PyIkSolver& s, py::handle code) {
            return messageText(s.codeText(intArgument<int>(code, "str_error: code", INT_MIN, INT_MAX)));
          },
          "code"_a, "The solver's text for a code (KDL's strError).")
      .def("status_turn", &statusTurn, "q"_a,
           "(Status, Turn) of 6 joint values on this arm (analytic solvers); q (N, 6) -> two (N,) uint8 arrays.")
      .def_property_readonly(
          "opw_parameters",
          [](const PyIkSolver& s) {
            const ik::OpwModel& m = s.requireAnalytic("opw_parameters").model();
            return py::dict("a1"_a = m.g.a1, "a2"_a = m.g.a2, "b"_a = m.g.b, "c1"_a = m.g.c1, "c2"_a = m.g.c2,
                            "c3"_a = m.g.c3, "c4"_a = m.g.c4, "sign"_a = m.sign, "offset"_a = m.offset);
          },
          "The OPW parameters measured on the chain (m, rad; Brandstoetter et al. 2014's names and signs).")
      .def("__repr__", &solverRepr);
  bindCodes(c);
  bindSolve(c);
  bindIkBenchmarks(m);
  bindIkPlugins(m);
}

}  // namespace kuka_kdl::python
