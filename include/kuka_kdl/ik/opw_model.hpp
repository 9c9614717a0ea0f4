/// \file
/// \brief The ortho-parallel 6R arm with a spherical wrist (OPW; Brandstötter, Angerer & Hofbaur,
///        2014), as kuka_kdl parametrises it, and its extraction from a KDL chain.
///
/// Canonical model (all lengths in m, angles in rad). In the canonical base frame B (z along the A1
/// axis, x towards the A2 axis, origin on the A1 axis), with θ the canonical joint angles:
///
///   W  = Rz(θ1)·( (a1, b, c1) + Ry(θ2)·(c2, 0, 0) + Ry(θ2+θ3)·(c3, 0, −a2) )     wrist centre
///   R  = Rz(θ1)·Ry(θ2+θ3)·Rx(θ4)·Ry(θ5)·Rx(θ6)                                 flange rotation
///   F  = [R | W + c4·R·x̂]                                                        canonical flange
///
/// so at θ = 0 the arm is stretched along +x (KUKA's zero pose). The chain's joint values map to θ by
/// θ_i = sign_i·q_i + offset_i, and the chain's tip frame is T = base·F·tool. All of these are
/// measured on the chain, never typed in: see extractOpwModel().
#pragma once

#include <kuka_kdl/core/conversions.hpp>

#include <kuka_kdl/core/eigen_abi.hpp>
#include <Eigen/Geometry>
#include <kdl/chain.hpp>
#include <kdl/frames.hpp>

#include <array>
#include <string>

namespace kuka_kdl::ik {

/// \brief Geometric parameters, named as in Brandstötter et al. and with their signs (checked against
///        the published opw_kinematics parameters of 24 arms of four vendors: tests/third_party): a
///        positive a2 puts the A4 axis below A3 when the arm is stretched, as on the KR 16 and KR 6 (the
///        KR 10 R1420 and KR 6 R700 sixx have it above: a negative a2).
struct OpwGeometry {
  double a1 = 0, a2 = 0, b = 0, c1 = 0, c2 = 0, c3 = 0, c4 = 0;
};

/// \brief A complete OPW description of a KDL chain: only the parameters, nothing derived from them
///        (the solvers derive what they need when they are built), so every value set here is consistent.
struct OpwModel {
  OpwGeometry g;
  std::array<double, 6> sign{1, 1, 1, 1, 1, 1};            ///< θ_i = sign_i·q_i + offset_i
  std::array<double, 6> offset{0, 0, 0, 0, 0, 0};          ///< rad
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();  ///< chain base frame -> canonical base B
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();  ///< canonical flange F -> chain tip

  /// √(c3² + a2²): A3 to the wrist centre.
  double forearmLength() const noexcept;
  /// ψ = atan2(a2, c3): the forearm's offset angle.
  double forearmAngle() const noexcept;
  /// The chain's A3 value with the wrist centre on the A2-A3 line (KUKA Status bit 1 compares A3 with it).
  double q3Stretched() const noexcept;
  Eigen::Isometry3d baseInverse() const noexcept { return base.inverse(); }
  Eigen::Isometry3d toolInverse() const noexcept { return tool.inverse(); }
};

/// \brief A KDL frame as an Eigen isometry.
[[deprecated("use kuka_kdl::core::toEigen")]] inline Eigen::Isometry3d toIsometry(const KDL::Frame& f) {
  return core::toEigen(f);
}

/// \brief Canonical forward kinematics: the chain's tip frame for chain joint values \p q (6 values).
Eigen::Isometry3d opwForward(const OpwModel& m, const double* q) noexcept;

/// \brief Result of extracting an OPW model from a chain.
struct OpwExtraction {
  bool ok = false;
  std::string property;  ///< the first property that fails (stable name, e.g. "axes_2_3_parallel")
  std::string message;   ///< human-readable: what was measured
  OpwModel model;
  double fk_residual = 0;  ///< max |canonical FK − KDL FK| over the check configurations (m or rad)
};

/// \brief Measures the OPW parameters of \p chain at q = 0 and checks that it belongs to the class:
///        six revolute joints, axis 1 ⟂ axis 2, axes 2 ∥ 3, axis 3 ⟂ axis 4, axes 4, 5, 6 concurrent
///        with 4 ⟂ 5 ⟂ 6, and finally the canonical FK equal to KDL's on seeded random configurations.
///        Fixed segments before the first joint become \c base, those after the last joint \c tool
///        (c4 is the distance from the wrist centre to the frame ending the first fixed segment after
///        joint 6, the flange, when there is one).
/// \param tol geometric tolerance (m for distances, rad-equivalent for directions).
OpwExtraction extractOpwModel(const KDL::Chain& chain, double tol = 1e-9);

}  // namespace kuka_kdl::ik
