// dynamics::masslessWarning: silent on the shipped models, a kinematics-only warning on third-party URDFs
// without <inertial> (whose RNE torques are then zeros), a count and the names when some moving links lose
// their mass, and the validator codes it names are the ones `kuka-kdl validate` reports for the same model.
#include <kuka_kdl/dynamics/massless.hpp>
#include <kuka_kdl/model/robot_model.hpp>
#include <kuka_kdl/validation/validate.hpp>

#include "support/test_support.hpp"

#include <gtest/gtest.h>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>

#include <fstream>
#include <regex>
#include <sstream>
#include <string>

namespace kuka_kdl {
namespace {

std::string readText(const std::string& path) {
  std::ifstream f(path);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

// kr6.urdf with the <inertial> of the links named removed.
std::string withoutInertials(const std::vector<std::string>& links) {
  std::string urdf = readText(test::urdfPath("kr6.urdf"));
  for (const std::string& link : links) {
    const std::size_t at = urdf.find("<link name=\"" + link + "\">");
    const std::size_t begin = urdf.find("<inertial>", at);
    const std::size_t end = urdf.find("</inertial>", begin);
    EXPECT_TRUE(at != std::string::npos && begin != std::string::npos && end != std::string::npos) << link;
    urdf.erase(begin, end + std::string("</inertial>").size() - begin);
  }
  return urdf;
}

TEST(MasslessWarning, SilentOnTheShippedModels) {
  for (const char* m : {"kr16ks", "kr6"}) {
    const RobotModel model = RobotModel::fromFile(test::urdfPath(std::string(m) + ".urdf"));
    EXPECT_EQ(dynamics::masslessWarning(model.chain("base_link", "flange")), "") << m;
    EXPECT_EQ(dynamics::masslessWarning(model.chain("base_link", "tool0")), "") << m;  // massless leaves: frames
  }
}

TEST(MasslessWarning, AThirdPartyUrdfWithoutInertialsIsKinematicsOnlyAndItsTorquesAreZeros) {
  const std::string path = test::dataPath("third_party/kuka_kr6r900_2.urdf");
  const RobotModel model = RobotModel::fromFile(path);
  const KinematicChain kc = model.chain("base_link", "flange");
  const std::string w = dynamics::masslessWarning(kc);
  EXPECT_NE(w.find("no link that a joint moves has mass"), std::string::npos) << w;
  EXPECT_NE(w.find("base_link -> flange (6 links: link_1, link_2, link_3, link_4, link_5, link_6)"), std::string::npos)
      << w;
  EXPECT_NE(w.find("zeros"), std::string::npos) << w;
  EXPECT_NE(w.find("inertia.kinematics_only"), std::string::npos) << w;
  EXPECT_EQ(w.find('\n'), std::string::npos) << w;
  // What the warning says: KDL's RNE gives zeros there, even with gravity and motion.
  KDL::ChainIdSolver_RNE rne(kc.chain, KDL::Vector(0, 0, -9.81));
  KDL::JntArray q(6), qd(6), qdd(6), tau(6);
  for (unsigned i = 0; i < 6; ++i) q(i) = qd(i) = qdd(i) = 0.3 + 0.1 * i;
  ASSERT_GE(rne.CartToJnt(q, qd, qdd, KDL::Wrenches(kc.chain.getNrOfSegments(), KDL::Wrench::Zero()), tau), 0);
  EXPECT_EQ(tau.data.norm(), 0.0);
  // And the validator code it names is the one the validator reports.
  const validation::Report report = validation::validateFile(path);
  EXPECT_TRUE(report.has("inertia.kinematics_only"));
  EXPECT_FALSE(report.has("inertia.massless_moving_link"));
}

TEST(MasslessWarning, SomeMasslessLinksAreCountedAndNamedWithTheValidatorsCode) {
  const std::string urdf = withoutInertials({"link_3", "link_5"});
  const RobotModel model = RobotModel::fromString(urdf, "kr6_partial.urdf");
  const std::string w = dynamics::masslessWarning(model.chain("base_link", "flange"));
  EXPECT_NE(w.find("2 of 6 links that a joint moves in the chain base_link -> flange have no mass (link_3, link_5)"),
            std::string::npos)
      << w;
  EXPECT_NE(w.find("inertia.massless_moving_link"), std::string::npos) << w;
  const validation::Report report = validation::validateString(urdf, "kr6_partial.urdf");
  EXPECT_TRUE(report.has("inertia.massless_moving_link"));
  EXPECT_FALSE(report.has("inertia.kinematics_only"));
}

TEST(MasslessWarning, ALongChainNamesItsFirstEightLinks) {
  // A 10-joint chain of massless links, built by hand.
  model::KinematicChain kc;
  kc.base = "b";
  kc.tip = "t";
  for (int i = 0; i < 10; ++i)
    kc.chain.addSegment(
        KDL::Segment("l" + std::to_string(i), KDL::Joint(KDL::Joint::RotZ), KDL::Frame(KDL::Vector(0, 0, 0.1))));
  const std::string w = dynamics::masslessWarning(kc);
  EXPECT_NE(w.find("(10 links: l0, l1, l2, l3, l4, l5, l6, l7 and 2 more)"), std::string::npos) << w;
  // One massive link among them: the other nine are named, eight of them.
  kc.chain.addSegment(
      KDL::Segment("heavy", KDL::Joint(KDL::Joint::RotZ), KDL::Frame::Identity(), KDL::RigidBodyInertia(2.0)));
  const std::string partial = dynamics::masslessWarning(kc);
  EXPECT_NE(partial.find("10 of 11 links"), std::string::npos) << partial;
  EXPECT_NE(partial.find("l7 and 2 more)"), std::string::npos) << partial;
}

}  // namespace
}  // namespace kuka_kdl
