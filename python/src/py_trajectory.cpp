// (placeholder: filled in by the trajectory bindings)
#include "bindings.hpp"

namespace kuka_kdl::python {

void bindTrajectory(py::module_&) {}

}  // namespace kuka_kdl::python
