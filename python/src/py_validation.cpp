// (placeholder: filled in by the validation bindings)
#include "bindings.hpp"

namespace kuka_kdl::python {

void bindValidation(py::module_&) {}

}  // namespace kuka_kdl::python
