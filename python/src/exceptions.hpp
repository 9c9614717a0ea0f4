// The module's exception classes: made once at import, raised with the library's message and attributes.
#pragma once

#include "bindings.hpp"

#include <string>

namespace kuka_kdl::python {

/// A new exception class kuka_kdl.<name> (a subclass of \p base), added to \p m. \throws error_already_set.
inline PyObject* newException(py::module_& m, const char* name, PyObject* base, const char* doc) {
  const std::string qualified = std::string("kuka_kdl.") + name;
  PyObject* cls = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, base, nullptr);
  if (!cls) throw py::error_already_set();
  m.add_object(name, py::handle(cls));
  return cls;
}

/// Raises \p cls with \p message (invalid UTF-8 shown as U+FFFD) and the \p attributes set on it.
[[noreturn]] inline void raiseWith(PyObject* cls, const std::string& message, const py::dict& attributes) {
  py::object exc = py::reinterpret_borrow<py::object>(cls)(messageText(message));
  for (const auto& [key, value] : attributes) exc.attr(key) = value;
  PyErr_SetObject(cls, exc.ptr());
  throw py::error_already_set();
}

}  // namespace kuka_kdl::python
