// The weld job on arms other than the KR 16 KS (docs/welding.md#your-own-arm): the robot lines of a program or
// cell file, the defaults they fall back on (chain ends, HOME), the paper's program placed for three
// third-party arms of three vendors and checked with KDL's own FK, the joint-space program instead of KRL, and
// messages that carry the numbers that decide.
#include "support/test_support.hpp"

#include <kuka_kdl/collision/collision_model.hpp>
#include <kuka_kdl/core/constants.hpp>
#include <kuka_kdl/core/conversions.hpp>
#include <kuka_kdl/task/krl.hpp>
#include <kuka_kdl/task/placement_search.hpp>
#include <kuka_kdl/task/weld_job.hpp>
#include <kuka_kdl/task/weld_report.hpp>
#include <kuka_kdl/task/weld_stages.hpp>

#include <gtest/gtest.h>
#include <kdl/chainfksolverpos_recursive.hpp>

#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>

namespace kuka_kdl {
namespace {

using core::kDeg;

std::string thirdParty(const std::string& name) {
  return test::dataPath("third_party/" + name);
}

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// --------------------------------------------------------------------------------------------- the lines

TEST(CellRobotLines, AreReadWithTheirLines) {
  const task::WeldProgram p = task::parseProgram(
      "robot: arm.urdf\nbase: base_link\ntip: tool0\nhome: 0 -90 90 0 45 0\ntool: x=0.1 z=0.2 b=30\n"
      "placement: x=1 y=-2 z=0.5 a=90\npayload: 3.5 x=0.05 z=0.1\npoint 1 ptp start x=0 y=0 z=0\n",
      "/cells/job.weld");
  const task::CellRobot& r = p.robot;
  EXPECT_EQ(r.model, "/cells/arm.urdf");  // a file, relative to the program's folder
  EXPECT_EQ(r.base, "base_link");
  EXPECT_EQ(r.tip, "tool0");
  EXPECT_EQ(r.home_deg, (std::vector<double>{0, -90, 90, 0, 45, 0}));
  ASSERT_TRUE(r.tool && r.placement && r.payload && r.payload_cog);
  EXPECT_TRUE(KDL::Equal(r.tool->p, KDL::Vector(0.1, 0, 0.2), 1e-15));
  EXPECT_TRUE(KDL::Equal(r.tool->M, KDL::Rotation::RotY(30 * kDeg), 1e-15));
  EXPECT_TRUE(KDL::Equal(*r.placement, KDL::Frame(KDL::Rotation::RotZ(90 * kDeg), KDL::Vector(1, -2, 0.5)), 1e-12));
  EXPECT_EQ(*r.payload, 3.5);
  EXPECT_TRUE(KDL::Equal(*r.payload_cog, KDL::Vector(0.05, 0, 0.1), 1e-15));
  EXPECT_EQ(r.line("robot"), 1);
  EXPECT_EQ(r.line("payload"), 7);
  EXPECT_EQ(r.line("status"), 0);
  // A bare name is a built-in model.
  EXPECT_EQ(task::parseProgram("robot: kr6\npoint 1 ptp start\n", "/x/p.weld").robot.model, "kr6");
}

TEST(CellRobotLines, BadLinesAreNamed) {
  const auto problem = [](const std::string& text) {
    try {
      task::parseProgram(text + "\npoint 1 ptp start x=0\n", "job.weld");
    } catch (const task::ProgramError& e) {
      return std::string(e.what());
    }
    return std::string("parsed");
  };
  EXPECT_EQ(problem("tip: a\ntip: b"), "job.weld:2: 'tip' given twice (first on line 1)");
  EXPECT_EQ(problem("tip: a b"), "job.weld:1: tip: expected one link name, found 'a b'");
  EXPECT_EQ(problem("home: 0 x 0"), "job.weld:1: home axis 2: 'x' is not a number");
  EXPECT_EQ(problem("home:"), "job.weld:1: home: expected the axis values A1 … An (deg)");
  EXPECT_EQ(problem("payload: -1"), "job.weld:1: payload must be a mass >= 0 (kg), found -1");
  EXPECT_EQ(problem("payload: 2 a=10"), "job.weld:1: payload: the centre of mass is a point: x= y= z= (m) only");
  EXPECT_EQ(problem("tool: x=1 q=2"), "job.weld:1: tool: expected x= y= z= (m) a= b= c= (deg), each once, found 'q=2'");
  EXPECT_NE(problem("colour: red").find("(known: program, lin_speed, robot, base, tip, home, tool, placement, payload"),
            std::string::npos);
}

TEST(CellFile, HasNoPointsAndReplacesTheProgramsCell) {
  EXPECT_THROW(task::parseCellFile("robot: kr6\npoint 1 ptp start\n", "c.cell"), task::ProgramError);
  try {
    task::parseCellFile("robot: kr6\npoint 1 ptp start\n", "c.cell");
  } catch (const task::ProgramError& e) {
    EXPECT_EQ(std::string(e.what()),
              "c.cell:2: a cell file has no points (its program does: kuka-kdl weld PROGRAM --cell FILE)");
  }
  const task::WeldProgram cell =
      task::parseCellFile("robot: kr6\nhome: 0 -90 90 0 30 0\nobject: wall box 1 1 1 x=3\n", "c.cell");
  const task::WeldProgram paper = task::paperProgram();
  const task::WeldProgram p = task::withCell(paper, cell);
  EXPECT_EQ(p.points.size(), paper.points.size());
  EXPECT_EQ(p.name, paper.name);
  ASSERT_EQ(p.objects.size(), 1u);
  EXPECT_EQ(p.objects[0].name, "wall");
  EXPECT_TRUE(p.tool_shapes.empty());  // replaced, not merged
  EXPECT_EQ(p.robot.model, "kr6");
  EXPECT_EQ(p.robot.home_deg.size(), 6u);
}

// ---------------------------------------------------------------------------------------------- defaults

TEST(WeldDefaults, ChainEndsTakeTheFlangeWhereThereIsOne) {
  const RobotModel kr16 = RobotModel::fromFile(test::urdfPath("kr16ks.urdf"));
  EXPECT_EQ(kr16.toolChainEnds().tip, "flange");
  EXPECT_EQ(kr16.toolChainEnds().base, "base_link");
  EXPECT_EQ(kr16.toolChainEnds("", "tool0").tip, "tool0");
  EXPECT_EQ(RobotModel::fromFile(thirdParty("fanuc_m10ia.urdf")).toolChainEnds().tip, "flange");
  EXPECT_EQ(RobotModel::fromFile(thirdParty("abb_irb2400.urdf")).toolChainEnds().tip, "tool0");  // no flange
}

TEST(WeldDefaults, HomeIsKukasOnAKukaArmAndZeroElsewhere) {
  const KDL::JntArray kuka = task::kukaHome();
  EXPECT_EQ(task::defaultWeldCell(test::chainOf("kr16ks")).home.data, kuka.data);
  const RobotModel kr6r900 = RobotModel::fromFile(thirdParty("kuka_kr6r900_2.urdf"));
  EXPECT_EQ(task::defaultWeldCell(kr6r900.chain("base_link", "tool0")).home.data, kuka.data);
  const RobotModel fanuc = RobotModel::fromFile(thirdParty("fanuc_m10ia.urdf"));
  EXPECT_EQ(task::defaultWeldCell(fanuc.chain("base_link", "flange")).home.data, KDL::JntArray(6).data);
  // An axis whose range leaves out 0 starts at the middle of it.
  std::string urdf = readText(thirdParty("fanuc_m10ia.urdf"));
  const std::regex j2(R"((<joint name="joint_2"[\s\S]*?<limit )lower="[^"]*" upper="[^"]*")");
  ASSERT_TRUE(std::regex_search(urdf, j2));
  urdf = std::regex_replace(urdf, j2, "$1lower=\"0.2\" upper=\"1.0\"");
  const KDL::JntArray home = task::defaultWeldCell(RobotModel::fromString(urdf).chain("base_link", "flange")).home;
  EXPECT_DOUBLE_EQ(home(1), 0.6);
  EXPECT_EQ(home(0), 0.0);
}

TEST(WeldDefaults, AHomeOutsideTheLimitsIsRefusedWithItsNumbers) {
  const KinematicChain fanuc = RobotModel::fromFile(thirdParty("fanuc_m10ia.urdf")).chain("base_link", "flange");
  task::WeldCell cell = task::defaultWeldCell();  // KUKA's HOME: A2 = -90 deg, the M-10iA's joint_2 stops at -1.57 rad
  const core::Result r = task::validateWeldJob(fanuc, task::paperProgram(), cell);
  EXPECT_EQ(r.outcome, core::Outcome::invalid_input);
  EXPECT_EQ(r.where, "cell.home");
  // -90 deg against -1.57 rad = -89.9544 deg: written with the decimals that tell them apart ("-90.0" twice
  // with one decimal, as 0.10 wrote it).
  EXPECT_EQ(r.message,
            "HOME puts joint 'joint_2' at -90.00 deg, 0.0456 deg below its range [-89.95, 159.86] deg: give a HOME "
            "inside the limits (home: in the cell file, --home)");
}

// ------------------------------------------------------------------------------ three arms, three vendors

struct ArmCase {
  const char* cell;
  const char* tip;
};

class ThirdPartyWeld : public ::testing::TestWithParam<ArmCase> {};

TEST_P(ThirdPartyWeld, ThePaperProgramRunsPlacedInTheArmsReach) {
  const ArmCase& arm = GetParam();
  const task::WeldProgram program =
      task::withCell(task::paperProgram(), task::loadCellFile(thirdParty(std::string("weld/") + arm.cell)));
  const RobotModel model = RobotModel::fromFile(program.robot.model);
  const auto ends = model.toolChainEnds(program.robot.base, program.robot.tip);
  EXPECT_EQ(ends.tip, arm.tip);
  const KinematicChain chain = model.chain(ends.base, ends.tip);
  task::WeldCell cell = task::defaultWeldCell(chain);
  ASSERT_TRUE(task::applyCellRobot(program.robot, chain, cell));
  cell.dt = 0.05;  // a fifth of the CLI's samples: the M-10iA's mesh distances take about 2 ms a sample
  collision::MeshOptions meshes;
  meshes.urdf_path = program.robot.model;
  cell.collision = std::make_shared<collision::CollisionModel>(collision::CollisionModel::fromModel(model, meshes));
  const task::WeldResult r = task::runWeldJob(chain, program, cell);
  ASSERT_TRUE(r.result.ok()) << r.result.message << (r.violations.empty() ? "" : "; " + r.violations[0]);
  EXPECT_TRUE(r.violations.empty());
  ASSERT_TRUE(r.collisions.checked);
  EXPECT_FALSE(r.collisions.first);
  EXPECT_EQ(r.collisions.samples, r.samples.size());
  ASSERT_EQ(r.points.size(), 11u);
  // Each point reached: KDL's own FK of the chain and the tool against placement · frame · alignment.
  KDL::Chain tcp = chain.chain;
  tcp.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), cell.tool));
  KDL::ChainFkSolverPos_recursive fk(tcp);
  const auto frames = task::composeFrames(program);
  for (const task::WeldPoint& p : r.points) {
    SCOPED_TRACE("point " + std::to_string(p.index));
    const KDL::Frame target = cell.placement * core::toKdl(frames[p.index - 1]) * cell.alignment;
    KDL::Frame reached;
    ASSERT_EQ(fk.JntToCart(p.q, reached), 0);
    EXPECT_LT((reached.p - target.p).Norm(), 1e-9);
    EXPECT_TRUE(KDL::Equal(reached.M, target.M, 1e-9));
  }
  // Every sample inside every range and speed limit of the URDF.
  for (const task::WeldSample& s : r.samples)
    for (unsigned i = 0; i < 6; ++i) {
      const model::JointLimits& lim = chain.joints[i].limits;
      ASSERT_GE(s.q(i), lim.lower - 1e-9);
      ASSERT_LE(s.q(i), lim.upper + 1e-9);
      ASSERT_LE(std::abs(s.qd(i)), lim.velocity * (1 + 1e-6));
    }
  // The job starts and ends at the cell's HOME.
  for (unsigned i = 0; i < 6; ++i) {
    EXPECT_EQ(r.samples.front().q(i), program.robot.home_deg[i] * kDeg);
    EXPECT_NEAR(r.samples.back().q(i), program.robot.home_deg[i] * kDeg, 1e-12);
  }
  // Not a KUKA arm: no KRL, the joint-space program instead, row for row the job's points.
  EXPECT_NE(task::krlProblem(chain.chain).find("KRL is written for KUKA arms only"), std::string::npos);
  const std::string csv = task::jointProgramCsv(program, cell, r, chain.jointNames());
  std::istringstream rows(csv);
  std::string line;
  std::getline(rows, line);
  EXPECT_EQ(line.rfind("stop,point,motion,speed,joint_1_deg,", 0), 0u) << line;
  std::vector<std::vector<std::string>> table;
  while (std::getline(rows, line)) {
    std::vector<std::string> f;
    std::istringstream fields(line);
    std::string v;
    while (std::getline(fields, v, ',')) f.push_back(v);
    table.push_back(f);
  }
  ASSERT_EQ(table.size(), 13u);  // HOME, 11 points, HOME
  EXPECT_EQ(table.front()[2], "home");
  for (std::size_t k = 1; k <= 11; ++k) {
    const task::WeldPoint& p = r.points[k - 1];
    EXPECT_EQ(table[k][1], std::to_string(p.index));
    EXPECT_EQ(table[k][2], p.motion == task::Motion::lin ? "lin" : "ptp");
    EXPECT_EQ(table[k][3].empty(), p.motion == task::Motion::ptp);
    for (unsigned i = 0; i < 6; ++i) EXPECT_NEAR(std::stod(table[k][4 + i]), p.q(i) / kDeg, 1e-6);
    EXPECT_EQ(table[k][10], std::to_string(p.status));
  }
}

