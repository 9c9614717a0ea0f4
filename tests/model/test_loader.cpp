// The loader: both shipped models, joint data beside the chain, typed errors, no printing; the one
// structure checker (model/urdf_parse.hpp) and the one parse with each parser.
#include <kuka_kdl/core/constants.hpp>
#include <kuka_kdl/model/robot_model.hpp>
#include <kuka_kdl/model/urdf_parse.hpp>

#include "src/model/parse_count.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>

#include <sys/stat.h>
#include <unistd.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <random>
#include <regex>
#include <tuple>
#include <type_traits>

namespace kuka_kdl {
namespace {

using core::kDeg;

// A small valid model whose pieces the error tests replace one at a time.
std::string miniUrdf(const std::string& joint_type = "revolute", const std::string& axis = "0 0 1",
                     const std::string& limit = R"(<limit lower="-1" upper="1" velocity="1" effort="10"/>)",
                     const std::string& root_inertial = "") {
  return R"(<?xml version="1.0"?>
<robot name="mini">
  <link name="base_link">)" +
         root_inertial + R"(</link>
  <link name="arm"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <link name="tip"/>
  <joint name="j1" type=")" +
         joint_type + R"(">
    <parent link="base_link"/><child link="arm"/>
    <origin xyz="0 0 0.5" rpy="0 0 0"/><axis xyz=")" +
         axis + R"("/>)" + limit + R"(
  </joint>
  <joint name="j2" type="fixed"><parent link="arm"/><child link="tip"/><origin xyz="1 0 0"/></joint>
</robot>
)";
}

ModelError::Code loadError(const std::string& xml, std::string* message = nullptr) {
  try {
    RobotModel::fromString(xml, "test.urdf");
  } catch (const ModelError& e) {
    if (message) *message = e.what();
    return e.code();
  }
  ADD_FAILURE() << "expected a ModelError";
  return ModelError::Code::io;
}

class ShippedModel : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedModel, LoadsWithNamedJointsAndPublishedLimits) {
  const RobotModel m = RobotModel::fromFile(test::urdfPath(GetParam() + ".urdf"));
  EXPECT_EQ(m.name(), GetParam());
  EXPECT_EQ(m.rootLink(), "base_link");
  EXPECT_TRUE(m.warnings().empty()) << m.warnings().front();
  for (const char* link :
       {"base_link", "base", "link_1", "link_2", "link_3", "link_4", "link_5", "link_6", "flange", "tool0"})
    EXPECT_NE(m.findLink(link), nullptr) << link;

  const KinematicChain kc = m.chain("base_link", "tool0");
  ASSERT_EQ(kc.dof(), 6u);
  EXPECT_EQ(kc.jointNames(), (std::vector<std::string>{"a1", "a2", "a3", "a4", "a5", "a6"}));

  // Limits against docs/kuka_data.md §2 (tests/data/axis_limits.csv), to the printed 1 deg.
  int rows = 0;
  for (const auto& r : test::readTable(test::dataPath("axis_limits.csv"))) {
    if (r[0] != GetParam()) continue;
    ++rows;
    const int i = std::stoi(r[1].substr(1)) - 1;
    const model::JointLimits& l = kc.joints[static_cast<std::size_t>(i)].limits;
    EXPECT_TRUE(l.has_position_limits);
    EXPECT_NEAR(l.lower, std::stod(r[2]) * kDeg, 1e-9) << r[1];
    EXPECT_NEAR(l.upper, std::stod(r[3]) * kDeg, 1e-9) << r[1];
    EXPECT_NEAR(l.velocity, std::stod(r[4]) * kDeg, 1e-9) << r[1];
    EXPECT_GT(l.effort, 0) << r[1];
    EXPECT_EQ(kc.lowerLimits()(static_cast<unsigned>(i)), l.lower);
    EXPECT_EQ(kc.upperLimits()(static_cast<unsigned>(i)), l.upper);
  }
  EXPECT_EQ(rows, 6);
}

