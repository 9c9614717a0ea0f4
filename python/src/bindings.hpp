// The pieces of the extension module _kuka_kdl: one bind function per area of the library, and the
// Python-side objects that several of them share (a model, a chain).
#pragma once

#include "arrays.hpp"

#include <kuka_kdl/model/robot_model.hpp>
#include <kuka_kdl/model/unit_check.hpp>

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace kuka_kdl::python {

/// \p s as a Python str: the one conversion of every C++ string the bindings return or raise (names from
/// user files, messages, reports, KRL): UTF-8 with invalid bytes shown as U+FFFD, as the CLI writes them
/// (pybind11's own conversion raises UnicodeDecodeError on them).
inline py::str messageText(const std::string& s) {
  PyObject* o = PyUnicode_DecodeUTF8(s.data(), static_cast<Py_ssize_t>(s.size()), "replace");
  if (!o) throw py::error_already_set();
  return py::reinterpret_steal<py::str>(o);
}
/// Each string of \p v through messageText, as a list.
inline py::list messageTexts(const std::vector<std::string>& v) {
  py::list l;
  for (const std::string& s : v) l.append(messageText(s));
  return l;
}
/// Binds the reports of a result class \p c that has no samples (collision.StateCheck): json(\p json_args...)
/// (the CLI's --json) and text() (its text), each the library's text as a str through messageText.
/// \p json_args: pybind11's names (and defaults) of \p json's arguments after the result.
template <class T, class... JsonArgs, class... Names>
void bindReport(py::class_<T>& c, std::string (*json)(const T&, JsonArgs...), std::string (*text)(const T&),
                std::nullptr_t /*no csv*/, const Names&... json_args) {
  c.def(
      "json", [json](const T& r, JsonArgs... a) { return messageText(json(r, a...)); }, json_args...,
      "the JSON report (the CLI's --json)");
  c.def(
      "text", [text](const T& r) { return messageText(text(r)); }, "the summary text (the CLI's summary.txt)");
}
/// Binds the three reports of a result class \p c, each the library's text as a str through messageText
/// (the one shape of weld.WeldJob, reach.ReachMap and trajectory.Study, python/kuka_kdl/_report.py):
/// json(\p json_args...) (the CLI's --json), text() (its summary.txt) and csv() (its samples' CSV).
template <class T, class... JsonArgs, class... Names>
void bindReport(py::class_<T>& c, std::string (*json)(const T&, JsonArgs...), std::string (*text)(const T&),
                std::string (*csv)(const T&), const Names&... json_args) {
  bindReport(c, json, text, nullptr, json_args...);
  c.def(
      "csv", [csv](const T& r) { return messageText(csv(r)); }, "the samples as CSV (the CLI's)");
}

/// Raises \p cls (default ValueError) with \p message through messageText (py::value_error would turn a
/// message holding invalid UTF-8 into a UnicodeDecodeError).
[[noreturn]] inline void raiseText(const std::string& message, PyObject* cls = PyExc_ValueError) {
  PyErr_SetObject(cls, messageText(message).ptr());
  throw py::error_already_set();
}

/// The one check of the integer arguments of the bindings: \p value a Python int (or an object with
/// __index__, e.g. numpy.int64; not bool) in [\p lo, \p hi], as a T.
/// \throws TypeError "<what>: expected an int, got <type>", ValueError "<what>: must be in lo..hi, got v".
template <class T>
T intArgument(py::handle value, const std::string& what, T lo, T hi) {
  if (PyBool_Check(value.ptr()) || !PyIndex_Check(value.ptr()))
    throw py::type_error(what + ": expected an int, got " + std::string(py::str(value.get_type().attr("__name__"))));
  const auto v = py::reinterpret_steal<py::int_>(PyNumber_Index(value.ptr()));
  if (!v) throw py::error_already_set();
  const py::int_ low(lo), high(hi);
  const int below = PyObject_RichCompareBool(v.ptr(), low.ptr(), Py_LT);
  const int above = PyObject_RichCompareBool(v.ptr(), high.ptr(), Py_GT);
  if (below < 0 || above < 0) throw py::error_already_set();
  if (below || above)
    throw py::value_error(what + ": must be in " + std::to_string(lo) + ".." + std::to_string(hi) + ", got " +
                          std::string(py::str(py::handle(v))));
  return v.cast<T>();
}
/// A file path the library returns, as Python gives it back (os.fsdecode: the bytes kept as surrogates).
inline py::object pathObject(const std::string& s) {
  return py::module_::import("os").attr("fsdecode")(py::bytes(s));
}

/// Raises the pending Python exception when a signal (Ctrl-C) is pending; call with the GIL.
inline void checkSignals() {
  if (PyErr_CheckSignals() != 0) throw py::error_already_set();
}
/// The progress hook of a long library call that runs without the GIL (validation::Options::progress,
/// task::StudyOptions::progress, runWeldJob's, ReachOptions::progress): takes the GIL, raises on a pending
/// signal (Ctrl-C: the call stops and the KeyboardInterrupt propagates), then calls \p progress(done, total)
/// unless it is None. \p progress is borrowed: the caller keeps it alive for the call (a handle, so that
/// copying or destroying the hook without the GIL touches no reference count).
inline std::function<void(std::size_t, std::size_t)> pythonProgress(py::handle progress = py::none()) {
  return [progress](std::size_t done, std::size_t total) {
    py::gil_scoped_acquire gil;
    checkSignals();
    if (!progress.is_none()) progress(done, total);
  };
}

/// A loaded model (immutable, shared by the chains taken from it and by Python references).
struct PyModel {
  std::shared_ptr<const model::RobotModel> model;
};

/// A chain of a model: the KinematicChain (immutable once made; solvers and dynamics copy what they keep).
struct PyChain {
  std::shared_ptr<const model::KinematicChain> chain;
  std::shared_ptr<const model::RobotModel> model;                   ///< the model it came from (may be null)
  mutable std::shared_ptr<const model::UnitCheck> units = nullptr;  ///< made on first use (with the GIL)

  /// The unit check of the chain (its limits and reach), measured once per PyChain.
  const model::UnitCheck& unitCheck() const {
    if (!units) units = std::make_shared<const model::UnitCheck>(*chain);
    return *units;
  }
};

/// The exception classes of the module (set by bindErrors, used by every area).
struct Exceptions {
  static PyObject* input_error;      ///< kuka_kdl.InputError (base of the file loaders' errors)
  static PyObject* model_error;      ///< kuka_kdl.ModelError (code, source, element, detail)
  static PyObject* program_error;    ///< kuka_kdl.ProgramError (a weld program that does not parse)
  static PyObject* collision_error;  ///< kuka_kdl.CollisionError (a mesh, shape or SRDF the collision model refuses)
  static PyObject* unit_warning;     ///< kuka_kdl.UnitWarning (a UserWarning: a likely unit mistake)
};

/// Warns with kuka_kdl.UnitWarning of the hints of model::UnitCheck for joint values \p q ((dof,) or
/// (N, dof); another shape or type is left to the call's own checks): at most one warning per call, the
/// first row's hints and how many rows have one, attributed to the first caller outside the package.
/// \p what names the argument ("fk: q"). Raises (error_already_set) when warnings are errors.
void warnJointUnits(const PyChain& chain, py::handle q, const std::string& what);
/// The same for targets (m): \p frames (4, 4) or (N, 4, 4) from toMatrixArray. With \p codes (one per target,
/// from a solve of \p frames), only the targets whose code is negative are looked at: a target beyond twice
/// the reach has no solution (every solution's tip lies within the reach), so the warning is the same, and a
/// stack of reachable targets costs a pass over its codes instead of over its frames.
void warnTargetUnits(const PyChain& chain, const DoubleArray& frames, const std::string& what,
                     const int* codes = nullptr);

/// Raises kuka_kdl.ModelError for \p e (message what(), attributes code, source, element, detail, where).
[[noreturn]] void raiseModelError(const model::ModelError& e);

void bindErrors(py::module_& m);
void bindModel(py::module_& m);
void bindConventions(py::module_& m);
void bindIk(py::module_& m);
void bindDynamics(py::module_& m);
void bindValidation(py::module_& m);
void bindTask(py::module_& m);
void bindReach(py::module_& m);
void bindTrajectory(py::module_& m);
void bindCollision(py::module_& m);

}  // namespace kuka_kdl::python
