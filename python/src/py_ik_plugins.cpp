// kuka_kdl.load_solver_plugin: a solver plugin (ik::loadSolverPlugin), whose solvers IkSolver then makes by
// name; kuka_kdl.SolverPluginError when the file cannot be loaded.
#include "exceptions.hpp"
#include "ik_solver.hpp"
#include "path_argument.hpp"

#include <kuka_kdl/ik/solver_registry.hpp>

#include <pybind11/stl.h>

namespace kuka_kdl::python {

namespace {

using namespace pybind11::literals;

PyObject* g_plugin_error = nullptr;  // kuka_kdl.SolverPluginError

const char* reasonName(ik::PluginFailure f) {
  switch (f) {
    case ik::PluginFailure::none:
      return "none";
    case ik::PluginFailure::no_file:
      return "no_file";
    case ik::PluginFailure::cannot_open:
      return "cannot_open";
    case ik::PluginFailure::no_entry_point:
      return "no_entry_point";
    case ik::PluginFailure::version_mismatch:
      return "version_mismatch";
    case ik::PluginFailure::registration_refused:
      return "registration_refused";
  }
  return "unknown";
}

py::list loadPlugin(py::handle path) {
  const std::string file = pathArgument(path, "load_solver_plugin");
  ik::PluginLoad r;
  {
    py::gil_scoped_release released;  // dlopen and the plugin's constructors may take a while
    r = ik::loadSolverPlugin(file);
  }
  if (r) return messageTexts(r.names);
  py::dict attributes;
  attributes["reason"] = reasonName(r.failure);
  attributes["path"] = pathObject(file);
  raiseWith(g_plugin_error, r.error, attributes);
}

}  // namespace

void bindIkPlugins(py::module_& m) {
  g_plugin_error = newException(
      m, "SolverPluginError", PyExc_ValueError,
      "A solver plugin that cannot be loaded. Attributes: reason ('no_file', 'cannot_open', 'no_entry_point', "
      "'version_mismatch', 'registration_refused'), path; str() is the library's message, which names the file.");
  m.def("load_solver_plugin", &loadPlugin, "path"_a,
        "Loads a solver plugin (a shared library built with KUKA_KDL_SOLVER_PLUGIN, docs/ik.md) and returns the "
        "solver names it registered; IkSolver(chain, name) then makes them. path: str, bytes or os.PathLike. "
        "Loading a file again does nothing and returns the same names. Raises kuka_kdl.SolverPluginError.");
}

}  // namespace kuka_kdl::python
