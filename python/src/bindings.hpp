// The pieces of the extension module _kuka_kdl: one bind function per area of the library, and the
// Python-side objects that several of them share (a model, a chain).
#pragma once

#include "arrays.hpp"

#include <kuka_kdl/model/robot_model.hpp>
#include <kuka_kdl/model/unit_check.hpp>

#include <memory>

namespace kuka_kdl::python {

/// \p s as a Python str for messages: invalid UTF-8 (a file name in another encoding) shown as U+FFFD.
inline py::str messageText(const std::string& s) {
  PyObject* o = PyUnicode_DecodeUTF8(s.data(), static_cast<Py_ssize_t>(s.size()), "replace");
  if (!o) throw py::error_already_set();
  return py::reinterpret_steal<py::str>(o);
}
/// A file path the library returns, as Python gives it back (os.fsdecode: the bytes kept as surrogates).
inline py::object pathObject(const std::string& s) {
  return py::module_::import("os").attr("fsdecode")(py::bytes(s));
}

/// A loaded model (immutable, shared by the chains taken from it and by Python references).
struct PyModel {
  std::shared_ptr<const model::RobotModel> model;
};

/// A chain of a model: the KinematicChain (immutable once made; solvers and dynamics copy what they keep).
struct PyChain {
  std::shared_ptr<const model::KinematicChain> chain;
  std::shared_ptr<const model::RobotModel> model;  ///< the model it came from (may be null)
  mutable std::shared_ptr<const model::UnitCheck> units = nullptr;  ///< made on first use (with the GIL)

  /// The unit check of the chain (its limits and reach), measured once per PyChain.
  const model::UnitCheck& unitCheck() const {
    if (!units) units = std::make_shared<const model::UnitCheck>(*chain);
    return *units;
  }
};

/// The exception classes of the module (set by bindErrors, used by every area).
struct Exceptions {
  static PyObject* input_error;    ///< kuka_kdl.InputError (base of the file loaders' errors)
  static PyObject* model_error;    ///< kuka_kdl.ModelError (code, source, element, detail)
  static PyObject* program_error;  ///< kuka_kdl.ProgramError (a weld program that does not parse)
  static PyObject* unit_warning;   ///< kuka_kdl.UnitWarning (a UserWarning: a likely unit mistake)
};

/// Warns with kuka_kdl.UnitWarning of the hints of model::UnitCheck for joint values \p q ((dof,) or
/// (N, dof); another shape or type is left to the call's own checks): at most one warning per call, the
/// first row's hints and how many rows have one, attributed to the first caller outside the package.
/// \p what names the argument ("fk: q"). Raises (error_already_set) when warnings are errors.
void warnJointUnits(const PyChain& chain, py::handle q, const std::string& what);
/// The same for targets (m): \p frames (4, 4) or (N, 4, 4) from toMatrixArray.
void warnTargetUnits(const PyChain& chain, const DoubleArray& frames, const std::string& what);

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

}  // namespace kuka_kdl::python
