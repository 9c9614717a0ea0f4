// KUKA X, Y, Z, A, B, C: R = Rz(A)·Ry(B)·Rx(C), ranges, gimbal lock, round trips.
#include <kuka_kdl/core/constants.hpp>
#include <kuka_kdl/conventions/kuka_pose.hpp>
#include <kuka_kdl/model/robot_model.hpp>

#include "support/test_support.hpp"

#include <gtest/gtest.h>
#include <kdl/chainfksolverpos_recursive.hpp>

#include <cmath>
#include <limits>
#include <random>

namespace kuka_kdl::conventions {
namespace {

using core::kDeg;

TEST(KukaPose, DefinitionRzRyRx) {
  const conventions::KukaXyzAbc p{100, -200, 300, 30, -20, 10};
  const KDL::Frame f = conventions::fromKukaXyzAbc(p);
  const KDL::Rotation expected =
      KDL::Rotation::RotZ(30 * kDeg) * KDL::Rotation::RotY(-20 * kDeg) * KDL::Rotation::RotX(10 * kDeg);
  EXPECT_LT(test::rotationError(f, KDL::Frame(expected)), 1e-15);
  EXPECT_NEAR(f.p.x(), 0.1, 1e-15);
  const conventions::KukaXyzAbc back = conventions::toKukaXyzAbc(f);
  EXPECT_NEAR(back.a, 30, 1e-12);
  EXPECT_NEAR(back.b, -20, 1e-12);
  EXPECT_NEAR(back.c, 10, 1e-12);
  EXPECT_NEAR(back.z, 300, 1e-12);
}

TEST(KukaPose, RandomRoundTripsStayInRange) {
  SCOPED_TRACE(test::seedTrace());
  std::mt19937_64 rng(test::testSeed());
  std::uniform_real_distribution<double> ang(-core::kPi, core::kPi), pos(-2, 2);
  for (int i = 0; i < test::testSamples(10000); ++i) {
    const KDL::Frame f(KDL::Rotation::RPY(ang(rng), ang(rng) / 2, ang(rng)), KDL::Vector(pos(rng), pos(rng), pos(rng)));
    const conventions::KukaXyzAbc k = conventions::toKukaXyzAbc(f);
    EXPECT_GT(k.a, -180);
    EXPECT_LE(k.a, 180);
    EXPECT_GE(k.b, -90);
    EXPECT_LE(k.b, 90);
    EXPECT_GT(k.c, -180);
    EXPECT_LE(k.c, 180);
    const KDL::Frame g = conventions::fromKukaXyzAbc(k);
    ASSERT_LT(test::rotationError(f, g), 1e-12);
    ASSERT_LT(test::translationError(f, g), 1e-12);
  }
}

TEST(KukaPose, GimbalLockKeepsTheRotation) {
  for (const double b : {90.0, -90.0})
    for (const double a : {-170.0, -40.0, 0.0, 65.0, 180.0}) {
      const KDL::Frame f = conventions::fromKukaXyzAbc({0, 0, 0, a, b, 25});
      const conventions::KukaXyzAbc k = conventions::toKukaXyzAbc(f);
      EXPECT_EQ(k.a, 0);
      EXPECT_NEAR(k.b, b, 1e-6);
      EXPECT_LT(test::rotationError(f, conventions::fromKukaXyzAbc(k)), 1e-7) << a << " " << b;
    }
}

// A NaN or infinite entry anywhere in the rotation has no A, B, C: all three NaN (hypot and atan2 alone
// give finite angles for most such entries, e.g. A = B = 0 for an infinite r(0,0)); the position passes.
TEST(KukaPose, NonFiniteRotationGivesNanAngles) {
  const double bad[] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                        -std::numeric_limits<double>::infinity()};
  for (const double v : bad)
    for (int entry = 0; entry < 9; ++entry) {
      KDL::Frame f(KDL::Rotation::RPY(0.1, 0.2, 0.3), KDL::Vector(0.5, -0.25, 1));
      f.M.data[entry] = v;
      const conventions::KukaXyzAbc k = conventions::toKukaXyzAbc(f);
      EXPECT_TRUE(std::isnan(k.a) && std::isnan(k.b) && std::isnan(k.c)) << "entry " << entry << " = " << v;
      EXPECT_EQ(k.x, 500);
      EXPECT_EQ(k.y, -250);
      EXPECT_EQ(k.z, 1000);
    }
}

TEST(KukaPose, HomeAndWristDownOnTheFlange) {
  // docs/kuka_data.md §3: with the flange frame (x out of the flange), HOME gives A, B, C = 0, 0, 0 and
  // A5 = +90 gives B = 90.
  const RobotModel m = RobotModel::fromFile(test::urdfPath("kr16ks.urdf"));
  const KinematicChain kc = m.chain("base_link", "flange");
  KDL::ChainFkSolverPos_recursive fk(kc.chain);
  KDL::JntArray q(6);
  q(1) = -90 * kDeg;
  q(2) = 90 * kDeg;
  KDL::Frame f;
  fk.JntToCart(q, f);
  conventions::KukaXyzAbc k = conventions::toKukaXyzAbc(f);
  EXPECT_NEAR(k.x, 1088, 1e-9);
  EXPECT_NEAR(k.z, 1320, 1e-9);
  EXPECT_NEAR(k.a, 0, 1e-9);
  EXPECT_NEAR(k.b, 0, 1e-9);
  EXPECT_NEAR(k.c, 0, 1e-9);
  q(4) = 90 * kDeg;
  fk.JntToCart(q, f);
  k = conventions::toKukaXyzAbc(f);
  EXPECT_NEAR(k.b, 90, 1e-6);
  EXPECT_NEAR(k.x, 930, 1e-9);
  EXPECT_NEAR(k.z, 1162, 1e-9);
}

}  // namespace
}  // namespace kuka_kdl::conventions
