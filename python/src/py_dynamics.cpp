// (placeholder: filled in by the dynamics bindings)
#include "bindings.hpp"

namespace kuka_kdl::python {

void bindDynamics(py::module_&) {}

}  // namespace kuka_kdl::python
