#include <kuka_kdl/core/version.hpp>

namespace kuka_kdl::core {

const char* version() noexcept {
  return KUKA_KDL_VERSION;  // kuka_kdl/version.hpp, as this library was built
}

}  // namespace kuka_kdl::core
