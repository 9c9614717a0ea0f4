/// \file
/// \brief Denavit-Hartenberg forward kinematics (standard convention), Eigen only, shares no code
///        with KDL. Used as an independent oracle for the URDF/KDL models.
#pragma once

#include <kuka_kdl/core/eigen_abi.hpp>
#include <Eigen/Geometry>

#include <cstddef>

namespace kuka_kdl::kinematics {

/// \brief One row of a standard D-H table; the joint angle is θ = sign·q + offset.
/// \note Units: m and rad.
struct DhRow {
  double d = 0;
  double a = 0;
  double alpha = 0;
  double offset = 0;  ///< added to the joint angle
  double sign = 1;    ///< +1 or −1: how the controller's axis angle maps to the D-H θ
};

/// \brief A_i = Rz(θ)·Tz(d)·Tx(a)·Rx(α) (Denavit & Hartenberg 1955; the welding paper's Eq. 1).
Eigen::Isometry3d dhTransform(double theta, double d, double a, double alpha) noexcept;

/// \brief base · A_1(q_1) ⋯ A_n(q_n) · tool for \p n rows and \p n joint values.
Eigen::Isometry3d dhForward(const DhRow* rows, const double* q, std::size_t n, const Eigen::Isometry3d& base,
                            const Eigen::Isometry3d& tool) noexcept;

}  // namespace kuka_kdl::kinematics
