// The welding paper's Table I (Dahari & Tan, KR-16KS) is not the D-H table of the KR 16 arm: its
// closed-form position (Eq. 6) does not depend on θ3 and has no forearm length, so it cannot reach
// the arm's published poses. kuka_kdl's own table (tests/data/dh_kr16_arm.csv) replaces it.
#include <kuka_kdl/core/constants.hpp>
#include <kuka_kdl/kinematics/dh.hpp>
#include <kuka_kdl/model/robot_model.hpp>

#include "support/test_support.hpp"

#include <gtest/gtest.h>
#include <kdl/chainfksolverpos_recursive.hpp>

namespace kuka_kdl {
namespace {

using core::kDeg;

// Table I: θ, d, a, α = (θ1, 0, a1, 90), (θ2, 0, a2, 0), (θ3, d3, 0, 90), (θ4, 0, 0, −90),
// (θ5, 0, 0, 90), (θ6, 0, 0, 0); the lengths are free parameters the paper never gives.
Eigen::Vector3d tableIPosition(const double q[6], double a1, double a2, double d3) {
  const kinematics::DhRow rows[6] = {{0, a1, 90 * kDeg, 0, 1}, {0, a2, 0, 0, 1},        {d3, 0, 90 * kDeg, 0, 1},
                                     {0, 0, -90 * kDeg, 0, 1}, {0, 0, 90 * kDeg, 0, 1}, {0, 0, 0, 0, 1}};
  return kinematics::dhForward(rows, q, 6, Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity()).translation();
}

TEST(PaperTableI, PositionDoesNotDependOnTheta3) {
  const double a1 = 0.26, a2 = 0.68, d3 = 0.67;
  double q[6] = {0.3, -0.4, 0.0, 0.2, 0.5, 0.1};
  const Eigen::Vector3d p0 = tableIPosition(q, a1, a2, d3);
  q[2] = 1.2;
  EXPECT_LT((tableIPosition(q, a1, a2, d3) - p0).norm(), 1e-12);  // the real arm's wrist moves with A3
  // Eq. 6 as printed gives the same: p = (C1(C2 a2 + a1) + S1 d3, S1(C2 a2 + a1) − C1 d3, S2 a2).
  const Eigen::Vector3d eq6(std::cos(q[0]) * (std::cos(q[1]) * a2 + a1) + std::sin(q[0]) * d3,
                            std::sin(q[0]) * (std::cos(q[1]) * a2 + a1) - std::cos(q[0]) * d3, std::sin(q[1]) * a2);
  EXPECT_LT((eq6 - p0).norm(), 1e-12);
}

TEST(PaperTableI, CannotReachThePublishedHomeAndZeroPoses) {
  // The KR 16 wrist centre moves by 0.68·√2 ≈ 0.96 m between the zero pose and HOME (A3 0 -> 90),
  // with A1 fixed; Table I has no A3 dependence at all, for any lengths.
  const RobotModel m = RobotModel::fromFile(test::urdfPath("kr16ks.urdf"));
  const KinematicChain kc = m.chain("base_link", "link_4");
  KDL::ChainFkSolverPos_recursive fk(kc.chain);
  ASSERT_EQ(kc.dof(), 4u);
  KDL::JntArray a(4), b(4);
  b(2) = 90 * kDeg;
  KDL::Frame fa, fb;
  ASSERT_GE(fk.JntToCart(a, fa), 0);
  ASSERT_GE(fk.JntToCart(b, fb), 0);
  EXPECT_GT(core::norm(fa.p - fb.p), 0.9);
  const double qa[6] = {0, 0, 0, 0, 0, 0}, qb[6] = {0, 0, 90 * kDeg, 0, 0, 0};
  EXPECT_LT((tableIPosition(qa, 0.26, 0.68, 0.67) - tableIPosition(qb, 0.26, 0.68, 0.67)).norm(), 1e-12);
}

}  // namespace
}  // namespace kuka_kdl
