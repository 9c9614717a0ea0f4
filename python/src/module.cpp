// The extension module kuka_kdl._kuka_kdl: the library's areas bound one file each (bindings.hpp); the
// package kuka_kdl (python/kuka_kdl/__init__.py) re-exports them with the models it ships.
#include "bindings.hpp"

#include <kuka_kdl/task/weld_program.hpp>

namespace kuka_kdl::python {

PyObject* Exceptions::input_error = nullptr;
PyObject* Exceptions::model_error = nullptr;
PyObject* Exceptions::program_error = nullptr;

namespace {

PyObject* newException(py::module_& m, const char* name, PyObject* base, const char* doc) {
  const std::string qualified = std::string("kuka_kdl.") + name;
  PyObject* cls = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, base, nullptr);
  if (!cls) throw py::error_already_set();
  m.add_object(name, py::handle(cls));
  return cls;
}

[[noreturn]] void raiseWith(PyObject* cls, const std::string& message, const py::dict& attributes) {
  py::object exc = py::reinterpret_borrow<py::object>(cls)(messageText(message));
  for (const auto& [key, value] : attributes) exc.attr(key) = value;
  PyErr_SetObject(cls, exc.ptr());
  throw py::error_already_set();
}

}  // namespace

void raiseModelError(const model::ModelError& e) {
  py::dict a;
  a["code"] = model::toString(e.code());
  a["source"] = pathObject(e.source());
  a["element"] = messageText(e.element());
  a["detail"] = messageText(e.detail());
  a["where"] = messageText(e.where());
  raiseWith(Exceptions::model_error, e.what(), a);
}

void bindErrors(py::module_& m) {
  Exceptions::input_error = newException(m, "InputError", PyExc_ValueError,
                                         "A bad input file or text: the first problem found, with where it is (.where).");
  Exceptions::model_error = newException(
      m, "ModelError", Exceptions::input_error,
      "A URDF the loader refuses. Attributes: code ('io', 'xml', 'urdf', 'unsupported_joint', 'invalid_value', "
      "'no_such_link', 'no_chain'), source, element, detail, where; str() is the C++ what().");
  Exceptions::program_error = newException(m, "ProgramError", Exceptions::input_error,
                                           "A weld program that does not parse. Attributes: source, line, where.");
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
      try {
        raiseWith(Exceptions::input_error, e.what(), a);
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
  m.attr("__version__") = KUKA_KDL_VERSION_STRING;
  kp::bindErrors(m);
  kp::bindModel(m);
  kp::bindConventions(m);
  kp::bindIk(m);
  kp::bindDynamics(m);
  kp::bindValidation(m);
  kp::bindTask(m);
  kp::bindReach(m);
  kp::bindTrajectory(m);
}