INSTANTIATE_TEST_SUITE_P(ThreeVendors, ThirdPartyWeld,
                         ::testing::Values(ArmCase{"fanuc_m10ia.cell", "flange"}, ArmCase{"abb_irb2400.cell", "tool0"},
                                           ArmCase{"staubli_tx2_90xl.cell", "flange"}),
                         [](const auto& info) {
                           std::string n = info.param.cell;
                           return n.substr(0, n.find('.'));
                         });

TEST(ThirdPartyWeld, TheKr16ksJobIsAKukaJob) {
  EXPECT_EQ(task::krlProblem(test::chainOf("kr16ks").chain), "");
}

// ------------------------------------------------------------------------------- numbers that decide

TEST(WeldMessages, ATorqueAHairOverItsLimitShowsTheDifference) {
  const KinematicChain kr16 = RobotModel::fromFile(test::urdfPath("kr16ks.urdf")).chain("base_link", "flange");
  const task::WeldResult ok = task::runWeldJob(kr16, task::paperProgram(), task::defaultWeldCell());
  ASSERT_TRUE(ok.result.ok());
  KinematicChain tight = kr16;
  tight.joints[1].limits.effort = ok.joints[1].max_abs_tau * (1 - 1e-6);
  const task::WeldResult r = task::runWeldJob(tight, task::paperProgram(), task::defaultWeldCell());
  ASSERT_EQ(r.violations.size(), 1u);
  // "axis a2 torque 1234.5678 N·m exceeds 1234.5666 by 0.0001 %": the two numbers differ as written.
  const std::regex m(R"(axis (\S+) torque ([0-9.]+) N·m exceeds ([0-9.]+) by ([0-9.e-]+) % \(its effort limit\))");
  std::smatch g;
  ASSERT_TRUE(std::regex_match(r.violations[0], g, m)) << r.violations[0];
  EXPECT_EQ(g[1].str(), kr16.joints[1].name);
  EXPECT_NE(g[2].str(), g[3].str());
  EXPECT_NEAR(std::stod(g[4].str()), 1e-4, 1e-5);
}

