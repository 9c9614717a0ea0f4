#include <kuka_kdl/model/inertia.hpp>

#include <kuka_kdl/core/conversions.hpp>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace kuka_kdl::model {

namespace {

Eigen::Matrix3d tensorAsWritten(const InertialInfo& in) {
  Eigen::Matrix3d t;
  t << in.ixx, in.ixy, in.ixz,  //
      in.ixy, in.iyy, in.iyz,   //
      in.ixz, in.iyz, in.izz;
  return t;
}

}  // namespace

// ---- the algebra ------------------------------------------------------------------------------------

Eigen::Matrix3d parallelAxis(double mass, const Eigen::Vector3d& d) {
  return mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
}

Eigen::Matrix3d inertiaAboutOrigin(double mass, const Eigen::Vector3d& com, const Eigen::Matrix3d& inertia_com) {
  return inertia_com + parallelAxis(mass, com);
}

Eigen::Matrix3d inertiaAboutCom(double mass, const Eigen::Vector3d& com, const Eigen::Matrix3d& inertia_origin) {
  return inertia_origin - parallelAxis(mass, com);
}

Eigen::Matrix3d rotateTensor(const Eigen::Matrix3d& r, const Eigen::Matrix3d& inertia, double scale) {
  // One expression, so that Eigen evaluates it as (s·(R·I))·Rᵀ whatever s is: with s = 1 exactly R·I·Rᵀ,
  // and with a density the rounding the shipped URDFs were generated with.
  return scale * (r * inertia * r.transpose());
}

Eigen::Matrix3d toMatrix(const KDL::RotationalInertia& inertia) {
  Eigen::Matrix3d m;
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) m(i, k) = inertia.data[3 * i + k];
  return m;
}

Eigen::Matrix4d pseudoInertiaFromOrigin(double mass, const Eigen::Vector3d& com,
                                        const Eigen::Matrix3d& inertia_origin) {
  Eigen::Matrix4d j = Eigen::Matrix4d::Zero();
  j.topLeftCorner<3, 3>() = 0.5 * inertia_origin.trace() * Eigen::Matrix3d::Identity() - inertia_origin;
  j.topRightCorner<3, 1>() = mass * com;
  j.bottomLeftCorner<1, 3>() = mass * com.transpose();
  j(3, 3) = mass;
  return j;
}

Eigen::Matrix4d pseudoInertia(double mass, const Eigen::Vector3d& com, const Eigen::Matrix3d& inertia_com) {
  return pseudoInertiaFromOrigin(mass, com, inertiaAboutOrigin(mass, com, inertia_com));
}

Eigen::Matrix4d pseudoInertia(const KDL::RigidBodyInertia& body) {
  // KDL's RigidBodyInertia keeps the rotational inertia about the frame origin.
  return pseudoInertiaFromOrigin(body.getMass(), core::toEigen(body.getCOG()), toMatrix(body.getRotationalInertia()));
}

KDL::RigidBodyInertia fromPseudoInertia(const Eigen::Matrix4d& j) {
  const double m = j(3, 3);
  const Eigen::Matrix3d sigma = j.topLeftCorner<3, 3>();
  const Eigen::Matrix3d io = sigma.trace() * Eigen::Matrix3d::Identity() - sigma;  // about the origin
  const Eigen::Vector3d c = j.topRightCorner<3, 1>() / m;
  // KDL's constructor takes the rotational inertia about the centre of mass.
  const Eigen::Matrix3d ic = inertiaAboutCom(m, c, io);
  return KDL::RigidBodyInertia(m, core::toKdl(c),
                               KDL::RotationalInertia(ic(0, 0), ic(1, 1), ic(2, 2), ic(0, 1), ic(0, 2), ic(1, 2)));
}

// ---- URDF <inertial> ----------------------------------------------------------------------------------

Eigen::Matrix3d inertiaInLinkAxes(const InertialInfo& inertial) {
  return rotateTensor(core::toEigen(inertial.origin.M), tensorAsWritten(inertial));
}

KDL::RigidBodyInertia toRigidBodyInertia(const InertialInfo& inertial) {
  // Same recipe as kdl_parser: rotate the tensor about the centre of mass into the link axes through a
  // massless RigidBodyInertia, then build the body with the centre of mass at origin.p.
  const KDL::RotationalInertia written(inertial.ixx, inertial.iyy, inertial.izz, inertial.ixy, inertial.ixz,
                                       inertial.iyz);
  const KDL::RigidBodyInertia rotated = inertial.origin.M * KDL::RigidBodyInertia(0, KDL::Vector::Zero(), written);
  return KDL::RigidBodyInertia(inertial.mass, inertial.origin.p, rotated.getRotationalInertia());
}

// ---- physical consistency -----------------------------------------------------------------------------

InertiaCheck checkInertia(double mass, const Eigen::Vector3d& com, const Eigen::Matrix3d& inertia_com,
                          double rel_tol) noexcept {
  InertiaCheck c;
  c.finite = std::isfinite(mass) && com.allFinite() && inertia_com.allFinite();
  if (!c.finite) {
    c.mass_positive = c.positive_definite = c.triangle = c.pseudo_inertia_pd = false;
    return c;
  }
  c.mass_positive = mass > 0;
  const Eigen::Matrix3d sym = 0.5 * (inertia_com + inertia_com.transpose());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(sym, Eigen::EigenvaluesOnly);
  c.principal_moments = eig.eigenvalues();
  const double scale = std::max(1e-300, c.principal_moments.cwiseAbs().maxCoeff());
  const double tol = rel_tol * scale;
  c.positive_definite =
      (inertia_com - inertia_com.transpose()).cwiseAbs().maxCoeff() <= tol && c.principal_moments.minCoeff() > 0;
  const Eigen::Vector3d& p = c.principal_moments;
  c.triangle = p(0) + p(1) >= p(2) - tol;  // ascending order: the smallest pair is the binding one
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eig4(pseudoInertia(mass, com, sym), Eigen::EigenvaluesOnly);
  c.min_pseudo_eigenvalue = eig4.eigenvalues().minCoeff();
  c.pseudo_inertia_pd = c.mass_positive && c.min_pseudo_eigenvalue > 0;
  return c;
}

InertiaCheck checkInertia(const InertialInfo& inertial, double rel_tol) noexcept {
  return checkInertia(inertial.mass, core::toEigen(inertial.origin.p), inertiaInLinkAxes(inertial), rel_tol);
}

}  // namespace kuka_kdl::model
