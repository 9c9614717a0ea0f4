// KDL forward kinematics of the URDF chains against a standard Denavit-Hartenberg product (the
// welding paper's Eq. 1) with a correctly derived D-H table: no code shared with KDL or the loader.
#include <kuka_kdl/core/constants.hpp>
#include <kuka_kdl/core/conversions.hpp>
#include <kuka_kdl/kinematics/dh.hpp>
#include <kuka_kdl/model/robot_model.hpp>

#include "support/test_support.hpp"

#include <gtest/gtest.h>
#include <kdl/chainfksolverpos_recursive.hpp>

#include <random>

namespace kuka_kdl {
namespace {

using core::kDeg;

std::vector<kinematics::DhRow> dhTable(double c4) {
  std::vector<kinematics::DhRow> rows;
  for (const auto& r : test::readTable(test::dataPath("dh_kr16_arm.csv"))) {
    kinematics::DhRow row;
    row.d = r[1] == "c4" ? c4 : std::stod(r[1]);
    row.a = std::stod(r[2]);
    row.alpha = std::stod(r[3]) * kDeg;
    row.offset = std::stod(r[4]) * kDeg;
    row.sign = std::stod(r[5]);
    rows.push_back(row);
  }
  return rows;
}

struct Case {
  std::string model;
  double c4;
};
void PrintTo(const Case& c, std::ostream* os) {
  *os << c.model;
}

class DhVsKdl : public ::testing::TestWithParam<Case> {};

TEST_P(DhVsKdl, FlangePoseAgreesOnRandomConfigurations) {
  SCOPED_TRACE(test::seedTrace());
  const RobotModel m = RobotModel::fromFile(test::urdfPath(GetParam().model + ".urdf"));
  const KinematicChain kc = m.chain("base_link", "flange");
  KDL::ChainFkSolverPos_recursive fk(kc.chain);
  const std::vector<kinematics::DhRow> dh = dhTable(GetParam().c4);
  ASSERT_EQ(dh.size(), 6u);
  const Eigen::Isometry3d tool(Eigen::AngleAxisd(-core::kPi / 2, Eigen::Vector3d::UnitY()));
  std::mt19937_64 rng(test::testSeed());
  const int n = test::testSamples(10000);
  double worst_p = 0, worst_r = 0;
  for (int s = 0; s < n; ++s) {
    KDL::JntArray q(6);
    double qv[6];
    for (unsigned i = 0; i < 6; ++i) {
      std::uniform_real_distribution<double> d(kc.joints[i].limits.lower, kc.joints[i].limits.upper);
      q(i) = qv[i] = d(rng);
    }
    KDL::Frame f;
    ASSERT_GE(fk.JntToCart(q, f), 0);
    const KDL::Frame g = core::toKdl(kinematics::dhForward(dh.data(), qv, 6, Eigen::Isometry3d::Identity(), tool));
    worst_p = std::max(worst_p, test::translationError(f, g));
    worst_r = std::max(worst_r, test::rotationError(f, g));
  }
  EXPECT_LT(worst_p, 1e-12);
  EXPECT_LT(worst_r, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Models, DhVsKdl, ::testing::Values(Case{"kr16ks", 0.158}, Case{"kr6", 0.115}),
                         [](const auto& info) { return info.param.model; });

TEST(Dh, Eq1Matrix) {
  // A = Rz(θ)·Tz(d)·Tx(a)·Rx(α) written out (the welding paper's Eq. 1) at one point.
  const double t = 0.3, d = 0.2, a = 0.5, al = -0.7;
  const Eigen::Matrix4d m = kinematics::dhTransform(t, d, a, al).matrix();
  EXPECT_NEAR(m(0, 1), -std::sin(t) * std::cos(al), 1e-15);
  EXPECT_NEAR(m(1, 2), -std::cos(t) * std::sin(al), 1e-15);
  EXPECT_NEAR(m(0, 3), a * std::cos(t), 1e-15);
  EXPECT_NEAR(m(2, 3), d, 1e-15);
  EXPECT_NEAR(m(2, 1), std::sin(al), 1e-15);
}

}  // namespace
}  // namespace kuka_kdl
