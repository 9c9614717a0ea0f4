/// \file
/// \brief Private (src/ik only): the kernel of ChainIkSolverPos_Quadratic; the method is
///        described in kuka_kdl/ik/chainiksolverpos_quadratic.hpp.
#pragma once

#include "opw_kernel.hpp"

#include <array>

namespace kuka_kdl::ik {

/// \brief The chapter's planar positioning by quadratics: up to two (θ1, θ1 + θ2) pairs for the wrist
///        centre at (X, Z) from A2, angles measured from the arm's x towards +Z.
/// \return the number of solutions (0: out of reach); solutions[i] = {θ1, θ1 + θ2}.
int quadraticArm(double x, double z, double l3, double l4, std::array<std::array<double, 2>, 2>& solutions,
                 double reach_tol = 1e-10) noexcept;

/// \brief Eq. 3–6 for the positioning joints plus the spherical wrist; fixed branch order.
int quadraticSolve(const KernelModel& m, const Eigen::Isometry3d& tip, const double* seed, Branches& out,
                   const Tolerances& tol = {}) noexcept;

}  // namespace kuka_kdl::ik
