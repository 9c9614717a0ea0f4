// model::UnitCheck: joint values more than a turn outside the limits, targets beyond twice the reach.
#include <kuka_kdl/core/constants.hpp>
#include <kuka_kdl/model/robot_model.hpp>
#include <kuka_kdl/model/unit_check.hpp>

#include <gtest/gtest.h>
#include <kdl/chainfksolverpos_recursive.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <string>

namespace {

using kuka_kdl::core::kPi;
using kuka_kdl::core::kTwoPi;
using kuka_kdl::model::KinematicChain;
using kuka_kdl::model::RobotModel;
using kuka_kdl::model::UnitCheck;
using kuka_kdl::model::UnitHint;

KinematicChain chainOf(const std::string& name, const std::string& tip = "tool0") {
  return RobotModel::fromFile(std::string(KUKA_KDL_URDF_DIR) + "/" + name + ".urdf").chain("base_link", tip);
}

KDL::JntArray randomInLimits(const KinematicChain& kc, std::mt19937& rng) {
  const KDL::JntArray lo = kc.lowerLimits(), hi = kc.upperLimits();
  KDL::JntArray q(kc.dof());
  for (unsigned i = 0; i < kc.dof(); ++i) q(i) = std::uniform_real_distribution<double>(lo(i), hi(i))(rng);
  return q;
}

TEST(UnitCheck, HomeAndRandomStatesInsideTheLimitsGiveNoHint) {
  std::mt19937 rng(20261221);
  for (const char* name : {"kr16ks", "kr6"}) {
    const KinematicChain kc = chainOf(name);
    const UnitCheck check(kc);
    const double home[6] = {0, -kPi / 2, kPi / 2, 0, 0, 0};
    EXPECT_TRUE(check.joints(home).empty()) << name;
    EXPECT_TRUE(check.jointsPlausible(home));
    for (int k = 0; k < 1000; ++k) {
      const KDL::JntArray q = randomInLimits(kc, rng);
      EXPECT_TRUE(check.joints(q.data.data()).empty()) << name << " sample " << k;
      EXPECT_TRUE(check.jointsPlausible(q.data.data()));
    }
  }
}

TEST(UnitCheck, DegreesGivenAsRadiansAreFlaggedPerJoint) {
  const KinematicChain kc = chainOf("kr16ks");
  const UnitCheck check(kc);
  const double home_deg[6] = {0, -90, 90, 0, 45, 0};  // HOME in degrees, read as rad
  const std::vector<UnitHint> hints = check.joints(home_deg);
  EXPECT_FALSE(check.jointsPlausible(home_deg));
  const KDL::JntArray lo = kc.lowerLimits(), hi = kc.upperLimits();
  std::vector<std::size_t> expected;
  for (std::size_t i = 0; i < 6; ++i)
    if (home_deg[i] < lo(i) - kTwoPi || home_deg[i] > hi(i) + kTwoPi) expected.push_back(i);
  ASSERT_FALSE(expected.empty());
  ASSERT_EQ(hints.size(), expected.size());
  for (std::size_t k = 0; k < hints.size(); ++k) {
    const UnitHint& h = hints[k];
    EXPECT_EQ(h.kind, UnitHint::Kind::joint_beyond_limits);
    EXPECT_EQ(h.joint, expected[k]);
    EXPECT_EQ(h.name, kc.joints[h.joint].name);
    EXPECT_EQ(h.value, home_deg[h.joint]);
    EXPECT_EQ(h.bound, h.value < 0 ? lo(h.joint) : hi(h.joint));
    EXPECT_NE(h.message.find("joint '" + h.name + "'"), std::string::npos) << h.message;
    EXPECT_NE(h.message.find("degrees given as radians?"), std::string::npos) << h.message;
  }
}

// A value whose degrees no double holds (beyond about 3e306 rad) is named in rad only, never "inf deg".
TEST(UnitCheck, AValueBeyondAnyDegreeIsShownInRadOnly) {
  const UnitCheck check(chainOf("kr16ks"));
  const double q[6] = {1e308, 0, 0, 0, 0, -1e300};
  const std::vector<UnitHint> hints = check.joints(q);
  ASSERT_EQ(hints.size(), 2u);
  EXPECT_EQ(hints[0].message.find("inf"), std::string::npos) << hints[0].message;
  EXPECT_EQ(hints[0].message.find(" deg)"), std::string::npos) << hints[0].message;
  EXPECT_NE(hints[1].message.find("(-5.72958e+301 deg)"), std::string::npos) << hints[1].message;
}

TEST(UnitCheck, TheBoundIsOneTurnBeyondEachLimit) {
  const KinematicChain kc = chainOf("kr6");
  const UnitCheck check(kc);
  const KDL::JntArray lo = kc.lowerLimits(), hi = kc.upperLimits();
  for (unsigned i = 0; i < kc.dof(); ++i) {
    for (const double side : {-1.0, 1.0}) {
      const double limit = side < 0 ? lo(i) : hi(i);
      double q[6] = {0, -kPi / 2, kPi / 2, 0, 0, 0};
      q[i] = limit + side * (kTwoPi - 1e-6);  // outside the limits, but by less than a turn
      EXPECT_TRUE(check.joints(q).empty()) << "joint " << i << " side " << side;
      q[i] = limit + side * (kTwoPi + 1e-6);
      const auto hints = check.joints(q);
      ASSERT_EQ(hints.size(), 1u) << "joint " << i << " side " << side;
      EXPECT_EQ(hints[0].joint, i);
      EXPECT_EQ(hints[0].bound, limit);
    }
  }
}

TEST(UnitCheck, NotFiniteValuesAndJointsWithoutLimitsAreNeverFlagged) {
  const UnitCheck check(chainOf("kr16ks"));
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const double q[6] = {nan, inf, -inf, 0, 0, 0};
  EXPECT_TRUE(check.joints(q).empty());
  EXPECT_TRUE(check.jointsPlausible(q));
  // A continuous joint has no limits to be outside of.
  const std::string urdf = R"(<robot name="c"><link name="base_link"/><link name="l1"/>
    <joint name="j1" type="continuous"><parent link="base_link"/><child link="l1"/><origin xyz="0 0 0.5"/>
    <axis xyz="0 0 1"/></joint></robot>)";
  const KinematicChain kc = RobotModel::fromString(urdf).chain("base_link", "l1");
  const UnitCheck c(kc);
  const double big = 1e6;
  EXPECT_TRUE(c.joints(&big).empty());
  EXPECT_DOUBLE_EQ(c.reach(), 0.5);
}

