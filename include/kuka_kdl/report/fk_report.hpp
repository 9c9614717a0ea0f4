/// \file
/// \brief The forward kinematics of a chain at given joint values, and its text and JSON as `kuka-kdl fk`
///        prints them (kuka_kdl::report). Nothing here prints.
#pragma once

#include <kuka_kdl/core/result.hpp>
#include <kuka_kdl/model/robot_model.hpp>
#include <kuka_kdl/task/report_header.hpp>

#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>

#include <string>
#include <vector>

namespace kuka_kdl::report {

/// \brief The tip frame of a chain at joint values \c q, and the joints outside their position limits.
struct FkResult {
  core::Result result;  ///< ok; invalid_input (q of another size than the chain's joints, where "q"), or
                        ///< no_solution (KDL's solver failed: "forward kinematics failed")
  KDL::JntArray q;      ///< the joint values (rad)
  KDL::Frame frame;     ///< the tip in the chain's base
  std::vector<std::string> joints_outside_limits;  ///< in the chain's order
};

/// \brief The tip frame of \p chain at \p q by KDL::ChainFkSolverPos_recursive. Never throws for bad input.
FkResult forwardKinematics(const KinematicChain& chain, const KDL::JntArray& q);

/// \brief The text of `kuka-kdl fk`: model and robot, chain, q in degrees, the 4x4 frame, position,
///        quaternion, roll-pitch-yaw and KUKA X, Y, Z, A, B, C. Lines end in "\n".
std::string fkText(const task::ReportHeader& header, const KinematicChain& chain, const FkResult& fk);

/// \brief The JSON of `kuka-kdl fk --json` (indent 2, a final "\n"): model, robot, base, tip, joint_names,
///        q, in_limits, joints_outside_limits, frame (4x4 by rows), position, quaternion {x, y, z, w}, rpy,
///        kuka_xyzabc {x, y, z, a, b, c} (mm, deg).
std::string fkJson(const task::ReportHeader& header, const KinematicChain& chain, const FkResult& fk);

}  // namespace kuka_kdl::report
