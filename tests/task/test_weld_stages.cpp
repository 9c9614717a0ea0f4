// The weld job's stages alone (weld_stages.hpp): the cell validation names each bad field, the job
// validation names the chain, the program and a joint; the configuration choice on hand-made branch
// sets; PTP and LIN moves planned one at a time, the LIN slow-down loop (slowed, and capped); the
// evaluation of a path; and runWeldJob's outcome for limits exceeded.
#include "support/test_support.hpp"

#include <kuka_kdl/core/constants.hpp>
#include <kuka_kdl/task/weld_stages.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>

namespace kuka_kdl {
namespace {

using core::kDeg;
using core::Outcome;

const KinematicChain& kr16() {
  static const KinematicChain kc = RobotModel::fromFile(test::urdfPath("kr16ks.urdf")).chain("base_link", "flange");
  return kc;
}

TEST(WeldStages, CellValidationNamesEachBadField) {
  EXPECT_TRUE(task::validateWeldCell(task::defaultWeldCell()).ok());
  struct Case {
    const char* where;
    std::function<void(task::WeldCell&)> spoil;
  };
  const Case cases[] = {
      {"cell.payload", [](task::WeldCell& c) { c.payload = -1; }},
      {"cell.payload", [](task::WeldCell& c) { c.payload = NAN; }},
      {"cell.payload", [](task::WeldCell& c) { c.payload = INFINITY; }},
      {"cell.payload_cog", [](task::WeldCell& c) { c.payload_cog = KDL::Vector(0, NAN, 0); }},
      {"cell.dt", [](task::WeldCell& c) { c.dt = 0; }},
      {"cell.dt", [](task::WeldCell& c) { c.dt = 1.5; }},
      {"cell.dt", [](task::WeldCell& c) { c.dt = NAN; }},
      {"cell.ptp_override", [](task::WeldCell& c) { c.ptp_override = 0; }},
      {"cell.ptp_override", [](task::WeldCell& c) { c.ptp_override = 0.001; }},
      {"cell.ptp_override", [](task::WeldCell& c) { c.ptp_override = 1.01; }},
      {"cell.ramp_time", [](task::WeldCell& c) { c.ramp_time = 0; }},
      {"cell.ramp_time", [](task::WeldCell& c) { c.ramp_time = INFINITY; }},
      {"cell.lin_acceleration", [](task::WeldCell& c) { c.lin_acceleration = -1; }},
      {"cell.ori_speed", [](task::WeldCell& c) { c.ori_speed = NAN; }},
      {"cell.ori_acceleration", [](task::WeldCell& c) { c.ori_acceleration = INFINITY; }},
      {"cell.home", [](task::WeldCell& c) { c.home.resize(5); }},
      {"cell.home", [](task::WeldCell& c) { c.home(3) = NAN; }},
      {"cell.status", [](task::WeldCell& c) { c.status = 8; }},
      {"cell.status", [](task::WeldCell& c) { c.status = -2; }},
  };
  for (const Case& k : cases) {
    task::WeldCell c = task::defaultWeldCell();
    k.spoil(c);
    const core::Result r = task::validateWeldCell(c);
    EXPECT_EQ(r.outcome, Outcome::invalid_input) << k.where;
    EXPECT_EQ(r.where, k.where) << r.message;
    // "invalid cell: <field> <requirement>" (the CLI puts its option in place of the field)
    EXPECT_EQ(r.message.rfind("invalid cell: " + std::string(k.where).substr(5) + " ", 0), 0u) << r.message;
  }
  task::WeldCell edge = task::defaultWeldCell();
  edge.ptp_override = 0.01;  // KUKA $VEL_AXIS 1 %
  edge.dt = 1;
  edge.payload = 0;
  edge.status = 7;
  EXPECT_TRUE(task::validateWeldCell(edge).ok()) << task::validateWeldCell(edge).message;
}

TEST(WeldStages, JobValidationNamesTheChainTheProgramAndAJoint) {
  const task::WeldProgram program = task::paperProgram();
  const task::WeldCell cell = task::defaultWeldCell();
  EXPECT_TRUE(task::validateWeldJob(kr16(), program, cell).ok());
  const KinematicChain short_chain = RobotModel::fromFile(test::urdfPath("kr16ks.urdf")).chain("base_link", "link_3");
  EXPECT_EQ(task::validateWeldJob(short_chain, program, cell).where, "chain");
  task::WeldProgram empty = program;
  empty.points.clear();
  const core::Result e = task::validateWeldJob(kr16(), empty, cell);
  EXPECT_EQ(e.outcome, Outcome::invalid_input);
  EXPECT_EQ(e.where, "program");
  EXPECT_NE(e.message.find("no points"), std::string::npos) << e.message;
  KinematicChain slow = kr16();
  slow.joints[2].limits.velocity = 0;
  const core::Result j = task::validateWeldJob(slow, program, cell);
  EXPECT_EQ(j.where, "joint '" + slow.joints[2].name + "'");
  EXPECT_NE(j.message.find("velocity limit"), std::string::npos) << j.message;
  task::WeldCell bad = cell;
  bad.ori_speed = 0;
  EXPECT_EQ(task::validateWeldJob(kr16(), program, bad).where, "cell.ori_speed");
}

// A branch of a hand-made set: \p status, A5 at \p a5_deg, the other axes 0.
ik::IkSolution branch(int status, double a5_deg) {
  ik::IkSolution s;
  s.valid = s.in_limits = true;
  s.status = static_cast<std::uint8_t>(status);
  s.q[4] = a5_deg * kDeg;
  return s;
}

TEST(WeldStages, ConfigurationChoiceTakesTheLargestMarginOrTheAskedOne) {
  const task::WeldAxes axes = task::weldAxes(kr16(), task::defaultWeldCell());
  std::vector<ik::IkSolutionSet> sets(2);
  // Status 2 reaches both points with |A5| >= 30°, Status 6 with |A5| >= 10°, Status 4 only the first.
  sets[0].solutions[0] = branch(6, 10);
  sets[0].solutions[1] = branch(2, 40);
  sets[0].solutions[2] = branch(4, 50);
  sets[1].solutions[0] = branch(2, -30);
  sets[1].solutions[1] = branch(6, 60);
  sets[1].solutions[2] = branch(4, 50);
  sets[1].solutions[2].in_limits = false;
  const KDL::JntArray home(6);
  task::ConfigurationChoice c = task::chooseConfiguration(sets, axes, home, -1);
  ASSERT_TRUE(c.result.ok()) << c.result.message;
  EXPECT_EQ(c.status, 2);
  EXPECT_EQ(c.feasible, (std::vector<int>{2, 6}));
  c = task::chooseConfiguration(sets, axes, home, 6);
  EXPECT_TRUE(c.result.ok());
  EXPECT_EQ(c.status, 6);
  c = task::chooseConfiguration(sets, axes, home, 4);
  EXPECT_EQ(c.result.outcome, Outcome::no_solution);
  EXPECT_EQ(c.result.where, "cell.status");
  EXPECT_NE(c.result.message.find("Status 4"), std::string::npos) << c.result.message;
  sets[1].solutions[0].valid = sets[1].solutions[1].valid = false;
  c = task::chooseConfiguration(sets, axes, home, -1);
  EXPECT_EQ(c.result.outcome, Outcome::no_solution);
  EXPECT_EQ(c.result.where, "program");
  EXPECT_TRUE(c.feasible.empty());
  EXPECT_EQ(c.status, -1);
}

// A PTP move from HOME to point 1 of a two-point program, then the LIN to point 2 at \p speed.
struct TwoPoints {
  task::WeldCell cell = task::defaultWeldCell();
  task::WeldProgram program =
      task::parseProgram("point 1 ptp start x=0 y=1 z=1.3\npoint 2 lin cartesian x=0.1\n", "two points");
  std::unique_ptr<task::WeldRobot> robot;
  task::SolvedPoints solved;
  int status = -1;
  task::WeldPath path;

