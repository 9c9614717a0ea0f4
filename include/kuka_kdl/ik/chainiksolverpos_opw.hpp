/// \file
/// \brief The OPW closed form (Brandstötter, Angerer & Hofbaur 2014; derived for kuka_kdl in
///        opw_kernel.hpp) as a drop-in KDL::ChainIkSolverPos. Replaces KDL::ChainIkSolverPos_NR_JL.
#pragma once

#include <kuka_kdl/ik/chainiksolverpos_analytic.hpp>

namespace kuka_kdl {

/// \brief Closed-form IK for ortho-parallel arms with a spherical wrist (see ChainIkSolverPos_Analytic
///        for the interface, the codes, the metrics, limits and thread safety).
class ChainIkSolverPos_OPW : public ChainIkSolverPos_Analytic {
 public:
  /// \param q_min, q_max joint limits (rad, 6 values; ±infinity for none).
  /// \param v_max axis speed limits (rad/s), used by DistanceMetric::time; empty: all 1.
  ChainIkSolverPos_OPW(const KDL::Chain& chain, const KDL::JntArray& q_min, const KDL::JntArray& q_max,
                       const KDL::JntArray& v_max = KDL::JntArray(), const Options& options = Options())
      : ChainIkSolverPos_Analytic(chain, q_min, q_max, v_max, options) {
    updateInternalDataStructures();
  }
  /// Without joint limits.
  explicit ChainIkSolverPos_OPW(const KDL::Chain& chain, const Options& options = Options())
      : ChainIkSolverPos_OPW(chain, KDL::JntArray(), KDL::JntArray(), KDL::JntArray(), options) {}

  const char* name() const noexcept override { return "opw"; }

 protected:
  int solveBranches(const Eigen::Isometry3d& tip, const double* seed, ik::OpwBranches& out) noexcept override {
    return ik::opwSolve(model(), tip, seed, out, options().tolerances);
  }
};

}  // namespace kuka_kdl
