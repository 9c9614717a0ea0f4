// The serialisers of job results (weld_report.hpp, trajectory_report.hpp): the header first, the outcome
// in the JSON, "NOT SOLVED" where the job stopped, one CSV row per sample.
#include "support/test_support.hpp"

#include <kuka_kdl/task/trajectory_report.hpp>
#include <kuka_kdl/task/weld_report.hpp>

#include <gtest/gtest.h>

#include <algorithm>

namespace kuka_kdl {
namespace {

std::size_t lines(const std::string& s) {
  return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n'));
}

const KinematicChain& kr16() {
  static const KinematicChain kc = RobotModel::fromFile(test::urdfPath("kr16ks.urdf")).chain("base_link", "flange");
  return kc;
}

TEST(WeldReport, TextJsonAndCsvOfASolvedAndAnUnsolvedJob) {
  const task::WeldProgram program = task::paperProgram();
  task::WeldCell cell = task::defaultWeldCell();
  cell.dt = 0.05;
  const task::WeldResult r = task::runWeldJob(kr16(), program, cell);
  ASSERT_TRUE(r.result.ok()) << r.result.message;
  const task::WeldReportInputs in{{"kr16ks.urdf", "kr16ks", "base_link", "flange"}, "built-in"};
  const std::string json = task::weldJson(in, program, cell, r);
  EXPECT_EQ(json.rfind("{\n  \"model\": \"kr16ks.urdf\",\n  \"robot\": \"kr16ks\",\n  \"base\": \"base_link\",\n"
                       "  \"tip\": \"flange\",\n  \"program\": \"built-in\",",
                       0),
            0u)
      << json.substr(0, 200);
  EXPECT_NE(json.find("\"ok\": true,\n  \"outcome\": \"ok\",\n  \"message\": null,"), std::string::npos);
  EXPECT_EQ(json.back(), '\n');
  const std::string text = task::weldSummaryText(in, program, cell, r);
  EXPECT_NE(text.find("robot: kr16ks.urdf (kr16ks), base_link -> flange + torch TCP\n"), std::string::npos);
  EXPECT_NE(text.find("Limits: all respected along the path\n"), std::string::npos);
  EXPECT_EQ(text.find("NOT SOLVED"), std::string::npos);
  const std::string csv = task::weldSamplesCsv(r, kr16().jointNames());
  EXPECT_EQ(lines(csv), r.samples.size() + 1);
  EXPECT_EQ(csv.rfind("t,segment,from,to,motion,x,y,z,q_a1,", 0), 0u) << csv.substr(0, 80);

  task::WeldCell far = cell;
  far.placement.p = KDL::Vector(3, 0, 0);
  const task::WeldResult u = task::runWeldJob(kr16(), program, far);
  ASSERT_FALSE(u.solved());
  EXPECT_NE(task::weldSummaryText(in, program, far, u).find("\nNOT SOLVED: point 1 (line "), std::string::npos);
  const std::string uj = task::weldJson(in, program, far, u);
  EXPECT_NE(uj.find("\"ok\": false,\n  \"outcome\": \"no_solution\",\n  \"message\": \"point 1 (line "),
            std::string::npos);
}

TEST(TrajectoryReport, TextJsonAndCsv) {
  const KinematicChain kc = RobotModel::fromFile(test::urdfPath("kr6.urdf")).chain("base_link", "flange");
  task::StudyOptions o;
  o.speed = 1;
  o.dt = 0.01;
  const task::StudyResult r = task::runTrajectoryStudy(kc, o);
  ASSERT_TRUE(r.result.ok()) << r.result.message;
  const task::ReportHeader h{"kr6.urdf", "kr6", "base_link", "flange"};
  const std::string json = task::trajectoryJson(h, o, r, "out/trajectory.csv");
  EXPECT_EQ(json.rfind("{\n  \"model\": \"kr6.urdf\",\n  \"robot\": \"kr6\",", 0), 0u);
  EXPECT_NE(json.find("\"csv\": \"out/trajectory.csv\"\n}\n"), std::string::npos);
  EXPECT_NE(json.find("\"chapter\": {\n    \"max_torque_nm\": 1250,"), std::string::npos);
  const std::string text = task::trajectorySummaryText(h, o, r);
  EXPECT_EQ(
      text.rfind("trajectory study: kr6, " + std::to_string(r.samples.size()) + " samples, 1 m/s, payload 16 kg\n", 0),
      0u)
      << text;
  EXPECT_EQ(lines(text), 10u);
  const std::string csv = task::trajectoryCsv(r);
  EXPECT_EQ(lines(csv), r.samples.size() + 1);
  EXPECT_NE(csv.find(",manipulability,control_error\n"), std::string::npos);
}

}  // namespace
}  // namespace kuka_kdl