TEST_P(ShippedModel, ChainBetweenAnyTwoLinks) {
  const RobotModel m = RobotModel::fromFile(test::urdfPath(GetParam() + ".urdf"));
  EXPECT_EQ(m.chain("link_2", "link_5").dof(), 3u);
  EXPECT_EQ(m.chain("base_link", "flange").dof(), 6u);
  // Upwards: KDL reverses each axis and inverts each transform, so at the same joint values the chain
  // is the inverse of the downward one, and the limits are the URDF's.
  const KinematicChain up = m.chain("tool0", "base_link");
  ASSERT_EQ(up.dof(), 6u);
  EXPECT_EQ(up.joints[0].name, "a6");
  EXPECT_TRUE(up.reversed[0]);
  const KinematicChain down = m.chain("base_link", "tool0");
  EXPECT_FALSE(down.reversed[0]);
  EXPECT_DOUBLE_EQ(up.joints[4].limits.lower, down.joints[1].limits.lower);  // a2
  EXPECT_DOUBLE_EQ(up.joints[4].limits.upper, down.joints[1].limits.upper);
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> d(-2, 2);
  for (int s = 0; s < 100; ++s) {
    KDL::JntArray qd(6), qu(6);
    for (unsigned i = 0; i < 6; ++i) qu(5 - i) = qd(i) = d(rng);
    KDL::Frame fd, fu;
    KDL::ChainFkSolverPos_recursive(down.chain).JntToCart(qd, fd);
    KDL::ChainFkSolverPos_recursive(up.chain).JntToCart(qu, fu);
    EXPECT_LT(test::translationError(fu, fd.Inverse()), 1e-12);
    EXPECT_LT(test::rotationError(fu, fd.Inverse()), 1e-12);
  }
}

TEST_P(ShippedModel, EffortLimitsCoverGravityWithRatedPayload) {
  // The effort limits are an assumption (urdf/README.md: twice the larger of the peak static gravity
  // torque with rated payload and the torque to reach full speed in 0.5 s). Whatever they are, they
  // must hold the arm against gravity with its rated payload everywhere in the joint range.
  SCOPED_TRACE(test::seedTrace());
  double payload = 0;
  for (const auto& r : test::readTable(test::dataPath("published_masses.csv")))
    if (r[0] == GetParam()) payload = std::stod(r[2]);
  ASSERT_GT(payload, 0);
  const KinematicChain kc = RobotModel::fromFile(test::urdfPath(GetParam() + ".urdf")).chain("base_link", "flange");
  KDL::Chain c = kc.chain;
  c.addSegment(KDL::Segment("payload", KDL::Joint(KDL::Joint::None), KDL::Frame::Identity(),
                            KDL::RigidBodyInertia(payload, KDL::Vector(0.1, 0, 0))));
  KDL::ChainIdSolver_RNE rne(c, KDL::Vector(0, 0, -9.81));
  std::mt19937_64 rng(test::testSeed());
  KDL::JntArray q(6), zero(6), tau(6);
  KDL::Wrenches none(c.getNrOfSegments(), KDL::Wrench::Zero());
  for (int s = 0; s < test::testSamples(10000); ++s) {
    for (unsigned i = 0; i < 6; ++i)
      q(i) = std::uniform_real_distribution<double>(kc.joints[i].limits.lower, kc.joints[i].limits.upper)(rng);
    ASSERT_GE(rne.CartToJnt(q, zero, zero, none, tau), 0);
    for (unsigned i = 0; i < 6; ++i) ASSERT_LT(1.5 * std::abs(tau(i)), kc.joints[i].limits.effort) << kc.joints[i].name;
  }
}

