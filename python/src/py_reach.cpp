// (placeholder: filled in by the reach bindings)
#include "bindings.hpp"

namespace kuka_kdl::python {

void bindReach(py::module_&) {}

}  // namespace kuka_kdl::python
