// kuka-kdl collisions: one state (text, JSON, exit codes), the matrix written as SRDF and read back, and bad
// input (a missing mesh, an SRDF naming an unknown link) with exit 2 and nothing written.
#include "cli_runner.hpp"
#include "support/test_support.hpp"

#include <kuka_kdl/collision/collision_model.hpp>
#include <kuka_kdl/core/constants.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace kuka_kdl {
namespace {

namespace fs = std::filesystem;

class CliCollisions : public test::ShellCliTest {};

TEST_F(CliCollisions, HomeIsFreeAndTheDistanceIsTheLibrarys) {
  const test::ShellRun r = run("collisions kr16ks -q 0,-90,90,0,0,0 --deg --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["robot"], "kr16ks");
  EXPECT_FALSE(j["in_collision"].get<bool>());
  EXPECT_EQ(j["acm"]["source"], "adjacent links");
  EXPECT_EQ(j["pairs_checked"], 15);
  const collision::CollisionModel m =
      collision::CollisionModel::fromModel(RobotModel::fromFile(test::urdfPath("kr16ks.urdf")));
  KDL::JntArray q(6);
  q(1) = -core::kPi / 2;
  q(2) = core::kPi / 2;
  const collision::StateCheck s = m.check(q, collision::adjacentPairs(m));
  EXPECT_DOUBLE_EQ(j["min_distance"].get<double>(), s.min_distance);
  EXPECT_EQ(j["closest"]["group_a"], s.closest->group_a);
}

TEST_F(CliCollisions, AForearmFoldedIntoTheBaseIsFoundWithItsPair) {
  // A2 = 30 deg, A3 = 120 deg folds the wrist (link_4) back into the base casting of the shelf arm.
  const test::ShellRun r = run("collisions kr16ks -q 0,30,120,0,0,0 --deg");
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.out.find("in_collision: yes\nfirst collision: base - link_4"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("penetration depth"), std::string::npos) << r.out;
}

TEST_F(CliCollisions, TheMatrixIsWrittenAsSrdfAndReadBack) {
  const fs::path srdf = dir_ / "kr16ks.srdf";
  test::ShellRun r = run("collisions kr16ks --samples 500 --srdf " + srdf.string() + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("wrote " + srdf.string()), std::string::npos);
  const std::string text = test::slurp(srdf);
  EXPECT_NE(text.find(R"(<disable_collisions link1="link_5" link2="link_6" reason="Adjacent" />)"), std::string::npos);
  const nlohmann::json computed = nlohmann::json::parse(r.out);
  r = run("collisions kr16ks --acm " + srdf.string() + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json read = nlohmann::json::parse(r.out);
  EXPECT_EQ(read["acm"]["disabled"], computed["acm"]["disabled"]);
  EXPECT_EQ(read["pairs_checked"], computed["pairs_checked"]);
  EXPECT_EQ(read["min_distance"], computed["min_distance"]);
}

TEST_F(CliCollisions, BadInputIsExit2WithTheElementAndNothingWritten) {
  std::ofstream(dir_ / "bad.srdf")
      << "<robot name=\"kr16ks\">\n  <disable_collisions link1=\"link_1\" link2=\"arm\"/>\n</robot>\n";
  test::ShellRun r = run("collisions kr16ks --acm " + (dir_ / "bad.srdf").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("bad.srdf: <disable_collisions> (line 2): 'arm' is not a link of robot 'kr16ks'"),
            std::string::npos)
      << r.err;
  std::ofstream(dir_ / "m.urdf") << R"(<robot name="m"><link name="a"><collision><geometry><mesh filename="gone.stl"/>)"
                                    R"(</geometry></collision></link></robot>)";
  r = run("collisions " + (dir_ / "m.urdf").string() + " --srdf " + (dir_ / "out.srdf").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("link 'a' <collision> 1: mesh 'gone.stl' is not found beside the URDF"), std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "out.srdf"));
  // A zero-size box and a NaN in a collision origin (urdfdom would leave that <collision> out): named, exit 2.
  std::ofstream(dir_ / "zero.urdf") << R"(<robot name="z"><link name="a"><collision><geometry><box size="0 0.1 0.1"/>)"
                                       R"(</geometry></collision></link></robot>)";
  r = run("collisions " + (dir_ / "zero.urdf").string() + " --srdf " + (dir_ / "out.srdf").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("link 'a' <collision> 1: box size 0 0.1 0.1"), std::string::npos) << r.err;
  std::ofstream(dir_ / "nan.urdf") << R"(<robot name="n"><link name="a"><collision><origin xyz="nan 0 0"/>)"
                                      R"(<geometry><box size="0.1 0.1 0.1"/></geometry></collision></link></robot>)";
  r = run("collisions " + (dir_ / "nan.urdf").string() + " --srdf " + (dir_ / "out.srdf").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("link 'a': <origin xyz=\"nan 0 0\">: 'nan' is not a finite number"), std::string::npos) << r.err;
  r = run("weld --robot " + (dir_ / "nan.urdf").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_FALSE(fs::exists(dir_ / "out.srdf"));
  r = run("collisions kr16ks -q 0,0,0");
  EXPECT_EQ(r.code, 2);
  r = run("collisions kr16ks --acm a.srdf --srdf b.srdf");
  EXPECT_EQ(r.code, 2);
}

}  // namespace
}  // namespace kuka_kdl