TEST_P(ShippedModel, EffortLimitsFollowTheStatedRule) {
  // urdf/README.md: effort = 2·max(peak static gravity torque with rated payload, peak M_ii·v_max/0.5 s),
  // rounded up to 10 N·m. Recomputed here on seeded samples (the URDF values came from more samples, so
  // they may be one 10 N·m step higher).
  double payload = 0;
  for (const auto& r : test::readTable(test::dataPath("published_masses.csv")))
    if (r[0] == GetParam()) payload = std::stod(r[2]);
  const KinematicChain kc = RobotModel::fromFile(test::urdfPath(GetParam() + ".urdf")).chain("base_link", "flange");
  KDL::Chain c = kc.chain;
  c.addSegment(
      KDL::Segment("payload", KDL::Joint(KDL::Joint::None), KDL::Frame::Identity(),
                   KDL::RigidBodyInertia(payload, KDL::Vector(0.1, 0, 0), KDL::RotationalInertia(0.05, 0.05, 0.05))));
  KDL::ChainIdSolver_RNE rne(c, KDL::Vector(0, 0, -9.81));
  KDL::ChainDynParam dyn(c, KDL::Vector(0, 0, -9.81));
  std::mt19937_64 rng(1);
  double peak[6] = {0, 0, 0, 0, 0, 0};
  KDL::JntArray q(6), zero(6), tau(6);
  KDL::JntSpaceInertiaMatrix m(6);
  KDL::Wrenches none(c.getNrOfSegments(), KDL::Wrench::Zero());
  for (int s = 0; s < test::testSamples(20000); ++s) {
    for (unsigned i = 0; i < 6; ++i)
      q(i) = std::uniform_real_distribution<double>(kc.joints[i].limits.lower, kc.joints[i].limits.upper)(rng);
    rne.CartToJnt(q, zero, zero, none, tau);
    dyn.JntToMass(q, m);
    for (unsigned i = 0; i < 6; ++i)
      peak[i] = std::max({peak[i], std::abs(tau(i)), m(i, i) * kc.joints[i].limits.velocity / 0.5});
  }
  for (unsigned i = 0; i < 6; ++i) {
    const double rule = std::ceil(2 * peak[i] / 10) * 10;
    const double effort = kc.joints[i].limits.effort;
    EXPECT_TRUE(effort == rule || effort == rule + 10) << kc.joints[i].name << ": URDF " << effort << ", rule " << rule;
  }
}

INSTANTIATE_TEST_SUITE_P(Models, ShippedModel, ::testing::Values("kr16ks", "kr6"));

TEST(Loader, MissingFileIsAnIoErrorNamingTheFile) {
  try {
    RobotModel::fromFile("/nonexistent/dir/robot.urdf");
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_EQ(e.code(), ModelError::Code::io);
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/robot.urdf"), std::string::npos);
  }
}

