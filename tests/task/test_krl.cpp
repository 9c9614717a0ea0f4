// KRL export of the welding job: the .dat parses back, every E6AXIS is the job's solution, every
// E6POS (with BASE, TOOL, Status and Turn) leads a KUKA-style IK back to that E6AXIS, and FK of the
// E6AXIS lands on the E6POS.
#include "support/test_support.hpp"

#include <kuka_kdl/conventions/kuka_pose.hpp>
#include <kuka_kdl/ik/chainiksolverpos_opw.hpp>
#include <kuka_kdl/core/constants.hpp>
#include <kuka_kdl/task/krl.hpp>
#include <kuka_kdl/task/weld_stages.hpp>

#include <gtest/gtest.h>
#include <kdl/chainfksolverpos_recursive.hpp>

#include <cmath>
#include <sstream>

namespace kuka_kdl {
namespace {

constexpr double kDeg = core::kDeg;

TEST(Krl, ExportParsesBackToTheSameJointValuesAndPoses) {
  const RobotModel model = RobotModel::fromFile(test::urdfPath("kr16ks.urdf"));
  const KinematicChain kc = model.chain("base_link", "flange");
  const task::WeldProgram program = task::paperProgram();
  const task::WeldCell cell = task::defaultWeldCell();
  const task::WeldResult r = task::runWeldJob(kc, program, cell);
  ASSERT_TRUE(r.result.ok()) << r.result.message;
  const task::KrlModule krl = task::writeKrl("weld_paper", program, cell, r);
  const auto decl = task::parseKrlDat(krl.dat, "weld_paper.dat");

  // BASE and TOOL as declared, read back.
  const KDL::Frame base = conventions::fromKukaXyzAbc(decl.at("BASE_WORKPIECE").pose());
  const KDL::Frame tool = conventions::fromKukaXyzAbc(decl.at("TOOL_TORCH").pose());
  EXPECT_LT(test::translationError(base, cell.placement), 1e-7);
  EXPECT_LT(test::rotationError(base, cell.placement), 1e-7);
  EXPECT_LT(test::translationError(tool, cell.tool), 1e-7);
  KDL::Chain tcp = kc.chain;
  tcp.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), tool));
  KDL::ChainFkSolverPos_recursive fk(tcp);
  ChainIkSolverPos_OPW ik(tcp, kc.lowerLimits(), kc.upperLimits());
  for (const task::WeldPoint& p : r.points) {
    const std::string n = std::to_string(p.index);
    SCOPED_TRACE("point " + n);
    const task::KrlDeclaration& pos = decl.at("XP" + n);
    const task::KrlDeclaration& axis = decl.at("XA" + n);
    EXPECT_EQ(pos.type, "E6POS");
    EXPECT_EQ(axis.type, "E6AXIS");
    KDL::JntArray qa(6);
    for (unsigned i = 0; i < 6; ++i) {
      qa(i) = axis.at("A" + std::to_string(i + 1)) * kDeg;
      EXPECT_NEAR(qa(i), p.q(i), 1e-7);  // 5 decimals of a degree
    }
    // FK of the E6AXIS lands on the E6POS (in BASE, with TOOL), its A, B, C read as Rz·Ry·Rx here
    // (docs/kuka_data.md §3), not by the library's converter.
    KDL::Frame f;
    fk.JntToCart(qa, f);
    const KDL::Frame in_base = base.Inverse() * f;
    const KDL::Frame e6pos(KDL::Rotation::RotZ(pos.at("A") * kDeg) * KDL::Rotation::RotY(pos.at("B") * kDeg) *
                               KDL::Rotation::RotX(pos.at("C") * kDeg),
                           KDL::Vector(pos.at("X"), pos.at("Y"), pos.at("Z")) / 1000);
    // Turn from the E6AXIS signs, Status from the arm's geometry.
    int turn = 0;
    for (unsigned i = 0; i < 6; ++i) turn |= (qa(i) < 0 ? 1 : 0) << i;
    EXPECT_EQ(pos.at("T"), turn);
    EXPECT_EQ(pos.at("S"), test::kukaStatusFromGeometry(model.chain("base_link", "link_5").chain, qa));
    EXPECT_LT(test::translationError(in_base, e6pos), 1e-6);
    EXPECT_LT(test::rotationError(in_base, e6pos), 1e-6);
    // The E6POS with its S and T selects that E6AXIS, as the controller would.
    KDL::JntArray q(6);
    ASSERT_GE(ik.CartToJntStatusTurn(base * e6pos, static_cast<std::uint8_t>(pos.at("S")),
                                     static_cast<std::uint8_t>(pos.at("T")), q),
              0);
    for (unsigned i = 0; i < 6; ++i) EXPECT_NEAR(q(i), qa(i), 1e-6) << "axis " << i + 1;
    EXPECT_EQ(pos.at("S"), r.status);
  }
  // The .src moves through HOME, every point in order with its motion, and HOME.
  std::istringstream src(krl.src);
  std::string line;
  std::vector<std::string> moves;
  while (std::getline(src, line))
    if (line.rfind("PTP ", 0) == 0 || line.rfind("LIN ", 0) == 0) moves.push_back(line.substr(0, line.find(' ', 4)));
  ASSERT_EQ(moves.size(), 13u);
  EXPECT_EQ(moves.front(), "PTP XWELD_HOME");
  EXPECT_EQ(moves.back(), "PTP XWELD_HOME");
  for (const auto& pt : program.points)
    EXPECT_EQ(moves[pt.index],
              std::string(pt.motion == task::Motion::ptp ? "PTP" : "LIN") + " XP" + std::to_string(pt.index));
  EXPECT_NE(krl.src.find("DEF WELD_PAPER()"), std::string::npos);
  EXPECT_NE(krl.dat.find("DEFDAT WELD_PAPER"), std::string::npos);
  EXPECT_NE(krl.src.find("$VEL.CP = 0.0200"), std::string::npos);
  EXPECT_EQ(decl.at("XWELD_HOME").at("A2"), -90);
}

