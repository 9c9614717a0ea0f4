#include "bindings.hpp"
namespace kuka_kdl::python {
void bindIk(py::module_&) {}
}  // namespace kuka_kdl::python
