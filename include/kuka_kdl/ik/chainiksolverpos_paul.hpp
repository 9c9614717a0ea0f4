/// \file
/// \brief The welding paper's inverse kinematics (Dahari & Tan, KR-16KS, §III.C, Eq. 27–58): premultiply
///        ⁰T₆ by A_n⁻¹ and equate elements (Paul's method), done right, on a correct D-H model of the arm.
///
/// The paper's Table I is not the KR 16 arm and its Eq. 28–58 do not invert its own model (see the
/// README errata). Here the D-H table is derived from the OPW parameters measured on the KDL chain and
/// checked against the chain's forward kinematics; the method is the paper's:
///   - A₁⁻¹·⁰T₆ element (3,4) (wrist centre): −s1·px + c1·py = 0 → θ1 = atan2(py, px) or + π;
///   - elements (1,4), (2,4): κ = c1·px + s1·py − a1 = d4·s23 + a3·c23 + a2·c2 and
///     λ = d1 − pz = −d4·c23 + a3·s23 + a2·s2; squared and added:
///     d4·s3 + a3·c3 = (κ² + λ² − a2² − a3² − d4²)/(2·a2) → θ3 (two roots), then θ2 from the linear pair;
///   - (A₁A₂A₃)⁻¹·⁰T₆ = A₄A₅A₆, elements (1,3), (2,3), (3,3): θ4 = atan2(r23, r13),
///     θ5 = atan2(√(r13² + r23²), r33); elements (3,1), (3,2): θ6 = atan2(r32, −r31).
#pragma once

#include <kuka_kdl/ik/chainiksolverpos_analytic.hpp>
#include <kuka_kdl/kinematics/dh.hpp>

namespace kuka_kdl {

namespace ik {

/// \brief A standard D-H description of an OPW arm without lateral offset (b = 0):
///        chain tip = base · A1(q1)…A6(q6) · tool.
struct DhArm {
  kinematics::DhRow rows[6];
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
  double q3_stretched = 0;
};

/// \brief The D-H table of \p m (d1 = c1, a1; a2 = c2; a3 = a2_OPW, α3 = 90°, θ3 offset 90°; d4 = c3;
///        d6 = c4; α = −90, 0, 90, −90, 90, 0), checked against the OPW forward kinematics.
/// \return false with \p why when b ≠ 0 or the check fails.
bool dhArmFromOpw(const OpwModel& m, DhArm& out, std::string* why);

/// \brief Paul's method on \p arm; branches in the fixed order of opw_kernel.hpp.
int paulSolve(const DhArm& arm, const Eigen::Isometry3d& tip, const double* seed, OpwBranches& out,
              const OpwTolerances& tol = {}) noexcept;

}  // namespace ik

/// \brief Paul's method (the welding paper's, done right) behind the common analytic interface.
class ChainIkSolverPos_Paul : public ChainIkSolverPos_Analytic {
 public:
  ChainIkSolverPos_Paul(const KDL::Chain& chain, const KDL::JntArray& q_min, const KDL::JntArray& q_max,
                        const KDL::JntArray& v_max = KDL::JntArray(), const Options& options = Options())
      : ChainIkSolverPos_Analytic(chain, q_min, q_max, v_max, options) {
    updateInternalDataStructures();
  }
  explicit ChainIkSolverPos_Paul(const KDL::Chain& chain, const Options& options = Options())
      : ChainIkSolverPos_Paul(chain, KDL::JntArray(), KDL::JntArray(), KDL::JntArray(), options) {}

  const char* name() const noexcept override { return "paul"; }
  const ik::DhArm& dhArm() const noexcept { return arm_; }

 protected:
  int solveBranches(const Eigen::Isometry3d& tip, const double* seed, ik::OpwBranches& out) noexcept override {
    return ik::paulSolve(arm_, tip, seed, out, options().tolerances);
  }
  bool rebuild(std::string* why) override { return ik::dhArmFromOpw(model(), arm_, why); }

 private:
  ik::DhArm arm_;
};

}  // namespace kuka_kdl
