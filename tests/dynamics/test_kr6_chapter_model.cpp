// The KR 6 chapter's own 3-DOF model (Eq. 2 kinematics, link 2 from Tables 1–3, centroids r1…r3) as a
// KDL chain: its kinematics against kuka_kdl's KR 6, and its dynamics with the printed Table 3 and with
// the corrected pseudo-inertia.
#include <kuka_kdl/core/constants.hpp>
#include <kuka_kdl/core/conversions.hpp>
#include <kuka_kdl/dynamics/lagrange_euler.hpp>
#include <kuka_kdl/model/robot_model.hpp>

#include "support/test_support.hpp"

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>

#include <map>
#include <random>

namespace kuka_kdl {
namespace {

using core::kDeg;
using core::kPi;

std::map<std::string, std::vector<double>> data() {
  return test::readKeyedNumbers(test::dataPath("kr6_chapter_link2.txt"));
}

Eigen::Matrix4d table3() {
  const auto d = data();
  Eigen::Matrix4d j;
  for (int r = 0; r < 4; ++r)
    for (int k = 0; k < 4; ++k) j(r, k) = d.at("table3_row" + std::to_string(r + 1))[static_cast<std::size_t>(k)];
  return j;
}

// The corrected J2 in the same frame (chapter link-2 axes, origin at A2): test_kr6_link2.cpp derives it.
Eigen::Matrix4d correctedJ2() {
  Eigen::Matrix4d j;
  j << 0.476146, 0.146231, 0.00293766, 0,    //
      0.146231, 10.0629, 3.55509, 7.7534,    //
      0.00293766, 3.55509, 5.6373, 14.1926,  //
      0, 7.7534, 14.1926, 38.767;
  return j;
}

Eigen::Matrix4d pointMass(double m, const Eigen::Vector3d& r) {
  Eigen::Vector4d h;
  h << r, 1;
  return m * h * h.transpose();
}

Eigen::Matrix4d shifted(const Eigen::Matrix4d& j, const Eigen::Vector3d& new_origin) {
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  t.topRightCorner<3, 1>() = -new_origin;
  return t * j * t.transpose();
}

// Eq. 2: R(Z0,θ0)·T(Z0,L1)·T(X0,L2)·R(X0',π/2)·R(Z0',π/2) · R(Z1,θ1)·T(X1,L3)·R(Z1',−π/2) · R(Z2,θ2)·T(X2,L4).
// KDL segments end at the frame after each block; the chapter's inertias are moved into those frames.
KDL::Chain chapterChain(const Eigen::Matrix4d& j2_at_a2, double l4) {
  const auto d = data();
  const double l1 = d.at("lengths")[0], l2 = d.at("lengths")[1], l3 = d.at("lengths")[2];
  const double m1 = d.at("masses_assumed")[0], m3 = d.at("masses_assumed")[2];
  const Eigen::Vector3d r1(d.at("r1")[0], d.at("r1")[1], d.at("r1")[2]);  // z-up frame on A1 at the floor
  const Eigen::Vector3d r3(d.at("r3")[0], d.at("r3")[1], d.at("r3")[2]);  // at A3, y along the forearm
  const KDL::Frame f1 = KDL::Frame(KDL::Vector(0, 0, l1)) * KDL::Frame(KDL::Vector(l2, 0, 0)) *
                        KDL::Frame(KDL::Rotation::RotX(kPi / 2)) * KDL::Frame(KDL::Rotation::RotZ(kPi / 2));
  // Link 1 in its tip frame (at A2): r1 moved from the floor frame.
  const KDL::Vector r1_tip = f1.Inverse() * core::toKdl(r1);
  // Link 2: J2 is given in the link-2 axes at A2; the segment's tip frame is L3 further along its y.
  const Eigen::Matrix4d j2_tip = shifted(j2_at_a2, Eigen::Vector3d(0, l3, 0));
  // Link 3: r3 has y along the forearm; Eq. 2's frame after R(Z2,θ2) has x along it; the tip is L4 further.
  const Eigen::Matrix4d j3_tip =
      shifted(pointMass(m3, Eigen::Vector3d(r3.y(), -r3.x(), r3.z())), Eigen::Vector3d(l4, 0, 0));
  KDL::Chain c;
  c.addSegment(KDL::Segment("link1", KDL::Joint("theta0", KDL::Joint::RotZ), f1,
                            dynamics::fromPseudoInertia(pointMass(m1, core::toEigen(r1_tip)))));
  c.addSegment(KDL::Segment("link2", KDL::Joint("theta1", KDL::Joint::RotZ),
                            KDL::Frame(KDL::Vector(l3, 0, 0)) * KDL::Frame(KDL::Rotation::RotZ(-kPi / 2)),
                            dynamics::fromPseudoInertia(j2_tip)));
  c.addSegment(KDL::Segment("link3", KDL::Joint("theta2", KDL::Joint::RotZ), KDL::Frame(KDL::Vector(l4, 0, 0)),
                            dynamics::fromPseudoInertia(j3_tip)));
  return c;
}

TEST(Kr6ChapterModel, Eq2IsTheArmWithA2NeglectedAndItsAnglesMap) {
  // θ0 = −A1, θ1 = −(A2 + 90°), θ2 = 90° − A3; with L4 = √(c3² + a2²) and θ2 − atan2(a2, c3) it is exact.
  const KinematicChain kr6 = RobotModel::fromFile(test::urdfPath("kr6.urdf")).chain("base_link", "link_4");
  KDL::ChainFkSolverPos_recursive urdf_fk(kr6.chain);
  const double l4_exact = std::hypot(0.670, 0.035), delta = std::atan2(0.035, 0.670);
  const KDL::Chain approx = chapterChain(correctedJ2(), 0.670), exact = chapterChain(correctedJ2(), l4_exact);
  KDL::ChainFkSolverPos_recursive fa(approx), fe(exact);
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> d(-2, 2);
  for (int s = 0; s < 200; ++s) {
    KDL::JntArray a(4), t(3), te(3);
    for (unsigned i = 0; i < 3; ++i) a(i) = d(rng);
    t(0) = -a(0);
    t(1) = -(a(1) + kPi / 2);
    t(2) = kPi / 2 - a(2);
    te = t;
    te(2) -= delta;
    KDL::Frame fu, f1, f2;
    urdf_fk.JntToCart(a, fu);
    fa.JntToCart(t, f1);
    fe.JntToCart(te, f2);
    EXPECT_LT(core::norm(f2.p - fu.p), 1e-12);
    EXPECT_LT(core::norm(f1.p - fu.p), 0.0351);  // the neglected offset
  }
}

TEST(Kr6ChapterModel, PrintedTable3MakesTheMassMatrixIndefinite) {
  // With the printed J2 the model's kinetic energy ½·q̇ᵀ·D·q̇ is negative for some motions: D has a
  // negative eigenvalue at some configurations. With the corrected J2, D is positive definite everywhere.
  const dynamics::LagrangeEuler printed(chapterChain(table3(), 0.670), core::uprightGravity());
  const dynamics::LagrangeEuler corrected(chapterChain(correctedJ2(), 0.670), core::uprightGravity());
  std::mt19937_64 rng(19);
  std::uniform_real_distribution<double> d(-kPi, kPi);
  double min_printed = 1e300, min_corrected = 1e300;
  for (int s = 0; s < 2000; ++s) {
    KDL::JntArray q(3);
    for (unsigned i = 0; i < 3; ++i) q(i) = d(rng);
    Eigen::MatrixXd dp, dc;
    printed.massMatrix(q, dp);
    corrected.massMatrix(q, dc);
    min_printed = std::min(min_printed, Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(dp).eigenvalues().minCoeff());
    min_corrected =
        std::min(min_corrected, Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(dc).eigenvalues().minCoeff());
  }
  std::printf("smallest eigenvalue of D: printed Table 3 %.4g kg m^2, corrected %.4g kg m^2\n", min_printed,
              min_corrected);
  EXPECT_LT(min_printed, 0);
  EXPECT_GT(min_corrected, 0);
}

TEST(Kr6ChapterModel, LagrangeEulerAndRneAgreeOnTheChaptersChain) {
  // The trace formulation and RNE agree on any inertia, physical or not: the printed data's trouble is
  // the data, not the formulation.
  for (const Eigen::Matrix4d& j2 : {table3(), correctedJ2()}) {
    const KDL::Chain c = chapterChain(j2, 0.670);
    const dynamics::LagrangeEuler le(c, core::uprightGravity());
    KDL::ChainIdSolver_RNE rne(c, core::uprightGravity());
    KDL::JntArray q(3), qd(3), qdd(3), tau(3);
    q(1) = 0.4;
    q(2) = -0.7;
    qd(0) = 0.3;
    qd(1) = -0.5;
    qd(2) = 0.8;
    qdd(0) = 1;
    qdd(2) = -2;
    KDL::Wrenches none(3, KDL::Wrench::Zero());
    rne.CartToJnt(q, qd, qdd, none, tau);
    Eigen::VectorXd t;
    le.inverseDynamics(q, qd, qdd, t);
    EXPECT_LT((t - tau.data).cwiseAbs().maxCoeff(), 1e-10 * (1 + tau.data.cwiseAbs().maxCoeff()));
  }
}

TEST(Kr6ChapterModel, PseudoInertiaRoundTrip) {
  const Eigen::Matrix4d j = correctedJ2();
  EXPECT_LT((dynamics::pseudoInertia(dynamics::fromPseudoInertia(j)) - j).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((dynamics::pseudoInertia(dynamics::fromPseudoInertia(table3())) - table3()).cwiseAbs().maxCoeff(), 1e-12);
}

}  // namespace
}  // namespace kuka_kdl
