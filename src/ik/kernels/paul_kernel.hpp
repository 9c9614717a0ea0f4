/// \file
/// \brief Private (src/ik only): the kernel of ChainIkSolverPos_Paul; the method is
///        described in kuka_kdl/ik/chainiksolverpos_paul.hpp.
#pragma once

#include <kuka_kdl/ik/dh_arm.hpp>
#include "opw_kernel.hpp"

#include <string>

namespace kuka_kdl::ik {

/// \brief The D-H table of \p m (d1 = c1, a1; a2 = c2; a3 = a2_OPW, α3 = 90°, θ3 offset 90°; d4 = c3;
///        d6 = c4; α = −90, 0, 90, −90, 90, 0), checked against the OPW forward kinematics.
/// \return false with \p why when b ≠ 0 or the check fails.
bool dhArmFromOpw(const OpwModel& m, DhArm& out, std::string* why);

/// \brief Paul's method on \p arm; branches in the fixed order of IkSolutionSet.
int paulSolve(const DhArm& arm, const Eigen::Isometry3d& tip, const double* seed, Branches& out,
              const Tolerances& tol = {}) noexcept;

}  // namespace kuka_kdl::ik