TEST(UnitCheck, TheReachBoundsEveryTipPositionAndIsNotLoose) {
  std::mt19937 rng(7);
  for (const char* name : {"kr16ks", "kr6"}) {
    const KinematicChain kc = chainOf(name);
    const UnitCheck check(kc);
    KDL::ChainFkSolverPos_recursive fk(kc.chain);
    double farthest = 0;
    for (int k = 0; k < 20000; ++k) {
      KDL::JntArray q(kc.dof());
      for (unsigned i = 0; i < kc.dof(); ++i) q(i) = std::uniform_real_distribution<double>(-kPi, kPi)(rng);
      KDL::Frame f;
      ASSERT_GE(fk.JntToCart(q, f), 0);
      farthest = std::max(farthest, f.p.Norm());
    }
    EXPECT_LE(farthest, check.reach()) << name;
    EXPECT_GT(farthest, 0.6 * check.reach()) << name;  // the sum of the link lengths, not far above
  }
}

TEST(UnitCheck, TargetsBeyondTwiceTheReachAreFlagged) {
  const KinematicChain kc = chainOf("kr16ks");
  const UnitCheck check(kc);
  const KDL::Rotation r = KDL::Rotation::RPY(0.1, 0.2, 0.3);
  EXPECT_FALSE(check.target(KDL::Frame(r, KDL::Vector(1.088, 0, 1.32))));                  // a reachable target
  EXPECT_FALSE(check.target(KDL::Frame(r, KDL::Vector(2 * check.reach() - 1e-9, 0, 0))));  // far, no mistake
  const auto h = check.target(KDL::Frame(r, KDL::Vector(1088, 0, 1320)));                  // the same target in mm
  ASSERT_TRUE(h);
  EXPECT_EQ(h->kind, UnitHint::Kind::target_beyond_reach);
  EXPECT_DOUBLE_EQ(h->value, std::hypot(1088.0, 1320.0));
  EXPECT_DOUBLE_EQ(h->bound, 2 * check.reach());
  EXPECT_NE(h->message.find("millimetres given as metres?"), std::string::npos) << h->message;
  EXPECT_FALSE(check.targetPlausible(KDL::Vector(1088, 0, 1320)));
  EXPECT_TRUE(check.targetPlausible(KDL::Vector(std::numeric_limits<double>::quiet_NaN(), 0, 0)));
}

TEST(DefaultChain, IsTheChainOfTheDefaultEndsAndSaysWhichTipsABranchingTreeHas) {
  const RobotModel m = RobotModel::fromFile(std::string(KUKA_KDL_URDF_DIR) + "/kr16ks.urdf");
  EXPECT_EQ(m.defaultChain().tip, "tool0");
  EXPECT_EQ(m.defaultChain().base, "base_link");
  EXPECT_EQ(m.defaultChain("", "flange").tip, "flange");
  const std::string urdf = R"(<robot name="b"><link name="root"/><link name="l1"/><link name="camera"/>
    <link name="l2"/><joint name="j1" type="revolute"><parent link="root"/><child link="l1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
    <joint name="jc" type="fixed"><parent link="l1"/><child link="camera"/></joint>
    <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint></robot>)";
  const RobotModel b = RobotModel::fromString(urdf, "b.urdf");
  try {
    b.defaultChain();
    FAIL() << "no error";
  } catch (const kuka_kdl::model::ModelError& e) {
    EXPECT_EQ(e.code(), kuka_kdl::model::ModelError::Code::no_chain);
    EXPECT_EQ(
        std::string(e.what()),
        "b.urdf: link 'root': no 'tool0' and the tree branches below 'root': give the tip link (one of camera, l2)");
  }
  EXPECT_EQ(b.defaultChain("", "l2").base, "root");
}

}  // namespace
