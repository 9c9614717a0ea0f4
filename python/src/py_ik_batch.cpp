#include "bindings.hpp"
namespace kuka_kdl::python {
}  // namespace kuka_kdl::python
