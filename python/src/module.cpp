// The extension module kuka_kdl._kuka_kdl: the library's areas bound one file each (bindings.hpp); the
// package kuka_kdl (python/kuka_kdl/__init__.py) re-exports them with the models it ships.
#include "bindings.hpp"
#include "exceptions.hpp"

#include <kuka_kdl/collision/geometry.hpp>
#include <kuka_kdl/core/version.hpp>
#include <kuka_kdl/task/weld_program.hpp>

#include <algorithm>

namespace kuka_kdl::python {

PyObject* Exceptions::input_error = nullptr;
PyObject* Exceptions::model_error = nullptr;
PyObject* Exceptions::program_error = nullptr;
PyObject* Exceptions::collision_error = nullptr;
PyObject* Exceptions::unit_warning = nullptr;

namespace {}  // namespace

void raiseModelError(const model::ModelError& e) {
  py::dict a;
  a["code"] = model::toString(e.code());
  a["source"] = pathObject(e.source());
  a["element"] = messageText(e.element());
  a["detail"] = messageText(e.detail());
  a["where"] = messageText(e.where());
  raiseWith(Exceptions::model_error, e.what(), a);
}

namespace {

// The stack level of warnings.warn that names the first frame outside the package's own Python files.
int userStackLevel() {
  static const std::string package = [] {
    const std::string init = py::str(py::module_::import("kuka_kdl").attr("__file__"));
    return init.substr(0, init.rfind('/') + 1);
  }();
  int level = 1;
  py::object frame = py::module_::import("sys").attr("_getframe")(0);
  while (!frame.is_none()) {
    const std::string file = py::str(frame.attr("f_code").attr("co_filename"));
    if (file.rfind(package, 0) != 0) break;
    ++level;
    frame = frame.attr("f_back");
  }
  return level;
}

void warnUnits(const std::string& text) {
  if (PyErr_WarnEx(Exceptions::unit_warning, messageText(text).cast<std::string>().c_str(), userStackLevel()) < 0)
    throw py::error_already_set();
}

std::string rowsNote(std::size_t first, std::size_t count, bool batch, const std::string& what) {
  if (!batch) return "";
  return " (" + what + " " + std::to_string(first) + " of the stack" +
         (count > 1 ? "; " + std::to_string(count) + " " + what + "s have such values" : std::string()) + ")";
}

}  // namespace

void warnJointUnits(const PyChain& chain, py::handle q, const std::string& what) {
  const DoubleArray a = toDoubleArray(q, what);
  const auto dof = static_cast<py::ssize_t>(chain.chain->dof());
  if (dof == 0 || !((a.ndim() == 1 && a.shape(0) == dof) || (a.ndim() == 2 && a.shape(1) == dof))) return;
  const model::UnitCheck& check = chain.unitCheck();
  const std::size_t rows = a.ndim() == 1 ? 1 : static_cast<std::size_t>(a.shape(0));
  std::size_t first = rows, count = 0;
  for (std::size_t i = 0; i < rows; ++i)
    if (!check.jointsPlausible(a.data() + i * static_cast<std::size_t>(dof))) {
      first = std::min(first, i);
      ++count;
    }
  if (count == 0) return;
  std::string text;
  for (const model::UnitHint& h : check.joints(a.data() + first * static_cast<std::size_t>(dof)))
    text += (text.empty() ? "" : "; ") + h.message;
  warnUnits(what + ": " + text + " (np.radians converts degrees)" + rowsNote(first, count, a.ndim() == 2, "row"));
}

void warnTargetUnits(const PyChain& chain, const DoubleArray& frames, const std::string& what, const int* codes) {
  if (chain.chain->dof() == 0) return;
  const model::UnitCheck& check = chain.unitCheck();
  const std::size_t n = frames.ndim() == 3 ? static_cast<std::size_t>(frames.shape(0)) : 1;
  std::size_t first = n, count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double* m = frames.data() + 16 * i;
    if ((!codes || codes[i] < 0) && !check.targetPlausible(KDL::Vector(m[3], m[7], m[11]))) {
      first = std::min(first, i);
      ++count;
    }
  }
  if (count == 0) return;
  const double* m = frames.data() + 16 * first;
  const auto hint = check.target(KDL::Frame(KDL::Vector(m[3], m[7], m[11])));
  warnUnits(what + ": " + hint->message + rowsNote(first, count, frames.ndim() == 3, "target"));
}

void bindErrors(py::module_& m) {
  Exceptions::unit_warning =
      newException(m, "UnitWarning", PyExc_UserWarning,
                   "A likely unit mistake (a UserWarning): joint values more than a turn outside the URDF limits "
                   "(degrees given as radians?) or a target farther from the base than twice the arm's reach "
                   "(millimetres given as metres?). Filter it with warnings.simplefilter('ignore', UnitWarning).");
  Exceptions::input_error =
      newException(m, "InputError", PyExc_ValueError,
                   "A bad input file or text: the first problem found, with where it is (.where).");
  Exceptions::model_error = newException(
      m, "ModelError", Exceptions::input_error,
      "A URDF the loader refuses. Attributes: code ('io', 'xml', 'urdf', 'unsupported_joint', 'invalid_value', "
      "'no_such_link', 'no_chain'), source, element, detail, where; str() is the C++ what().");
  Exceptions::program_error = newException(m, "ProgramError", Exceptions::input_error,
                                           "A weld program that does not parse. Attributes: source, line, where.");
  Exceptions::collision_error =
      newException(m, "CollisionError", Exceptions::input_error,
                   "Collision input the collision model refuses: a mesh that cannot be found or read, a URDF "
                   "<collision> of zero size or not finite, an SRDF that is not well formed or names a link the "
                   "model does not have. Attribute: where (the file and the element).");
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const model::ModelError& e) {
      try {
        raiseModelError(e);
      } catch (py::error_already_set& set) {
        set.restore();
      }
    } catch (const task::ProgramError& e) {
      py::dict a;
      a["source"] = pathObject(e.source());
      a["line"] = e.line();
      a["where"] = messageText(e.where());
      try {
        raiseWith(Exceptions::program_error, e.what(), a);
      } catch (py::error_already_set& set) {
        set.restore();
      }
    } catch (const core::InputError& e) {
      py::dict a;
      a["where"] = messageText(e.where());
      const bool collision = dynamic_cast<const collision::CollisionError*>(&e) != nullptr;
      try {
        raiseWith(collision ? Exceptions::collision_error : Exceptions::input_error, e.what(), a);
      } catch (py::error_already_set& set) {
        set.restore();
      }
    }
  });
}

}  // namespace kuka_kdl::python

PYBIND11_MODULE(_kuka_kdl, m) {
  namespace kp = kuka_kdl::python;
  m.doc() = "kuka_kdl's C++ library (KUKA KR 16 KS and KR 6 on orocos KDL) bound for Python; import kuka_kdl.";
  m.attr("__version__") = KUKA_KDL_VERSION;
  kp::bindErrors(m);
  kp::bindModel(m);
  kp::bindConventions(m);
  kp::bindIk(m);
  kp::bindDynamics(m);
  kp::bindValidation(m);
  kp::bindTask(m);
  kp::bindReach(m);
  kp::bindTrajectory(m);
  kp::bindCollision(m);
}