// One check and one text of a bad module name, for writeKrl, the CLI (--krl-name) and Python (WeldJob.krl).
TEST(Krl, NameProblemIsOneText) {
  for (const char* good : {"a", "weld_paper", "A1_b2", "abcdefghijklmnopqrstuvwx"}) {
    EXPECT_TRUE(task::isValidKrlName(good)) << good;
    EXPECT_EQ(task::krlNameProblem(good), "") << good;
  }
  for (const char* bad : {"", "1abc", "a-b", "_a", "abcdefghijklmnopqrstuvwxy", "a b"}) {
    EXPECT_FALSE(task::isValidKrlName(bad)) << bad;
    EXPECT_EQ(task::krlNameProblem(bad),
              "'" + std::string(bad) + "': use letters, digits and '_', start with a letter, at most 24 characters");
  }
  try {
    task::writeKrl("9lives", task::paperProgram(), task::defaultWeldCell(), task::WeldResult{});
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "KRL module name " + task::krlNameProblem("9lives"));
  }
}

// The cell's message names a field as the caller does: the CLI's options, else "invalid cell: <field>".
TEST(Krl, CellMessagesNameTheCallersFields) {
  task::WeldCell cell = task::defaultWeldCell();
  cell.dt = 0;
  const core::Result named = task::validateWeldCell(cell, {{"dt", "--dt"}});
  EXPECT_EQ(named.message, "--dt must be in (0, 1] s");
  EXPECT_EQ(named.where, "cell.dt");
  EXPECT_EQ(task::validateWeldCell(cell, {{"payload", "--payload"}}).message, "invalid cell: dt must be in (0, 1] s");
  EXPECT_EQ(task::validateWeldCell(cell).message, "invalid cell: dt must be in (0, 1] s");
  cell = task::defaultWeldCell();
  EXPECT_TRUE(task::validateWeldCell(cell, {{"dt", "--dt"}}).ok());
}

TEST(Krl, BadNamesAndBadDataAreRefused) {
  const task::WeldResult unsolved;
  EXPECT_THROW(task::writeKrl("1abc", task::paperProgram(), task::defaultWeldCell(), unsolved), std::invalid_argument);
  EXPECT_THROW(task::writeKrl("a-b", task::paperProgram(), task::defaultWeldCell(), unsolved), std::invalid_argument);
  EXPECT_THROW(task::writeKrl("ok", task::paperProgram(), task::defaultWeldCell(), unsolved), std::invalid_argument);
  const struct {
    const char* text;
    const char* message;
  } bad[] = {
      {"DEFDAT X\nDECL E6POS P={X 1,Y abc}\n", "x.dat:2: DECL P: component Y is not a number"},
      {"DECL E6POS P={X 1,Y}\n", "x.dat:1: DECL P: malformed component"},
      {"DECL E6POS P={X 1,X 2}\n", "x.dat:1: DECL P: component X given twice"},
      {"DECL E6POS P={X 1}\nDECL E6POS P={X 2}\n", "x.dat:2: DECL P declared twice"},
      {"DECL E6POS P={X 1\n", "x.dat:1: DECL P: unterminated aggregate"},
  };
  for (const auto& b : bad) {
    try {
      task::parseKrlDat(b.text, "x.dat");
      ADD_FAILURE() << b.text;
    } catch (const task::KrlError& e) {
      EXPECT_NE(std::string(e.what()).find(b.message), std::string::npos) << e.what();
    }
  }
  const auto d = task::parseKrlDat("DEFDAT X\nDECL INT N=3 ; a scalar\ndecl e6axis xa1={a1 1.5, a2 -2}\nENDDAT\n", "x");
  ASSERT_EQ(d.count("XA1"), 1u);
  EXPECT_EQ(d.at("XA1").at("A2"), -2);
  EXPECT_THROW(d.at("XA1").at("A3"), std::out_of_range);
}

}  // namespace
}  // namespace kuka_kdl
