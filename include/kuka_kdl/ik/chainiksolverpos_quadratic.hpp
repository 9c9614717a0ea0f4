/// \file
/// \brief The KR 6 chapter's inverse kinematics (Archila Díaz, Dutra & Pinto, §2.2, Eq. 3–6): the
///        positioning joints from two quadratic equations in sin θ, done right, completed with the
///        spherical wrist for a full 6-DOF solution.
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

#include <array>

namespace kuka_kdl {

namespace ik {

/// \brief The chapter's planar positioning by quadratics: up to two (θ1, θ1 + θ2) pairs for the wrist
///        centre at (X, Z) from A2, angles measured from the arm's x towards +Z.
/// \return the number of solutions (0: out of reach); solutions[i] = {θ1, θ1 + θ2}.
int quadraticArm(double x, double z, double l3, double l4, std::array<std::array<double, 2>, 2>& solutions,
                 double reach_tol = 1e-10) noexcept;

/// \brief Eq. 3–6 for the positioning joints plus the spherical wrist; fixed branch order.
int quadraticSolve(const OpwModel& m, const Eigen::Isometry3d& tip, const double* seed, OpwBranches& out,
                   const OpwTolerances& tol = {}) noexcept;

}  // namespace ik

/// \brief The chapter's quadratic-equation method (done right) behind the common analytic interface.
class ChainIkSolverPos_Quadratic : public ChainIkSolverPos_Analytic {
 public:
  ChainIkSolverPos_Quadratic(const KDL::Chain& chain, const KDL::JntArray& q_min, const KDL::JntArray& q_max,
                             const KDL::JntArray& v_max = KDL::JntArray(), const Options& options = Options())
      : ChainIkSolverPos_Analytic(chain, q_min, q_max, v_max, options) {
    updateInternalDataStructures();
  }
  explicit ChainIkSolverPos_Quadratic(const KDL::Chain& chain, const Options& options = Options())
      : ChainIkSolverPos_Quadratic(chain, KDL::JntArray(), KDL::JntArray(), KDL::JntArray(), options) {}

  const char* name() const noexcept override { return "quadratic"; }

 protected:
  int solveBranches(const Eigen::Isometry3d& tip, const double* seed, ik::OpwBranches& out) noexcept override {
    return ik::quadraticSolve(model(), tip, seed, out, options().tolerances);
  }
  bool rebuild(std::string* why) override {
    if (model().g.b == 0) return true;
    if (why) *why = "the chapter's planar method needs an arm without lateral offset (b = 0)";
    return false;
  }
};

}  // namespace kuka_kdl
