// (placeholder: filled in by the task bindings)
#include "bindings.hpp"

namespace kuka_kdl::python {

void bindTask(py::module_&) {}

}  // namespace kuka_kdl::python
