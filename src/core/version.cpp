#include <kuka_kdl/core/version.hpp>

namespace kuka_kdl::core {

const char* version() noexcept {
  return KUKA_KDL_VERSION_STRING;  // the project's version, defined by CMake for the library
}

}  // namespace kuka_kdl::core
