/// \file
/// \brief URDF <inertial> <-> KDL::RigidBodyInertia, and the physical-consistency tests on inertias.
#pragma once

#include <kuka_kdl/model/robot_model.hpp>

#include <Eigen/Core>
#include <kdl/rigidbodyinertia.hpp>

namespace kuka_kdl {

/// \brief The KDL inertia of a URDF <inertial>, as kdl_parser computes it: mass as written, centre
///        of mass = origin.p, and the rotational inertia about the centre of mass rotated from the
///        inertial frame into the link frame (R·I·Rᵀ with R = origin.M).
KDL::RigidBodyInertia toRigidBodyInertia(const InertialInfo& inertial);

/// \brief The 3x3 inertia tensor of \p inertial about its centre of mass, in link axes (R·I·Rᵀ).
Eigen::Matrix3d inertiaInLinkAxes(const InertialInfo& inertial);

/// \brief The 4x4 pseudo-inertia J = [[Σ, m·c],[m·cᵀ, m]] about the link frame origin, with
///        Σ = ∫ r rᵀ dm = ½·tr(I)·1 − I (I about the link origin), as in Fu, Gonzalez & Lee (1987)
///        and the KR 6 chapter's Eq. 15 (whose off-diagonal entries are +∫xy dm).
/// \param mass kg; \param com centre of mass in link frame, m; \param inertia_com about the
///        centre of mass in link axes, kg·m².
Eigen::Matrix4d pseudoInertia(double mass, const Eigen::Vector3d& com, const Eigen::Matrix3d& inertia_com);

/// \brief The result of the physical-consistency test of one rigid body.
struct InertiaCheck {
  bool finite = true;             ///< no NaN/Inf in mass, centre of mass or tensor
  bool mass_positive = true;      ///< m > 0
  bool positive_definite = true;  ///< inertia about the centre of mass has eigenvalues > 0
  bool triangle = true;           ///< principal moments satisfy I1 + I2 >= I3 for every permutation
  bool pseudo_inertia_pd = true;  ///< 4x4 pseudo-inertia positive definite (equivalent, given m>0)
  Eigen::Vector3d principal_moments = Eigen::Vector3d::Zero();  ///< ascending, kg·m²
  double min_pseudo_eigenvalue = 0;                             ///< smallest eigenvalue of the pseudo-inertia

  bool physical() const noexcept {
    return finite && mass_positive && positive_definite && triangle && pseudo_inertia_pd;
  }
};

/// \brief Checks mass > 0, symmetric positive definiteness, triangle inequalities and positive
///        definiteness of the pseudo-inertia, with a relative tolerance \p rel_tol on the moments.
InertiaCheck checkInertia(double mass, const Eigen::Vector3d& com, const Eigen::Matrix3d& inertia_com,
                          double rel_tol = 1e-12) noexcept;

/// \brief Convenience overload for a URDF inertial.
InertiaCheck checkInertia(const InertialInfo& inertial, double rel_tol = 1e-12) noexcept;

}  // namespace kuka_kdl
