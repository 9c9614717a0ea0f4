// report::ikText / ikJson, the single-target `kuka-kdl ik` output: the lines and the JSON fields in their
// order, an unsolved answer without its solutions, a refused chain's property, and degrees to 4 decimals.
#include <kuka_kdl/report/ik_report.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <string>

namespace kuka_kdl {
namespace {

report::IkReport sample() {
  report::IkReport r;
  r.model = "m.urdf", r.robot = "kr16ks", r.base = "base_link", r.tip = "flange", r.solver = "opw";
  r.joint_names = {"a1", "a2", "a3", "a4", "a5", "a6"};
  r.target = KDL::Frame(KDL::Rotation::RotZ(0.5), KDL::Vector(1, 2, 3));
  r.error_code = 0;
  r.message = "Success";
  r.solved = true;
  r.solutions.push_back({{0, -M_PI / 2, M_PI / 2, -1e-9, M_PI / 6, 1}, 2, 8, true, -1});
  r.solutions.push_back({{1, 2, 3, 4, 5, 6}, 5, 0, false, -1});
  return r;
}

TEST(IkReport, TextLinesPerSolution) {
  report::IkReport r = sample();
  EXPECT_EQ(report::ikText(r),
            "solver opw: Success (code 0)\n"
            "a1=0.0000 a2=-90.0000 a3=90.0000 a4=0.0000 a5=30.0000 a6=57.2958 deg  S=2 T=8\n"
            "a1=57.2958 a2=114.5916 a3=171.8873 a4=229.1831 a5=286.4789 a6=343.7747 deg  S=5 T=0  OUTSIDE LIMITS\n");
  r.solutions[0].branch = 3;
  r.solutions.resize(1);
  EXPECT_EQ(report::ikText(r).substr(29, 10), "branch 3  ");
  r.solved = false;
  r.error_code = -101;
  r.message = "out of reach";
  EXPECT_EQ(report::ikText(r), "solver opw: out of reach (code -101)\n");
}

TEST(IkReport, JsonFieldsInOrder) {
  report::IkReport r = sample();
  r.solutions[1].branch = 7;
  const std::string text = report::ikJson(r);
  ASSERT_EQ(text.back(), '\n');
  const nlohmann::ordered_json j = nlohmann::ordered_json::parse(text);
  std::string keys;
  for (const auto& [k, v] : j.items()) keys += k + " ";
  EXPECT_EQ(keys, "model robot base tip solver joint_names target error_code message solutions ");
  EXPECT_EQ(j["target"][0][3], 1.0);
  EXPECT_EQ(j["target"][3].dump(), "[0.0,0.0,0.0,1.0]");
  EXPECT_EQ(j["target"][0][0], std::cos(0.5));
  ASSERT_EQ(j["solutions"].size(), 2u);
  EXPECT_FALSE(j["solutions"][0].contains("branch"));
  EXPECT_EQ(j["solutions"][1]["branch"], 7);
  EXPECT_EQ(j["solutions"][1]["in_limits"], false);
  EXPECT_EQ(j["solutions"][0]["q"][5], 1.0);
  EXPECT_NE(text.find("\n  \"model\": \"m.urdf\",\n"), std::string::npos);  // indent 2
}

TEST(IkReport, UnsolvedAndRefusedHaveNoSolutions) {
  report::IkReport r = sample();
  r.solved = false;
  r.property = "spherical wrist";
  const nlohmann::ordered_json j = nlohmann::ordered_json::parse(report::ikJson(r));
  EXPECT_TRUE(j["solutions"].empty());
  EXPECT_EQ(j["property"], "spherical wrist");
  std::string keys;
  for (const auto& [k, v] : j.items()) keys += k + " ";
  EXPECT_EQ(keys, "model robot base tip solver joint_names target error_code message property solutions ");
}

}  // namespace
}  // namespace kuka_kdl