TEST(WeldMessages, ThePlacementSearchNamesTheNearestRejection) {
  const KinematicChain kr16 = RobotModel::fromFile(test::urdfPath("kr16ks.urdf")).chain("base_link", "flange");
  task::PlacementGrid grid;  // two placements far out of reach, one at the default placement
  grid.x_min = 750, grid.x_max = 4750, grid.step = 4000;
  grid.y_min = grid.y_max = -1750;
  grid.z_min = grid.z_max = -850;
  grid.a_min = grid.a_max = 45;
  grid.threads = 1;
  KinematicChain tight = kr16;  // an effort limit the default placement exceeds: "effort limit" beats "out of reach"
  tight.joints[1].limits.effort = 1;
  const task::PlacementSearchResult s =
      task::searchPlacement(tight, task::paperProgram(), task::defaultWeldCell(), grid);
  ASSERT_FALSE(s.found());
  ASSERT_TRUE(s.best_rejected);
  EXPECT_EQ(s.best_rejected->reason, "effort limit");
  EXPECT_NE(s.best_rejected->detail.find("torque"), std::string::npos) << s.best_rejected->detail;
  EXPECT_TRUE(KDL::Equal(s.best_rejected->placement.p, KDL::Vector(0.75, -1.75, -0.85), 1e-12));
  // All out of reach: the first of them, with the points it cannot reach.
  grid.x_min = 4750;
  const task::PlacementSearchResult far =
      task::searchPlacement(kr16, task::paperProgram(), task::defaultWeldCell(), grid);
  ASSERT_TRUE(far.best_rejected);
  EXPECT_EQ(far.best_rejected->reason, "out of reach");
  EXPECT_NE(far.best_rejected->detail.find("point 1 (line"), std::string::npos) << far.best_rejected->detail;
  // A placement that is accepted leaves none.
  grid.x_min = grid.x_max = 750;
  EXPECT_FALSE(task::searchPlacement(kr16, task::paperProgram(), task::defaultWeldCell(), grid).best_rejected);
}

}  // namespace
}  // namespace kuka_kdl
