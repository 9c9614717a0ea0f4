// A file path argument of the Python API: str, bytes or os.PathLike, as the bytes the library opens.
#pragma once

#include <pybind11/pybind11.h>

#include <string>

namespace kuka_kdl::python {

namespace py = pybind11;

/// str, bytes or os.PathLike -> the path's bytes (os.fsencode: a name that is not UTF-8 survives).
/// \throws TypeError "<who>: path: expected str, bytes or os.PathLike, got <type>".
inline std::string pathArgument(py::handle path, const char* who) {
  if (!py::isinstance<py::str>(path) && !py::isinstance<py::bytes>(path) && !py::hasattr(path, "__fspath__"))
    throw py::type_error(std::string(who) + ": path: expected str, bytes or os.PathLike, got " +
                         std::string(py::str(path.get_type().attr("__name__"))));
  return py::module_::import("os").attr("fsencode")(path).cast<std::string>();
}

}  // namespace kuka_kdl::python
