/// \file
/// \brief Your own position IK solver by name: registerSolver makes it available through makeIkSolver and
///        ikSolverNames, loadSolverPlugin loads one from a shared library (docs/ik.md "Your own solver").
///
/// The rules, in short:
///   - a name is 1 to 64 characters, a lower-case letter first, then lower-case letters, digits, '-', '_'
///     or '.'; the five built-in names and "list" (the CLI's `--solver list`) are never available, and a
///     registered name is not replaced: the second registration is refused with the reason;
///   - registration and lookup are thread-safe; makeIkSolver calls a factory without holding the
///     registry's lock, so a factory may itself call makeIkSolver (e.g. to wrap a built-in);
///   - unregistering (unregisterSolver, ~ScopedSolverRegistration) stops new solvers being made by that
///     name; solvers made before keep working, and so does a factory call already under way;
///   - a plugin, once loaded, is never unloaded (no dlclose), so no solver, factory or name of it can
///     dangle: its code stays mapped until the process ends.
#pragma once

#include <kuka_kdl/core/result.hpp>
#include <kuka_kdl/ik/factory.hpp>

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace kuka_kdl::ik {

/// \brief Makes a solver for a chain, as makeIkSolver does: the solver in IkSolverHandle::solver, or why
/// none (IkSolverHandle::error, and a KDL-style code < 0 in IkSolverHandle::code, e.g.
/// KDL::SolverI::E_SIZE_MISMATCH; code 0 is reserved for an unknown name).
///
/// makeIkSolver checks before it calls a factory that the chain has joints and that every non-empty limit
/// array has one value per joint; the factory sees the limits as given (empty arrays: no limit). It sets
/// IkSolverHandle::name itself. The solver must own what it refers to (the chain may be a temporary:
/// copy it, as the built-in solvers do). A factory that throws gets a handle with the exception's message
/// and KDL::SolverI::E_UNDEFINED; one that returns no solver and code 0 gets E_UNDEFINED too.
using SolverFactory =
    std::function<IkSolverHandle(const KDL::Chain& chain, const IkLimits& limits, const SolverOptions& options)>;

/// \brief Why a name cannot be registered (empty if it can): empty, too long, not of the allowed
/// characters, or reserved (a built-in name, "list"). Does not look at what is registered now.
std::string solverNameProblem(const std::string& name);

/// \brief Makes \p factory available as \p name through makeIkSolver, ikSolverNames (after the built-ins,
/// in the order of registration) and everything that takes a solver name (the CLI's `--solver`, Python's
/// IkSolver).
/// \return ok; or core::Outcome::invalid_input with the reason in \c message and the name in \c where: a
///   name refused by solverNameProblem, a name already registered (by whom: a plugin's file, or "the
///   program"), an empty \p factory. Nothing is replaced.
core::Result registerSolver(const std::string& name, SolverFactory factory);

/// \brief Removes a registered name. Solvers made by it before keep working. Built-in names cannot be
/// removed. \return true if \p name was registered and now is not.
bool unregisterSolver(const std::string& name);

/// \brief The names registered now, in the order of registration (without the built-ins).
std::vector<std::string> registeredSolverNames();

/// \brief A registration that ends with its scope: the destructor unregisters the name, unless it was
/// unregistered, and registered again by someone else, meanwhile (it removes only its own registration).
/// Movable, not copyable.
class ScopedSolverRegistration {
 public:
  /// Registers as registerSolver does; result() says whether it did.
  ScopedSolverRegistration(const std::string& name, SolverFactory factory);
  ScopedSolverRegistration(ScopedSolverRegistration&& other) noexcept;
  ScopedSolverRegistration& operator=(ScopedSolverRegistration&& other) noexcept;
  ScopedSolverRegistration(const ScopedSolverRegistration&) = delete;
  ScopedSolverRegistration& operator=(const ScopedSolverRegistration&) = delete;
  ~ScopedSolverRegistration();

  const std::string& name() const noexcept { return name_; }
  const core::Result& result() const noexcept { return result_; }
  explicit operator bool() const noexcept { return id_ != 0; }

 private:
  std::string name_;
  core::Result result_;
  std::uint64_t id_ = 0;  // 0: registered nothing (refused, or moved from)
};

/// \brief What a plugin's entry point receives (ik/solver_plugin.hpp): add() each solver. The loader
/// registers all of them or, if any name is refused, none.
class SolverRegistrar {
 public:
  struct Entry {
    std::string name;
    SolverFactory factory;
  };
  /// Adds a solver to register under \p name.
  void add(std::string name, SolverFactory factory) { entries_.push_back({std::move(name), std::move(factory)}); }
  /// Says that the plugin cannot register (e.g. something it needs is missing); the load fails with \p reason.
  void fail(std::string reason) { failure_ = std::move(reason); }

  const std::vector<Entry>& entries() const noexcept { return entries_; }
  const std::string& failure() const noexcept { return failure_; }

 private:
  std::vector<Entry> entries_;
  std::string failure_;
};

/// \brief Why loadSolverPlugin failed.
enum class PluginFailure {
  none,                  ///< loaded
  no_file,               ///< no such file, or not a regular file
  cannot_open,           ///< dlopen() refused it (not a shared library, a missing dependency, ...): dlerror's text
  no_entry_point,        ///< a shared library, but not a kuka_kdl solver plugin (no KUKA_KDL_SOLVER_PLUGIN in it)
  version_mismatch,      ///< built against another minor version of kuka_kdl
  registration_refused,  ///< its entry point failed or threw, it added no solver, or a name was refused
};

/// \brief The outcome of loadSolverPlugin.
struct PluginLoad {
  std::string path;                ///< the file, as given
  std::vector<std::string> names;  ///< the solver names it registered (on success)
  bool already_loaded = false;     ///< it had been loaded before: nothing ran again, \c names are the first load's
  PluginFailure failure = PluginFailure::none;
  std::string error;  ///< empty on success; otherwise one sentence that names the file
  explicit operator bool() const noexcept { return failure == PluginFailure::none; }
};

/// \brief Loads the solver plugin \p path (a file path, not a library name: it is not searched on
/// LD_LIBRARY_PATH; a relative path is relative to the working directory), checks that it was built
/// against this minor version of kuka_kdl (core::version()) and lets it register its solvers (ik/solver_plugin.hpp).
///
/// Thread-safe; never throws for a bad file and never prints. Loading the same file again (by any path)
/// does nothing and succeeds with \c already_loaded. A plugin is never unloaded, also when it fails
/// (its static constructors have run). Loading a plugin runs its code: load only files you trust.
PluginLoad loadSolverPlugin(const std::string& path);

}  // namespace kuka_kdl::ik
