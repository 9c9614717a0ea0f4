/// \file
/// \brief The inertia algebra of the project, in one home (kuka_kdl::model): the parallel-axis (Steiner)
///        step, rotating a tensor, the 4x4 pseudo-inertia and back, URDF <inertial> <-> KDL, and the
///        physical-consistency test of a rigid body. mass/ and dynamics/ compute with these.
///
/// Conventions: a tensor is the usual one (off-diagonal entries −∫xy dm), in kg·m²; a centre of mass
/// \c com is the vector from the reference point (the frame origin) to the centre of mass, in m.
#pragma once

#include <kuka_kdl/model/robot_model.hpp>

#include <kuka_kdl/core/eigen_abi.hpp>
#include <Eigen/Core>
#include <kdl/rigidbodyinertia.hpp>
#include <kdl/rotationalinertia.hpp>

namespace kuka_kdl::model {

// ---- the algebra ------------------------------------------------------------------------------------

/// \brief The parallel-axis (Steiner) term m·(|d|²·1 − d·dᵀ): what a body of mass \p mass whose centre
///        of mass lies at \p d from a point adds to its inertia about the centre of mass to give its
///        inertia about that point.
Eigen::Matrix3d parallelAxis(double mass, const Eigen::Vector3d& d);

/// \brief The inertia about the frame origin of a body with its centre of mass at \p com and the
///        inertia \p inertia_com about it: I_o = I_c + parallelAxis(m, c).
Eigen::Matrix3d inertiaAboutOrigin(double mass, const Eigen::Vector3d& com, const Eigen::Matrix3d& inertia_com);

/// \brief The inverse step: the inertia about the centre of mass from \p inertia_origin about the frame
///        origin: I_c = I_o − parallelAxis(m, c).
Eigen::Matrix3d inertiaAboutCom(double mass, const Eigen::Vector3d& com, const Eigen::Matrix3d& inertia_origin);

/// \brief A tensor expressed in other axes: s·R·I·Rᵀ, with \p r the rotation from the tensor's axes to
///        the new ones and \p scale s a factor (e.g. the density of a unit-density tensor), 1 by default.
Eigen::Matrix3d rotateTensor(const Eigen::Matrix3d& r, const Eigen::Matrix3d& inertia, double scale = 1);

/// \brief The 3x3 matrix of a KDL rotational inertia (KDL stores it row-major in \c data).
Eigen::Matrix3d toMatrix(const KDL::RotationalInertia& inertia);

/// \brief The 4x4 pseudo-inertia J = [[Σ, m·c],[m·cᵀ, m]] about the frame origin, with
///        Σ = ∫ r rᵀ dm = ½·tr(I_o)·1 − I_o, from the inertia \p inertia_origin about the origin.
Eigen::Matrix4d pseudoInertiaFromOrigin(double mass, const Eigen::Vector3d& com, const Eigen::Matrix3d& inertia_origin);

/// \brief The 4x4 pseudo-inertia J = [[Σ, m·c],[m·cᵀ, m]] about the link frame origin, with
///        Σ = ∫ r rᵀ dm = ½·tr(I)·1 − I (I about the link origin), as in Fu, Gonzalez & Lee (1987)
///        and the KR 6 chapter's Eq. 15 (whose off-diagonal entries are +∫xy dm).
/// \param mass kg; \param com centre of mass in link frame, m; \param inertia_com about the
///        centre of mass in link axes, kg·m².
Eigen::Matrix4d pseudoInertia(double mass, const Eigen::Vector3d& com, const Eigen::Matrix3d& inertia_com);

/// \brief The 4x4 pseudo-inertia of a KDL rigid body in its own frame (KDL keeps the rotational inertia
///        about the frame origin): pseudoInertiaFromOrigin(m, c, I_o).
Eigen::Matrix4d pseudoInertia(const KDL::RigidBodyInertia& body);

/// \brief The rigid-body parameters (m, c, I about the origin) of a 4×4 pseudo-inertia: m = J₄₄,
///        c = J₁:₃,₄/m, I_o = tr(Σ)·1 − Σ. Defined for any symmetric J with J₄₄ ≠ 0, physical or not
///        (so that a printed, impossible J can still be put into a chain and its dynamics evaluated).
KDL::RigidBodyInertia fromPseudoInertia(const Eigen::Matrix4d& j);

// ---- URDF <inertial> ----------------------------------------------------------------------------------

/// \brief The KDL inertia of a URDF <inertial>, as kdl_parser computes it: mass as written, centre
///        of mass = origin.p, and the rotational inertia about the centre of mass rotated from the
///        inertial frame into the link frame (R·I·Rᵀ with R = origin.M).
KDL::RigidBodyInertia toRigidBodyInertia(const InertialInfo& inertial);

/// \brief The 3x3 inertia tensor of \p inertial about its centre of mass, in link axes (R·I·Rᵀ).
Eigen::Matrix3d inertiaInLinkAxes(const InertialInfo& inertial);

// ---- physical consistency -----------------------------------------------------------------------------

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

}  // namespace kuka_kdl::model
