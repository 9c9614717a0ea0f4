// The allocation-free revolute RNE against KDL's ChainIdSolver_RNE: both shipped models, with and without a
// payload, random states inside the limits and beyond them (fast motions), gravity along any direction;
// and the chains it refuses.
#include <kuka_kdl/core/constants.hpp>
#include <kuka_kdl/dynamics/payload.hpp>
#include <kuka_kdl/dynamics/revolute_rne.hpp>
#include <kuka_kdl/model/robot_model.hpp>

#include "support/test_support.hpp"

#include <gtest/gtest.h>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>

namespace kuka_kdl {
namespace {

struct RneCase {
  std::string model;
  double payload;  // kg
};
void PrintTo(const RneCase& c, std::ostream* os) {
  *os << c.model << "_payload_" << c.payload;
}

class RevoluteRneVsKdl : public ::testing::TestWithParam<RneCase> {
 protected:
  void SetUp() override {
    kc_ = RobotModel::fromFile(test::urdfPath(GetParam().model + ".urdf")).chain("base_link", "flange");
    const double kg = GetParam().payload;
    chain_ = dynamics::withPayload(
        kc_.chain, KDL::RigidBodyInertia(kg, KDL::Vector(0.03, -0.02, 0.12),
                                         KDL::RotationalInertia(0.02 * kg, 0.03 * kg, 0.025 * kg, 0.001 * kg, 0, 0)));
  }
  // The largest |fast − KDL| over the joints relative to the largest |τ| of KDL's (at least 1 N·m).
  double relativeDifference(const KDL::Vector& gravity, std::mt19937_64& rng, double speed_factor) {
    KDL::ChainIdSolver_RNE kdl(chain_, gravity);
    const dynamics::RevoluteRne fast(chain_, gravity);
    EXPECT_TRUE(fast.ok());
    EXPECT_EQ(fast.joints(), 6u);
    const KDL::Wrenches none(chain_.getNrOfSegments(), KDL::Wrench::Zero());
    KDL::JntArray q(6), qd(6), qdd(6), tau(6);
    double worst = 0;
    for (int n = 0; n < 2000; ++n) {
      for (unsigned i = 0; i < 6; ++i) {
        const model::JointLimits& l = kc_.joints[i].limits;
        q(i) = std::uniform_real_distribution<double>(l.lower - 0.5, l.upper + 0.5)(rng);
        qd(i) = speed_factor * std::uniform_real_distribution<double>(-l.velocity, l.velocity)(rng);
        qdd(i) = speed_factor * std::uniform_real_distribution<double>(-20, 20)(rng);
      }
      EXPECT_GE(kdl.CartToJnt(q, qd, qdd, none, tau), 0);
      double t[6];
      fast.torques(q.data.data(), qd.data.data(), qdd.data.data(), t);
      double scale = 1, diff = 0;
      for (unsigned i = 0; i < 6; ++i) {
        scale = std::max(scale, std::abs(tau(i)));
        diff = std::max(diff, std::abs(t[i] - tau(i)));
      }
      worst = std::max(worst, diff / scale);
    }
    return worst;
  }
  KinematicChain kc_;
  KDL::Chain chain_;
};

TEST_P(RevoluteRneVsKdl, AgreesWithKdlOnRandomStates) {
  const std::uint64_t seed = test::testSeed();
  SCOPED_TRACE("seed " + std::to_string(seed));
  std::mt19937_64 rng(seed);
  EXPECT_LT(relativeDifference(core::uprightGravity(), rng, 1), 1e-11);
  EXPECT_LT(relativeDifference(core::uprightGravity(), rng, 0), 1e-11);       // at rest: gravity alone
  EXPECT_LT(relativeDifference(core::uprightGravity(), rng, 5), 1e-11);       // five times the speed limits
  EXPECT_LT(relativeDifference(KDL::Vector(3.1, -4.2, 7.7), rng, 1), 1e-11);  // a tilted base
  EXPECT_LT(relativeDifference(KDL::Vector::Zero(), rng, 1), 1e-11);          // motion alone
}

INSTANTIATE_TEST_SUITE_P(BothModels, RevoluteRneVsKdl,
                         ::testing::Values(RneCase{"kr16ks", 0}, RneCase{"kr16ks", 12.5}, RneCase{"kr6", 0},
                                           RneCase{"kr6", 6}),
                         [](const ::testing::TestParamInfo<RneCase>& i) {
                           return i.param.model + "_payload_" + std::to_string(static_cast<int>(i.param.payload));
                         });

TEST(RevoluteRne, RotorInertiaAndFixedSegmentsBetweenJointsAsKdl) {
  // A hand-built chain: a fixed segment first, RotZ and RotY joints (no origin), a rotor inertia, a fixed
  // segment with mass between the joints and one at the tip.
  KDL::Chain c;
  const KDL::RotationalInertia ri(0.1, 0.2, 0.3, 0.01, 0.02, 0.03);
  c.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None),
                            KDL::Frame(KDL::Rotation::RPY(0.1, 0.2, 0.3), KDL::Vector(0.1, 0, 0.4)),
                            KDL::RigidBodyInertia(5, KDL::Vector(0, 0, 0.1), ri)));
  c.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ, 1, 0, 0.7), KDL::Frame(KDL::Vector(0.3, 0.1, 0)),
                            KDL::RigidBodyInertia(8, KDL::Vector(0.1, 0.02, 0), ri)));
  c.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), KDL::Frame(KDL::Rotation::RotX(0.4), KDL::Vector(0, 0, 0.2)),
                            KDL::RigidBodyInertia(2, KDL::Vector(0.05, 0, 0), ri)));
  c.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotY, 1, 0, 0.2), KDL::Frame(KDL::Vector(0.5, 0, 0)),
                            KDL::RigidBodyInertia(4, KDL::Vector(0.2, 0, 0.01), ri)));
  c.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), KDL::Frame(KDL::Vector(0.1, 0, 0)),
                            KDL::RigidBodyInertia(1.5, KDL::Vector(0, 0.03, 0), ri)));
  const KDL::Vector g = core::uprightGravity();
  KDL::ChainIdSolver_RNE kdl(c, g);
  const dynamics::RevoluteRne fast(c, g);
  ASSERT_TRUE(fast.ok());
  ASSERT_EQ(fast.joints(), 2u);
  KDL::JntArray q(2), qd(2), qdd(2), tau(2);
  q(0) = 0.8, q(1) = -1.3, qd(0) = 1.1, qd(1) = -0.6, qdd(0) = 2.5, qdd(1) = -4;
  ASSERT_GE(kdl.CartToJnt(q, qd, qdd, KDL::Wrenches(c.getNrOfSegments(), KDL::Wrench::Zero()), tau), 0);
  double t[2];
  fast.torques(q.data.data(), qd.data.data(), qdd.data.data(), t);
  for (unsigned i = 0; i < 2; ++i) EXPECT_NEAR(t[i], tau(i), 1e-11 * std::max(1.0, std::abs(tau(i)))) << i;
}

