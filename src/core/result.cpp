#include <kuka_kdl/core/result.hpp>

namespace kuka_kdl::core {

const char* toString(Outcome outcome) noexcept {
  switch (outcome) {
    case Outcome::ok:
      return "ok";
    case Outcome::invalid_input:
      return "invalid_input";
    case Outcome::no_solution:
      return "no_solution";
    case Outcome::limits_exceeded:
      return "limits_exceeded";
    case Outcome::io_error:
      return "io_error";
  }
  return "unknown";
}

}  // namespace kuka_kdl::core
