/// \file
/// \brief The standard D-H description of an OPW arm that ChainIkSolverPos_Paul derives from the
///        measured model and checks against the chain's forward kinematics (the welding paper's Table I,
///        done right): ChainIkSolverPos_Paul::dhArm().
#pragma once

#include <kuka_kdl/kinematics/dh.hpp>

#include <kuka_kdl/core/eigen_abi.hpp>
#include <Eigen/Geometry>

namespace kuka_kdl::ik {

/// \brief A standard D-H description of an OPW arm without lateral offset (b = 0):
///        chain tip = base · A1(q1)…A6(q6) · tool.
struct DhArm {
  kinematics::DhRow rows[6];
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
  double q3_stretched = 0;  ///< the chain's A3 value with the arm stretched (KUKA Status bit 1)
};

}  // namespace kuka_kdl::ik