  void start() {
    robot = std::make_unique<task::WeldRobot>(kr16(), cell);
    ASSERT_TRUE(robot->check().ok());
    solved = task::solveWeldPoints(*robot, program, cell);
    ASSERT_TRUE(solved.result.ok()) << solved.result.message;
    const task::ConfigurationChoice c = task::chooseConfiguration(solved.branches, robot->axes, cell.home, -1);
    ASSERT_TRUE(c.result.ok()) << c.result.message;
    status = c.status;
    path = task::startWeldPath(cell.home);
    KDL::JntArray q1;
    ASSERT_TRUE(task::pickConfiguration(solved.branches[0], status, robot->axes, cell.home, q1));
    task::WeldSegment ptp;
    ptp.from = 0;
    ptp.to = 1;
    ASSERT_TRUE(task::planPtpMove(path, ptp, cell.home, q1, *robot, cell).ok());
    solved.points[0].q = q1;
  }
  core::Result lin(double speed) {
    task::WeldSegment seg;
    seg.from = 1;
    seg.to = 2;
    seg.motion = task::Motion::lin;
    return task::planLinMove(path, seg, path.samples.back().q, solved.points[1].target, speed, status, *robot, cell);
  }
};

TEST(WeldStages, PtpMoveIsSynchronisedAndSampled) {
  TwoPoints t;
  ASSERT_NO_FATAL_FAILURE(t.start());
  ASSERT_EQ(t.path.segments.size(), 1u);
  const task::WeldSegment& s = t.path.segments[0];
  EXPECT_EQ(s.start_time, 0);
  EXPECT_GT(s.profile.duration, 0);
  EXPECT_DOUBLE_EQ(t.path.duration, s.profile.duration);
  EXPECT_GE(static_cast<double>(t.path.samples.size()), s.profile.duration / t.cell.dt);
  EXPECT_EQ(t.path.samples.front().q.data, t.cell.home.data);
  for (unsigned i = 0; i < 6; ++i) EXPECT_NEAR(t.path.samples.back().qd(i), 0, 1e-9);
  for (const task::WeldSample& smp : t.path.samples)
    for (unsigned i = 0; i < 6; ++i)
      EXPECT_LE(std::abs(smp.qd(i)), t.robot->axes.v_max[i] * t.cell.ptp_override * (1 + 1e-9));
}

TEST(WeldStages, LinSlowDownKeepsEveryAxisInItsLimits) {
  TwoPoints t;
  t.cell.lin_acceleration = 100;  // the programmed motion asks more than the axes can do
  ASSERT_NO_FATAL_FAILURE(t.start());
  const std::size_t first = t.path.samples.size() - 1;
  ASSERT_TRUE(t.lin(5.0).ok());
  ASSERT_EQ(t.path.segments.size(), 2u);
  const task::WeldSegment& s = t.path.segments[1];
  EXPECT_GT(s.slowdown, 1);
  EXPECT_TRUE(t.path.violations.empty());
  ASSERT_EQ(t.path.notes.size(), 1u);
  EXPECT_EQ(t.path.notes[0].rfind("LIN point 1 -> point 2 slowed down", 0), 0u) << t.path.notes[0];
  for (std::size_t k = first; k < t.path.samples.size(); ++k)
    for (unsigned i = 0; i < 6; ++i) {
      EXPECT_LE(std::abs(t.path.samples[k].qd(i)), t.robot->axes.v_max[i]) << k;
      EXPECT_LE(std::abs(t.path.samples[k].qdd(i)), t.robot->axes.a_max[i]) << k;
    }
  // The same move slow enough: no slow-down, no note.
  TwoPoints slow;
  ASSERT_NO_FATAL_FAILURE(slow.start());
  ASSERT_TRUE(slow.lin(0.01).ok());
  EXPECT_EQ(slow.path.segments[1].slowdown, 1);
  EXPECT_TRUE(slow.path.notes.empty());
}

TEST(WeldStages, LinThatCannotBeSlowedEnoughIsAViolationNotAFailure) {
  TwoPoints t;
  ASSERT_NO_FATAL_FAILURE(t.start());
  for (double& a : t.robot->axes.a_max) a *= 1e-8;  // no slow-down within 100x respects these
  ASSERT_TRUE(t.lin(0.1).ok());
  ASSERT_EQ(t.path.violations.size(), 1u);
  EXPECT_NE(t.path.violations[0].find("would have to be slowed down"), std::string::npos) << t.path.violations[0];
  EXPECT_TRUE(t.path.notes.empty());
  EXPECT_EQ(t.path.segments.size(), 2u);
}

TEST(WeldStages, EvaluationFillsTorquesUsageAndMargins) {
  TwoPoints t;
  ASSERT_NO_FATAL_FAILURE(t.start());
  ASSERT_TRUE(t.lin(0.05).ok());
  t.solved.points[1].q = t.path.samples.back().q;  // (planWeldPath sets the arrival)
  const task::PathEvaluation e = task::evaluateWeldPath(*t.robot, t.path.samples, t.path.segments, t.solved.points);
  ASSERT_EQ(e.joints.size(), 6u);
  for (const task::WeldSample& s : t.path.samples) ASSERT_EQ(s.tau.rows(), 6u);
  EXPECT_GT(e.joints[1].max_abs_tau, 10);  // gravity on A2
  EXPECT_TRUE(std::isfinite(e.min_limit_margin_deg));
  EXPECT_GT(e.max_reach_ratio, 0);
  EXPECT_TRUE(e.violations.empty()) << e.violations[0];
}

TEST(WeldStages, AJobOverItsLimitsIsSolvedWithLimitsExceeded) {
  task::WeldCell heavy = task::defaultWeldCell();
  heavy.payload = 400;  // far over the KR 16's rating: torques exceed the effort limits
  const task::WeldResult r = task::runWeldJob(kr16(), task::paperProgram(), heavy);
  EXPECT_EQ(r.result.outcome, Outcome::limits_exceeded) << r.result.message;
  EXPECT_TRUE(r.solved());
  EXPECT_FALSE(r.violations.empty());
  EXPECT_NE(r.result.message.find("exceeded along the path"), std::string::npos) << r.result.message;
  EXPECT_EQ(r.points.size(), 11u);
  EXPECT_GT(r.duration, 0);
}

}  // namespace
}  // namespace kuka_kdl
