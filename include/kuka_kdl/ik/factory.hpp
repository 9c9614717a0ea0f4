/// \file
/// \brief Position IK solvers by name, each a KDL::ChainIkSolverPos that owns a copy of its chain.
#pragma once

#include <kuka_kdl/ik/chainiksolverpos_analytic.hpp>
#include <kuka_kdl/ik/chainiksolverpos_opw.hpp>
#include <kuka_kdl/ik/chainiksolverpos_paul.hpp>
#include <kuka_kdl/ik/chainiksolverpos_quadratic.hpp>
#include <kuka_kdl/ik/options.hpp>
#include <kuka_kdl/model/robot_model.hpp>

#include <kdl/chainiksolver.hpp>

#include <memory>
#include <string>
#include <vector>

namespace kuka_kdl::ik {

/// \brief Joint limits for a solver (rad, rad/s); empty arrays mean none.
struct IkLimits {
  KDL::JntArray lower, upper, velocity;
};

/// \brief A solver made by makeIkSolver, or why none could be made.
struct IkSolverHandle {
  std::unique_ptr<KDL::ChainIkSolverPos> solver;  ///< owns its chain copy; null on failure
  std::string name;
  std::string error;  ///< empty on success
  /// On failure, the KDL-style code a solver would return: ChainIkSolverPos_Analytic::E_NOT_OPW_CHAIN
  /// for a chain the method cannot serve (\c property names why), KDL::SolverI::E_SIZE_MISMATCH for a
  /// chain without joints or limits of the wrong size, 0 for an unknown name (a usage error); a registered
  /// solver's factory gives its own code < 0 (KDL::SolverI::E_UNDEFINED when it threw or gave none).
  int code = 0;
  std::string property;  ///< with E_NOT_OPW_CHAIN: the failed property (OpwExtraction::property)
  explicit operator bool() const noexcept { return solver != nullptr; }
  /// The analytic solver behind \c solver, for all-branch queries; null for numeric solvers.
  ChainIkSolverPos_Analytic* analytic() const noexcept {
    return dynamic_cast<ChainIkSolverPos_Analytic*>(solver.get());
  }
};

/// \brief The names makeIkSolver accepts now: the five built-ins in a fixed order, then the names registered
/// by ik::registerSolver or a plugin (ik/solver_registry.hpp), in the order of registration. (A copy: the
/// registered names can change at any time, from any thread.)
std::vector<std::string> ikSolverNames();

/// \brief Makes a solver by name:
///   - "opw": ChainIkSolverPos_OPW (closed form, all branches, limits and 2π variants);
///   - "paul": ChainIkSolverPos_Paul (the welding paper's A_n⁻¹ method on a correct D-H model);
///   - "quadratic": ChainIkSolverPos_Quadratic (the KR 6 chapter's Eq. 3–6, repaired, plus the wrist);
///   - "kdl-nr-jl": KDL::ChainIkSolverPos_NR_JL with KDL::ChainIkSolverVel_pinv, 500 iterations,
///     eps 1e-12 (the chapter's Newton/gradient method, Eq. 7–10, as KDL implements it);
///   - "kdl-lma": KDL::ChainIkSolverPos_LMA, 500 iterations, eps 1e-12 (no joint limits);
///   - a name registered by ik::registerSolver or by a plugin (ik::loadSolverPlugin): its factory's solver.
/// A chain without joints gets no solver (KDL's numeric solvers assert on it). Never throws for a bad
/// chain or name: the handle says why.
IkSolverHandle makeIkSolver(const std::string& name, const KDL::Chain& chain, const IkLimits& limits = {},
                            const SolverOptions& options = {});
/// \brief The same with the chain's own URDF limits.
IkSolverHandle makeIkSolver(const std::string& name, const KinematicChain& chain, const SolverOptions& options = {});

}  // namespace kuka_kdl::ik

// Top-level names (docs/architecture.md "Namespaces")
namespace kuka_kdl {
using ik::IkLimits;
using ik::IkSolverHandle;
using ik::makeIkSolver;
}  // namespace kuka_kdl
