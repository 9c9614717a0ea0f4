// The registry behind ik::registerSolver, shared by the factory (lookup), the registration functions and
// the plugin loader (all-or-none registration of a plugin's solvers). Private to the ik area.
#pragma once

#include <kuka_kdl/ik/solver_registry.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace kuka_kdl::ik::detail {

/// The five built-in names, in makeIkSolver's order.
const std::vector<std::string>& builtinSolverNames();

/// The factory registered as \p name, or null. The caller calls it without the registry's lock.
std::shared_ptr<const SolverFactory> findRegisteredSolver(const std::string& name);

/// Registers every entry or, if any is refused, none: ok, or invalid_input with the first reason.
/// \p origin is who registers ("the program", "the plugin FILE"), for the messages of later refusals;
/// \p ids (if not null) receives one id per entry, for unregisterById.
core::Result registerAll(const std::vector<SolverRegistrar::Entry>& entries, const std::string& origin,
                         std::vector<std::uint64_t>* ids);

/// Removes \p name if it is still the registration \p id. \return whether it did.
bool unregisterById(const std::string& name, std::uint64_t id);

}  // namespace kuka_kdl::ik::detail
