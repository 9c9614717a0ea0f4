/// \file
/// \brief The entry point of a solver plugin: a shared library that ik::loadSolverPlugin (the CLI's
///        `--plugin`, Python's load_ik_solver_plugin) loads, and that registers its solvers by name.
///
/// Include this header in one source file of the plugin and write, at namespace scope:
/// \code
///   KUKA_KDL_SOLVER_PLUGIN(registrar) {
///     registrar.add("my-solver", [](const KDL::Chain& chain, const kuka_kdl::ik::IkLimits& limits,
///                                   const kuka_kdl::ik::SolverOptions& options) { ... return handle; });
///   }
/// \endcode
/// The macro defines two C functions with default visibility, which the loader looks up by name:
///   - `const char* kuka_kdl_solver_plugin_version()`: the kuka_kdl version the plugin was compiled against;
///     the loader calls it first (plain C: safe whatever that version is) and refuses a plugin whose
///     major.minor differs from the library's (the shared library's SOVERSION is major.minor: the C++ types
///     a plugin shares with it, IkLimits, SolverOptions, IkSolverHandle, std::function, are only the same
///     within one);
///   - `int kuka_kdl_register_solvers(kuka_kdl::ik::SolverRegistrar*)`: runs the body above; an exception
///     thrown from it fails the load with its message.
/// A C entry point rather than a static registrar (a global object whose constructor registers): the
/// loader decides when registration happens and checks the version before any of the plugin's C++ runs
/// against the library, it knows which file each name came from, it reports a refused name as the load's
/// error instead of an exception in a static constructor, and it registers all or none of a plugin's names.
///
/// The version the plugin reports is that of the kuka_kdl headers it is compiled with (KUKA_KDL_VERSION,
/// kuka_kdl/core/version_number.hpp); KUKA_KDL_PLUGIN_VERSION, defined before this header, replaces it
/// (the tests build a plugin "of another version" so).
#pragma once

#include <kuka_kdl/core/version.hpp>
#include <kuka_kdl/ik/solver_registry.hpp>

#include <exception>

#ifndef KUKA_KDL_PLUGIN_VERSION
#define KUKA_KDL_PLUGIN_VERSION KUKA_KDL_VERSION
#endif

namespace kuka_kdl::ik {

/// \brief The names of the plugin's two C functions, as the loader looks them up.
inline constexpr const char* kPluginVersionSymbol = "kuka_kdl_solver_plugin_version";
inline constexpr const char* kPluginEntrySymbol = "kuka_kdl_register_solvers";

}  // namespace kuka_kdl::ik

/// \brief Defines the plugin's entry point; the block that follows is its body, with \p registrar a
/// kuka_kdl::ik::SolverRegistrar& (see the file's comment).
#define KUKA_KDL_SOLVER_PLUGIN(registrar)                                                          \
  static void kuka_kdl_solver_plugin_body(::kuka_kdl::ik::SolverRegistrar& registrar);             \
  extern "C" __attribute__((visibility("default"))) const char* kuka_kdl_solver_plugin_version() { \
    return KUKA_KDL_PLUGIN_VERSION;                                                                \
  }                                                                                                \
  extern "C" __attribute__((visibility("default"))) int kuka_kdl_register_solvers(                 \
      ::kuka_kdl::ik::SolverRegistrar* r) {                                                        \
    try {                                                                                          \
      kuka_kdl_solver_plugin_body(*r);                                                             \
      return 0;                                                                                    \
    } catch (const std::exception& e) {                                                            \
      r->fail(e.what());                                                                           \
    } catch (...) {                                                                                \
      r->fail("it threw an exception that is not a std::exception");                               \
    }                                                                                              \
    return 1;                                                                                      \
  }                                                                                                \
  static void kuka_kdl_solver_plugin_body(::kuka_kdl::ik::SolverRegistrar& registrar)
