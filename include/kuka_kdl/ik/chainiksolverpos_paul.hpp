/// \file
/// \brief The welding paper's inverse kinematics (Dahari & Tan, KR-16KS, §III.C,
///        Eq. 27–58): premultiply ⁰T₆ by A_n⁻¹ and equate elements (Paul's method), done right, on a
///        correct D-H model of the arm (kuka_kdl/ik/dh_arm.hpp).
///
/// The paper's Table I is not the KR 16 arm and its Eq. 28–58 do not invert its own model (see the
/// docs/errata.md). Here the D-H table is derived from the OPW parameters measured on the KDL chain and
/// checked against the chain's forward kinematics; the method is the paper's:
///   - A₁⁻¹·⁰T₆ element (3,4) (wrist centre): −s1·px + c1·py = 0 → θ1 = atan2(py, px) or + π;
///   - elements (1,4), (2,4): κ = c1·px + s1·py − a1 = d4·s23 + a3·c23 + a2·c2 and
///     λ = d1 − pz = −d4·c23 + a3·s23 + a2·s2; squared and added:
///     d4·s3 + a3·c3 = (κ² + λ² − a2² − a3² − d4²)/(2·a2) → θ3 (two roots), then θ2 from the linear pair;
///   - (A₁A₂A₃)⁻¹·⁰T₆ = A₄A₅A₆, elements (1,3), (2,3), (3,3): θ4 = atan2(r23, r13),
///     θ5 = atan2(√(r13² + r23²), r33); elements (3,1), (3,2): θ6 = atan2(r32, −r31).
#pragma once

#include <kuka_kdl/ik/chainiksolverpos_analytic.hpp>
#include <kuka_kdl/ik/dh_arm.hpp>

namespace kuka_kdl::ik {

/// \brief Paul's method (the welding paper's, done right) behind the common analytic interface.
///        Constructors: (chain, q_min, q_max, v_max = {}, options = {}) and (chain, options = {}).
///        A chain with a lateral offset (b ≠ 0) is refused (rebuildError(), E_NOT_OPW_CHAIN).
class ChainIkSolverPos_Paul : public detail::AnalyticSolver<detail::Method::paul> {
 public:
  using AnalyticSolver::AnalyticSolver;
  /// The D-H table derived from the measured model and checked against its forward kinematics.
  const DhArm& dhArm() const noexcept;
};

}  // namespace kuka_kdl::ik

// Top-level names (docs/architecture.md "Namespaces")
namespace kuka_kdl {
using ik::ChainIkSolverPos_Paul;
}  // namespace kuka_kdl