// A name holding a NUL byte (possible from Python and the C++ API): refused, never opened up to the NUL
// (another file), and the message shows it as \0 (what() is a C string: a raw NUL would end it).
TEST(Loader, AFileNameHoldingANulByteIsRefusedAndShown) {
  const std::string kr6 = test::urdfPath("kr6.urdf");
  try {
    RobotModel::fromFile(kr6 + std::string("\0.bak", 5));
    FAIL() << "opened " << kr6;
  } catch (const ModelError& e) {
    EXPECT_EQ(e.code(), ModelError::Code::io);
    EXPECT_NE(std::string(e.what()).find(kr6 + "\\0.bak"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("its name holds a NUL byte"), std::string::npos) << e.what();
  }
}

TEST(Loader, MalformedXmlGivesTheLine) {
  std::string msg;
  EXPECT_EQ(loadError("<robot name=\"x\">\n<link name=\"a\">\n</robot>", &msg), ModelError::Code::xml);
  EXPECT_NE(msg.find("line"), std::string::npos) << msg;
  EXPECT_EQ(loadError(""), ModelError::Code::xml);
  EXPECT_EQ(loadError("<notarobot/>"), ModelError::Code::xml);
  const std::string binary(
      "\x7f"
      "ELF\x02\x01\x01\x00\x00\xff\xfe",
      11);
  EXPECT_EQ(loadError(binary), ModelError::Code::xml);
}

TEST(Loader, UnsupportedJointTypesAreRefusedNotMadeFixed) {
  std::string msg;
  EXPECT_EQ(loadError(miniUrdf("floating", "0 0 1", ""), &msg), ModelError::Code::unsupported_joint);
  EXPECT_NE(msg.find("joint 'j1'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("test.urdf"), std::string::npos) << msg;
  EXPECT_EQ(loadError(miniUrdf("planar", "0 0 1", "")), ModelError::Code::unsupported_joint);
}

TEST(Loader, ZeroAxisIsRefused) {
  std::string msg;
  EXPECT_EQ(loadError(miniUrdf("revolute", "0 0 0"), &msg), ModelError::Code::invalid_value);
  EXPECT_NE(msg.find("joint 'j1' <axis>"), std::string::npos) << msg;
}

TEST(Loader, NanAndInfAreRefused) {
  EXPECT_NE(loadError(miniUrdf("revolute", "0 nan 1")), ModelError::Code::io);
  EXPECT_NE(loadError(miniUrdf("revolute", "0 0 1", R"(<limit lower="-inf" upper="1" velocity="1" effort="1"/>)")),
            ModelError::Code::io);
}

TEST(Loader, BrokenTreeNamesTheJoint) {
  std::string xml = miniUrdf();
  xml.replace(xml.find("<child link=\"arm\"/>"), 19, "<child link=\"ghost\"/>");
  std::string msg;
  EXPECT_EQ(loadError(xml, &msg), ModelError::Code::urdf);
  EXPECT_NE(msg.find("ghost"), std::string::npos) << msg;
}

TEST(Loader, RevoluteWithoutLimitIsRejectedByUrdfdom) {
  EXPECT_EQ(loadError(miniUrdf("revolute", "0 0 1", "")), ModelError::Code::urdf);
}

TEST(Loader, ContinuousJointHasNoPositionLimits) {
  const RobotModel m = RobotModel::fromString(miniUrdf("continuous", "0 0 1", ""));
  const model::JointLimits& l = m.findJoint("j1")->limits;
  EXPECT_FALSE(l.has_position_limits);
  EXPECT_EQ(l.lower, -model::JointLimits::inf);
  EXPECT_EQ(l.upper, model::JointLimits::inf);
  EXPECT_EQ(m.chain("base_link", "tip").lowerLimits()(0), -model::JointLimits::inf);
}

TEST(Loader, RootInertiaIsIgnoredWithAWarning) {
  const RobotModel m = RobotModel::fromString(
      miniUrdf("revolute", "0 0 1", R"(<limit lower="-1" upper="1" velocity="1" effort="10"/>)",
               R"(<inertial><mass value="5"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>)"));
  ASSERT_EQ(m.warnings().size(), 1u);
  EXPECT_NE(m.warnings()[0].find("link 'base_link'"), std::string::npos);
  // Not in the tree: the root segment of a KDL tree carries no inertia.
  EXPECT_EQ(m.tree().getRootSegment()->second.segment.getInertia().getMass(), 0.0);
}

TEST(Loader, UnknownChainEndsAreTypedErrors) {
  const RobotModel m = RobotModel::fromString(miniUrdf());
  try {
    m.chain("base_link", "nope");
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_EQ(e.code(), ModelError::Code::no_such_link);
    EXPECT_EQ(e.element(), "link 'nope'");
  }
}

TEST(Loader, NeverPrints) {
  ::testing::internal::CaptureStderr();
  ::testing::internal::CaptureStdout();
  std::string xml = miniUrdf();
  xml.replace(xml.find("<child link=\"arm\"/>"), 19, "<child link=\"ghost\"/>");
  (void)loadError(xml);
  (void)loadError("<robot name=\"x\"><link name=\"a\"/><link name=\"a\"/></robot>");
  (void)RobotModel::fromFile(test::urdfPath("kr6.urdf"));
  const std::string out = ::testing::internal::GetCapturedStdout();
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(out, "");
  EXPECT_EQ(err, "");
}

// The names live in kuka_kdl::model (with the top-level aliases), and ModelError is a core::InputError.
TEST(Loader, NamesLiveInModelAndModelErrorIsAnInputError) {
  static_assert(std::is_same_v<RobotModel, model::RobotModel>);
  static_assert(std::is_same_v<KinematicChain, model::KinematicChain>);
  static_assert(std::is_base_of_v<core::InputError, model::ModelError>);
  try {
    model::RobotModel::fromString(miniUrdf("revolute", "0 0 0"), "test.urdf");
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_EQ(std::string(e.what()), "test.urdf: joint 'j1' <axis>: axis has zero length (KDL would divide by zero)");
    EXPECT_EQ(e.where(), "test.urdf: joint 'j1' <axis>");
  }
  try {
    model::RobotModel::fromString("<robot", "t.urdf");
    FAIL();
  } catch (const model::ModelError& e) {
    EXPECT_EQ(e.where(), "t.urdf");
    EXPECT_EQ(e.element(), "");
  }
}

// fromFile reads with core::readFile: a FIFO or a directory is an io error at once, never a hang.
TEST(Loader, FifoAndDirectoryAreIoErrorsWithoutBlocking) {
  const std::string fifo =
      (std::filesystem::temp_directory_path() / ("kuka_kdl_loader_fifo_" + std::to_string(::getpid()))).string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const auto start = std::chrono::steady_clock::now();
  for (const std::string& path : {fifo, std::string("/")}) {
    try {
      RobotModel::fromFile(path);
      ADD_FAILURE() << path;
    } catch (const ModelError& e) {
      EXPECT_EQ(e.code(), ModelError::Code::io);
      EXPECT_EQ(e.source(), path);
      EXPECT_NE(e.detail().find(path == fifo ? "is a FIFO" : "is a directory"), std::string::npos) << e.detail();
      EXPECT_EQ(e.detail().find("URDF file"), std::string::npos) << e.detail();  // the source names the file
    }
  }
  ::unlink(fifo.c_str());
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
  EXPECT_THROW(model::readUrdfFile("/nonexistent/robot.urdf"), ModelError);
}

// One load: one XML parse (the structure pass) and one urdfdom parse; a structure the loader refuses
// is refused before urdfdom is asked.
TEST(Loader, OneLoadParsesOnceWithEachParser) {
  const model::detail::ParseCount before = model::detail::parseCount();
  (void)RobotModel::fromString(miniUrdf());
  const model::detail::ParseCount after = model::detail::parseCount();
  EXPECT_EQ(after.xml - before.xml, 1);
  EXPECT_EQ(after.urdfdom - before.urdfdom, 1);
  std::string cycle = miniUrdf();
  cycle.insert(cycle.find("</robot>"),
               R"(<joint name="back" type="fixed"><parent link="tip"/><child link="base_link"/></joint>)");
  EXPECT_EQ(loadError(cycle), ModelError::Code::urdf);
  EXPECT_EQ(model::detail::parseCount().xml - after.xml, 1);
  EXPECT_EQ(model::detail::parseCount().urdfdom - after.urdfdom, 0);
}

std::string links(std::initializer_list<const char*> names) {
  std::string s;
  for (const char* n : names) s += std::string("<link name=\"") + n + "\"/>\n";
  return s;
}
std::string joint(const std::string& name, const std::string& parent, const std::string& child) {
  return "<joint name=\"" + name + "\" type=\"fixed\"><parent link=\"" + parent + "\"/><child link=\"" + child +
         "\"/></joint>\n";
}

// Every problem, in the documented order, with its element, sentence and line.
TEST(Structure, EveryProblemWithItsElementAndLine) {
  const std::string xml = "<robot name=\"s\">\n" + links({"a", "b", "c", "a", "stray", "r1", "r2"}) +
                          joint("j1", "a", "b") + joint("j2", "a", "ghost") + joint("j3", "c", "b") +
                          joint("j1", "b", "c") + joint("j4", "b", "c") + joint("j5", "r1", "r2") +
                          joint("j6", "r2", "r1") + "</robot>\n";
  const model::UrdfStructure s = model::checkStructure(xml);
  ASSERT_TRUE(s.well_formed);
  EXPECT_EQ(s.link_lines.at("a"), 2);
  EXPECT_EQ(s.joint_lines.at("j3"), 11);
  using Kind = model::StructureProblem::Kind;
  const std::vector<std::tuple<Kind, std::string, std::string, int>> expected = {
      {Kind::duplicate_name, "link 'a'", "defined twice (first at line 2)", 5},
      {Kind::duplicate_name, "joint 'j1'", "defined twice (first at line 9)", 12},
      {Kind::missing_link, "joint 'j2'", "child link 'ghost' is not defined", 0},
      {Kind::multiple_parents, "link 'b'", "is the child of joint 'j3' and of another joint (a link has one parent)",
       11},
      {Kind::multiple_roots, "link 'stray'",
       "has no parent joint: a second root beside 'a' (1 link(s) not connected to it)", 0},
      {Kind::cycle, "link 'r1'", "is on a cycle of joints: no root leads to it", 7},
  };
  ASSERT_EQ(s.problems.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(s.problems[i].kind, std::get<0>(expected[i]));
    EXPECT_EQ(s.problems[i].element, std::get<1>(expected[i]));
    EXPECT_EQ(s.problems[i].message, std::get<2>(expected[i]));
    EXPECT_EQ(s.problems[i].line, std::get<3>(expected[i]));
  }
  // The loader refuses the first problem it refuses (two parents), before urdfdom: with its sentence.
  try {
    RobotModel::fromString(xml, "s.urdf");
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_EQ(e.code(), ModelError::Code::urdf);
    EXPECT_EQ(std::string(e.what()), "s.urdf: link 'b': is the child of more than one joint");
  }
}

// A link below a cycle is not on it: the cycle is named by a link on it.
TEST(Structure, ACycleIsNamedByALinkOnIt) {
  const std::string xml = "<robot name=\"s\">\n" + links({"base", "below", "r1", "r2"}) + joint("jb", "r1", "below") +
                          joint("ra", "r1", "r2") + joint("rb", "r2", "r1") + "</robot>\n";
  const model::ParsedUrdf p = model::parseUrdf(xml, "s.urdf");
  ASSERT_FALSE(p.structure.problems.empty());
  EXPECT_EQ(p.structure.problems.back().kind, model::StructureProblem::Kind::cycle);
  EXPECT_EQ(p.structure.problems.back().element, "link 'r1'");
  ASSERT_TRUE(p.error);
  EXPECT_EQ(std::string(p.error->what()), "s.urdf: link 'r1': is on a cycle of joints");
  EXPECT_FALSE(p.urdf);  // urdfdom was not asked
  EXPECT_FALSE(p.model);
}

TEST(Structure, TooDeepNamesTheFirstLinkBeyondTheLimit) {
  std::string xml = "<robot name=\"deep\">\n<link name=\"l0\"/>\n";
  for (std::size_t i = 1; i <= RobotModel::kMaxTreeDepth + 5; ++i)
    xml += "<link name=\"l" + std::to_string(i) + "\"/>" +
           joint("j" + std::to_string(i), "l" + std::to_string(i - 1), "l" + std::to_string(i));
  xml += "</robot>\n";
  const model::ParsedUrdf p = model::parseUrdf(xml, "deep.urdf");
  ASSERT_EQ(p.structure.problems.size(), 1u);
  EXPECT_EQ(p.structure.problems[0].kind, model::StructureProblem::Kind::too_deep);
  const std::string link = "l" + std::to_string(RobotModel::kMaxTreeDepth + 1);
  EXPECT_EQ(p.structure.problems[0].element, "link '" + link + "'");
  EXPECT_EQ(p.structure.problems[0].line, 2 + static_cast<int>(RobotModel::kMaxTreeDepth) + 1);
  ASSERT_TRUE(p.error);
  EXPECT_EQ(p.error->code(), ModelError::Code::invalid_value);
  EXPECT_EQ(p.error->detail(), p.structure.problems[0].message);
  EXPECT_NE(p.error->detail().find("1000 links deep"), std::string::npos);
}

// A tree too deep early in the document does not hide a cycle after it: the validator gets both (the
// loader still refuses the model for the first).
TEST(Structure, TooDeepDoesNotHideALaterCycle) {
  std::string xml = "<robot name=\"deep\">\n<link name=\"l0\"/>\n";
  for (std::size_t i = 1; i <= RobotModel::kMaxTreeDepth + 5; ++i)
    xml += "<link name=\"l" + std::to_string(i) + "\"/>" +
           joint("j" + std::to_string(i), "l" + std::to_string(i - 1), "l" + std::to_string(i));
  xml += "<link name=\"ca\"/><link name=\"cb\"/>" + joint("ja", "ca", "cb") + joint("jb", "cb", "ca") + "</robot>\n";
  const model::ParsedUrdf p = model::parseUrdf(xml, "deep_and_cycle.urdf");
  ASSERT_EQ(p.structure.problems.size(), 2u);
  EXPECT_EQ(p.structure.problems[0].kind, model::StructureProblem::Kind::too_deep);
  EXPECT_EQ(p.structure.problems[1].kind, model::StructureProblem::Kind::cycle);
  ASSERT_TRUE(p.error);
  EXPECT_EQ(p.error->code(), ModelError::Code::invalid_value);
}

// parseUrdf gives what fromString throws or returns, and hands each attribute to a visitor.
TEST(Structure, ParseGivesTheLoadersResultAndVisitsAttributes) {
  std::vector<std::string> seen;
  const model::ParsedUrdf good = model::parseUrdf(miniUrdf(), "m.urdf", [&seen](const model::XmlAttribute& a) {
    seen.push_back(a.owner + " <" + a.element + " " + a.name + "=" + a.value + "> " + std::to_string(a.line));
  });
  ASSERT_TRUE(good.model);
  EXPECT_FALSE(good.error);
  EXPECT_TRUE(good.urdf);
  EXPECT_EQ(good.model->tree().getNrOfSegments(), RobotModel::fromString(miniUrdf()).tree().getNrOfSegments());
  EXPECT_NE(std::find(seen.begin(), seen.end(), "joint 'j1' <axis xyz=0 0 1> 8"), seen.end());
  EXPECT_NE(std::find(seen.begin(), seen.end(), "link 'arm' <mass value=1> 4"), seen.end());
  for (const std::string& xml : {std::string("<robot"), std::string("<notarobot/>"), miniUrdf("floating", "0 0 1", ""),
                                 miniUrdf("revolute", "0 0 1", "")}) {
    const model::ParsedUrdf p = model::parseUrdf(xml, "t.urdf");
    std::string message;
    const ModelError::Code code = loadError(xml, &message);
    ASSERT_TRUE(p.error) << xml;
    EXPECT_EQ(p.error->code(), code);
    EXPECT_EQ(std::string(p.error->what()), std::regex_replace(message, std::regex("^test\\.urdf"), "t.urdf"));
    EXPECT_FALSE(p.model);
  }
  const model::UrdfStructure bad = model::checkStructure("<robot name=\"x\">\n<link name=\"a\">\n</robot>");
  EXPECT_FALSE(bad.well_formed);
  EXPECT_EQ(bad.xml_error_line, 2);  // tinyxml2: the unclosed element
  EXPECT_EQ(bad.xml_error.rfind("not well-formed XML at line 2: ", 0), 0u) << bad.xml_error;
  EXPECT_EQ(model::checkStructure("<a/>").xml_error, "the document element is not <robot>");
}

}  // namespace
}  // namespace kuka_kdl
