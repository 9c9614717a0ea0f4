// Physical-consistency tests of rigid-body inertias and the pseudo-inertia.
#include <kuka_kdl/core/conversions.hpp>
#include <kuka_kdl/model/inertia.hpp>

#include <gtest/gtest.h>
#include <kdl/rigidbodyinertia.hpp>
#include <Eigen/Eigenvalues>

namespace kuka_kdl::model {
namespace {

TEST(InertiaCheck, SolidBoxIsPhysical) {
  // Box 0.2 x 0.4 x 0.6 m, 12 kg: I = m/12 (b² + c²), ...
  const double m = 12;
  const Eigen::Matrix3d i = Eigen::Vector3d(0.16 + 0.36, 0.04 + 0.36, 0.04 + 0.16).asDiagonal();
  const model::InertiaCheck c = model::checkInertia(m, Eigen::Vector3d(0.1, 0.2, 0.3), i);
  EXPECT_TRUE(c.physical());
  EXPECT_NEAR(c.principal_moments(0), 0.2, 1e-15);
  EXPECT_GT(c.min_pseudo_eigenvalue, 0);
}

TEST(InertiaCheck, NegativeMassAndTriangleViolationsAreFound) {
  const Eigen::Matrix3d ok = Eigen::Vector3d(1, 1, 1).asDiagonal();
  EXPECT_FALSE(model::checkInertia(-1, Eigen::Vector3d::Zero(), ok).mass_positive);
  EXPECT_FALSE(model::checkInertia(-1, Eigen::Vector3d::Zero(), ok).pseudo_inertia_pd);
  // 1 + 1 < 3: positive definite, but no mass distribution has it.
  const model::InertiaCheck t = model::checkInertia(1, Eigen::Vector3d::Zero(), Eigen::Vector3d(1, 1, 3).asDiagonal());
  EXPECT_TRUE(t.positive_definite);
  EXPECT_FALSE(t.triangle);
  EXPECT_FALSE(t.pseudo_inertia_pd);
  EXPECT_FALSE(t.physical());
  Eigen::Matrix3d indefinite = ok;
  indefinite(0, 1) = indefinite(1, 0) = 2;
  EXPECT_FALSE(model::checkInertia(1, Eigen::Vector3d::Zero(), indefinite).positive_definite);
  Eigen::Matrix3d nan = ok;
  nan(2, 2) = std::nan("");
  EXPECT_FALSE(model::checkInertia(1, Eigen::Vector3d::Zero(), nan).finite);
}

TEST(PseudoInertia, EqualsSecondMomentsOfPointMasses) {
  // Independent of the formula: point masses m_k at r_k give J = Σ m_k [r;1][r;1]ᵀ.
  const std::vector<std::pair<double, Eigen::Vector3d>> points = {
      {1.0, {0.1, 0.2, -0.3}}, {2.0, {-0.2, 0.1, 0.4}}, {0.5, {0.3, -0.3, 0.1}}, {1.5, {0.0, 0.2, 0.2}}};
  Eigen::Matrix4d expected = Eigen::Matrix4d::Zero();
  double m = 0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  for (const auto& [mk, r] : points) {
    Eigen::Vector4d h;
    h << r, 1;
    expected += mk * h * h.transpose();
    m += mk;
    first += mk * r;
  }
  const Eigen::Vector3d com = first / m;
  Eigen::Matrix3d ic = Eigen::Matrix3d::Zero();
  for (const auto& [mk, r] : points) {
    const Eigen::Vector3d d = r - com;
    ic += mk * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  EXPECT_LT((pseudoInertia(m, com, ic) - expected).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(InertiaConversion, UrdfInertialToKdlRotatesTheTensor) {
  model::InertialInfo in;
  in.mass = 3;
  in.origin = KDL::Frame(KDL::Rotation::RPY(0.2, -0.5, 1.0), KDL::Vector(0.1, -0.2, 0.3));
  in.ixx = 0.3;
  in.iyy = 0.2;
  in.izz = 0.25;
  in.ixy = 0.01;
  in.ixz = -0.02;
  in.iyz = 0.015;
  const Eigen::Matrix3d link_axes = model::inertiaInLinkAxes(in);
  // The tensor's invariants survive the rotation.
  Eigen::Matrix3d written;
  written << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  EXPECT_NEAR(link_axes.trace(), written.trace(), 1e-15);
  EXPECT_NEAR(link_axes.determinant(), written.determinant(), 1e-15);
  const KDL::RigidBodyInertia rb = model::toRigidBodyInertia(in);
  const Eigen::Vector3d c(0.1, -0.2, 0.3);
  const Eigen::Matrix3d about_origin =
      link_axes + in.mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(rb.getRotationalInertia().data[3 * i + k], about_origin(i, k), 1e-15);
}

TEST(InertiaAlgebra, ParallelAxisRoundTripsAndMatchesKdl) {
  const double m = 2.5;
  const Eigen::Vector3d c(0.3, -0.1, 0.2);
  Eigen::Matrix3d ic;
  ic << 0.4, 0.01, -0.02, 0.01, 0.3, 0.03, -0.02, 0.03, 0.2;
  // Steiner term: m·(|c|²·1 − c·cᵀ), written out.
  Eigen::Matrix3d steiner;
  steiner << m * (c.y() * c.y() + c.z() * c.z()), -m * c.x() * c.y(), -m * c.x() * c.z(),  //
      -m * c.x() * c.y(), m * (c.x() * c.x() + c.z() * c.z()), -m * c.y() * c.z(),         //
      -m * c.x() * c.z(), -m * c.y() * c.z(), m * (c.x() * c.x() + c.y() * c.y());
  EXPECT_LT((parallelAxis(m, c) - steiner).cwiseAbs().maxCoeff(), 1e-15);
  const Eigen::Matrix3d io = inertiaAboutOrigin(m, c, ic);
  EXPECT_LT((inertiaAboutCom(m, c, io) - ic).cwiseAbs().maxCoeff(), 1e-15);
  // KDL keeps the rotational inertia about the frame origin: the same step.
  const KDL::RigidBodyInertia body(m, core::toKdl(c),
                                   KDL::RotationalInertia(ic(0, 0), ic(1, 1), ic(2, 2), ic(0, 1), ic(0, 2), ic(1, 2)));
  EXPECT_LT((toMatrix(body.getRotationalInertia()) - io).cwiseAbs().maxCoeff(), 1e-15);
  // Both pseudo-inertias agree, and fromPseudoInertia inverts them.
  EXPECT_LT((pseudoInertia(body) - pseudoInertia(m, c, ic)).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((pseudoInertia(fromPseudoInertia(pseudoInertia(body))) - pseudoInertia(body)).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(InertiaAlgebra, RotateTensorKeepsInvariantsAndMatchesKdl) {
  const KDL::Rotation r = KDL::Rotation::RPY(0.3, -0.7, 1.2);
  const Eigen::Matrix3d rm = core::toEigen(r);
  Eigen::Matrix3d i3;
  i3 << 0.4, 0.01, -0.02, 0.01, 0.3, 0.03, -0.02, 0.03, 0.2;
  const Eigen::Matrix3d rotated = rotateTensor(rm, i3);
  EXPECT_NEAR(rotated.trace(), i3.trace(), 1e-15);
  const KDL::RigidBodyInertia kdl =
      r * KDL::RigidBodyInertia(0, KDL::Vector::Zero(),
                                KDL::RotationalInertia(i3(0, 0), i3(1, 1), i3(2, 2), i3(0, 1), i3(0, 2), i3(1, 2)));
  EXPECT_LT((toMatrix(kdl.getRotationalInertia()) - rotated).cwiseAbs().maxCoeff(), 1e-15);
}

}  // namespace
}  // namespace kuka_kdl::model
