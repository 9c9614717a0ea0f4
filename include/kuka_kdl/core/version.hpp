/// \file
/// \brief The version of the kuka_kdl library the program runs with (kuka_kdl::core), and through
///        kuka_kdl/core/version_number.hpp the one its headers are (KUKA_KDL_VERSION, _MAJOR, _MINOR, _PATCH).
#pragma once

#include <kuka_kdl/core/version_number.hpp>

namespace kuka_kdl::core {

/// \brief "major.minor.patch" of the library loaded at run time (the project's version when it was built),
/// which may differ from the headers a program was compiled with. A solver plugin must match its major.minor
/// (ik/solver_plugin.hpp).
const char* version() noexcept;

}  // namespace kuka_kdl::core
