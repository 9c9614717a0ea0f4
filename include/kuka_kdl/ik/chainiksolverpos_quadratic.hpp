/// \file
/// \brief The KR 6 chapter's inverse kinematics (Archila Díaz, Dutra & Pinto,
///        §2.2, Eq. 3–6): the positioning joints from two quadratic equations in sin θ, done right,
///        completed with the spherical wrist for a full 6-DOF solution.
///
/// With X, Z the wrist centre relative to A2 in the arm plane, L3 = c2 (upper arm) and L4 the forearm
/// from A3 to the wrist centre (√(c3² + a2²): the chapter neglects the offset a2):
///   - Eq. 3–4: A·s² + B·s + C = 0 for s = sin θ1, D = L4² − L3² − X² − Z², A = 4X²L3² + 4Z²L3²,
///     B = 4Z·L3·D, C = D² − 4X²L3²;
///   - Eq. 5–6: the same for the forearm angle θ1 + θ2 with d = L3² − L4² − X² − Z², a = 4X²L4² + 4Z²L4²,
///     b = 4Z·L4·d (printed 4Z·L4·D: a typo), c = d² − 4X²L4².
/// Repairs: sin⁻¹ (Eq. 3, 5) loses the quadrant: the cosine is taken from the linear relation
/// X·cos θ + Z·sin θ = −D/(2·L3) that the quadratic was squared from; each θ1 root is paired with the
/// forearm root that closes the loop; θ2 = (θ1 + θ2) − θ1.
#pragma once

#include <kuka_kdl/ik/chainiksolverpos_analytic.hpp>

namespace kuka_kdl::ik {

/// \brief The chapter's quadratic-equation method (done right) behind the common analytic interface.
///        Constructors: (chain, q_min, q_max, v_max = {}, options = {}) and (chain, options = {}).
///        A chain with a lateral offset (b ≠ 0) is refused (rebuildError(), E_NOT_OPW_CHAIN).
class ChainIkSolverPos_Quadratic : public detail::AnalyticSolver<detail::Method::quadratic> {
 public:
  using AnalyticSolver::AnalyticSolver;
};

}  // namespace kuka_kdl::ik

// Top-level names (docs/architecture.md "Namespaces")
namespace kuka_kdl {
using ik::ChainIkSolverPos_Quadratic;
}  // namespace kuka_kdl
