/// \file
/// \brief Options and tolerances shared by kuka_kdl's analytic IK solvers (all three methods).
#pragma once

#include <kuka_kdl/ik/ik_solution.hpp>

namespace kuka_kdl::ik {

/// \brief Numerical tolerances of the analytic solvers.
struct Tolerances {
  double singular = 1e-6;  ///< warn when |sin θ5|, the wrist centre's distance to A1 (relative to
                           ///< the arm length) or the elbow's |sin| is below this
  double reach = 1e-10;    ///< relative overshoot of the elbow cosine still clamped to ±1
  double target = 1e-6;    ///< a target rotation R is proper when max |RᵀR − I| <= this and det R > 0
};

/// \brief Options of the analytic solvers (ChainIkSolverPos_Analytic and its subclasses).
struct SolverOptions {
  DistanceMetric metric = DistanceMetric::l2;  ///< how CartToJnt picks the solution nearest the seed
  Tolerances tolerances;
};

// The 0.2 names, for one release.
using OpwTolerances [[deprecated("use kuka_kdl::ik::Tolerances")]] = Tolerances;
using OpwSolverOptions [[deprecated("use kuka_kdl::ik::SolverOptions")]] = SolverOptions;

}  // namespace kuka_kdl::ik