TEST(RevoluteRne, RefusesPrismaticJointsAndScaledJoints) {
  KDL::Chain prismatic;
  prismatic.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::TransZ), KDL::Frame(KDL::Vector(0, 0, 0.1))));
  EXPECT_FALSE(dynamics::RevoluteRne(prismatic, core::uprightGravity()).ok());
  KDL::Chain scaled;
  scaled.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ, 2.0), KDL::Frame(KDL::Vector(0, 0, 0.1))));
  EXPECT_FALSE(dynamics::RevoluteRne(scaled, core::uprightGravity()).ok());
  KDL::Chain offset;
  offset.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ, 1.0, 0.3), KDL::Frame(KDL::Vector(0, 0, 0.1))));
  EXPECT_FALSE(dynamics::RevoluteRne(offset, core::uprightGravity()).ok());
  EXPECT_TRUE(dynamics::RevoluteRne(KDL::Chain(), core::uprightGravity()).ok());  // nothing to move: no torques
}

// dynamics::checkPayload and withPayload: a physical payload (a point mass, a solid box, a thin rod at the
// triangle's edge) is accepted anywhere on the tip; a negative-definite or indefinite inertia, one that
// violates I1 + I2 >= I3, a negative or NaN mass is refused with a message, and withPayload throws for it.
TEST(Payload, NonPhysicalInertiaIsRefused) {
  const KDL::Vector cog(0.02, -0.05, 0.1);
  const KDL::RigidBodyInertia physical[] = {
      KDL::RigidBodyInertia(16, cog),
      KDL::RigidBodyInertia(2, cog, KDL::RotationalInertia(0.01, 0.02, 0.025)),
      KDL::RigidBodyInertia(1, cog, KDL::RotationalInertia(0.5, 0.5, 1.0)),  // a flat disc: I1 + I2 = I3
      KDL::RigidBodyInertia(0, KDL::Vector::Zero()),
  };
  for (const auto& p : physical) {
    EXPECT_TRUE(dynamics::checkPayload(p)) << dynamics::checkPayload(p).message;
    EXPECT_NO_THROW(dynamics::withPayload(KDL::Chain(), p));
  }
  const double nan = std::nan("");
  const std::pair<KDL::RigidBodyInertia, std::string> refused[] = {
      {KDL::RigidBodyInertia(1, cog, KDL::RotationalInertia(-1, -1, -1)), "not symmetric positive semi-definite"},
      {KDL::RigidBodyInertia(1, cog, KDL::RotationalInertia(0.1, 0.1, 0.1, 0.2, 0, 0)), "positive semi-definite"},
      {KDL::RigidBodyInertia(1, cog, KDL::RotationalInertia(1, 1, 3)), "triangle inequality"},
      {KDL::RigidBodyInertia(-1, cog), "mass must be >= 0"},
      {KDL::RigidBodyInertia(nan, cog), "must be finite"},
      {KDL::RigidBodyInertia(1, KDL::Vector(nan, 0, 0)), "must be finite"},
  };
  for (const auto& [p, message] : refused) {
    const core::Result r = dynamics::checkPayload(p);
    EXPECT_FALSE(r);
    EXPECT_EQ(r.where, "payload");
    EXPECT_NE(r.message.find(message), std::string::npos) << r.message;
    EXPECT_THROW(dynamics::withPayload(KDL::Chain(), p), std::invalid_argument);
  }
}

}  // namespace
}  // namespace kuka_kdl
