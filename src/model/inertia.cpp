#include <kuka_kdl/model/inertia.hpp>

#include <Eigen/Eigenvalues>

#include <cmath>

namespace kuka_kdl {

namespace {

Eigen::Matrix3d toEigen(const KDL::Rotation& r) {
  Eigen::Matrix3d m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = r(i, j);
  return m;
}

Eigen::Matrix3d tensorAsWritten(const InertialInfo& in) {
  Eigen::Matrix3d t;
  t << in.ixx, in.ixy, in.ixz,  //
      in.ixy, in.iyy, in.iyz,   //
      in.ixz, in.iyz, in.izz;
  return t;
}

}  // namespace

Eigen::Matrix3d inertiaInLinkAxes(const InertialInfo& inertial) {
  const Eigen::Matrix3d r = toEigen(inertial.origin.M);
  return r * tensorAsWritten(inertial) * r.transpose();
}

KDL::RigidBodyInertia toRigidBodyInertia(const InertialInfo& inertial) {
  // Same recipe as kdl_parser: rotate the tensor about the centre of mass into the link axes through a
  // massless RigidBodyInertia, then build the body with the centre of mass at origin.p.
  const KDL::RotationalInertia written(inertial.ixx, inertial.iyy, inertial.izz, inertial.ixy, inertial.ixz,
                                       inertial.iyz);
  const KDL::RigidBodyInertia rotated = inertial.origin.M * KDL::RigidBodyInertia(0, KDL::Vector::Zero(), written);
  return KDL::RigidBodyInertia(inertial.mass, inertial.origin.p, rotated.getRotationalInertia());
}

Eigen::Matrix4d pseudoInertia(double mass, const Eigen::Vector3d& com, const Eigen::Matrix3d& inertia_com) {
  // Inertia about the frame origin (parallel axis), then Σ = ½·tr(I)·1 − I.
  const Eigen::Matrix3d i_origin =
      inertia_com + mass * (com.squaredNorm() * Eigen::Matrix3d::Identity() - com * com.transpose());
  Eigen::Matrix4d j = Eigen::Matrix4d::Zero();
  j.topLeftCorner<3, 3>() = 0.5 * i_origin.trace() * Eigen::Matrix3d::Identity() - i_origin;
  j.topRightCorner<3, 1>() = mass * com;
  j.bottomLeftCorner<1, 3>() = mass * com.transpose();
  j(3, 3) = mass;
  return j;
}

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
  return checkInertia(inertial.mass,
                      Eigen::Vector3d(inertial.origin.p.x(), inertial.origin.p.y(), inertial.origin.p.z()),
                      inertiaInLinkAxes(inertial), rel_tol);
}

}  // namespace kuka_kdl
