// kuka-kdl weld on your own arm: --cell, --base/--tip, --home/--deg, the joint-space program instead of KRL,
// the placement grid as options and the nearest rejection, each bad input named with exit code 2.
#include "cli/cli_runner.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

namespace kuka_kdl {
namespace {

namespace fs = std::filesystem;

using RunResult = test::ShellRun;
using test::slurp;

class CliWeldAnyArm : public test::ShellCliTest {
 protected:
  static std::string cell(const std::string& name) { return test::dataPath("third_party/weld/" + name); }
  static std::string arm(const std::string& name) { return test::dataPath("third_party/" + name); }
};

// The paper's program on three arms of three vendors: solved, timed, plotted and viewed, with the joint-space
// program in place of KRL.
TEST_F(CliWeldAnyArm, ThreeVendorsSolvedPlottedAndViewed) {
  const std::pair<const char*, std::string> arms[] = {
      {"fanuc_m10ia.cell", arm("collision/fanuc_m10ia/fanuc_m10ia.urdf")},
      {"abb_irb2400.cell", arm("abb_irb2400.urdf")},
      {"staubli_tx2_90xl.cell", arm("staubli_tx2_90xl.urdf")}};
  for (const auto& [file, urdf] : arms) {
    SCOPED_TRACE(file);
    const fs::path out = dir_ / file;
    const RunResult r = run("weld --cell " + cell(file) + " --dt 0.05 --out " + out.string());
    ASSERT_EQ(r.code, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("Limits: all respected along the path"), std::string::npos);
    EXPECT_NE(r.out.find("none in collision"), std::string::npos);
    for (const char* f :
         {"weld_path.csv", "weld_program.csv", "weld_program.json", "summary.txt", "summary.json", "weld_cell.html",
          "weld_joints.png", "weld_speeds.png", "weld_torques.png", "weld_tool_path.png"})
      EXPECT_TRUE(fs::exists(out / f)) << f;
    EXPECT_FALSE(fs::exists(out / "weld_paper.src"));  // not a KUKA arm: no KRL
    const auto program = nlohmann::json::parse(slurp(out / "weld_program.json"));
    EXPECT_EQ(program["stops"].size(), 13u);
    EXPECT_EQ(program["units"]["q"], "deg");
    const auto summary = nlohmann::json::parse(slurp(out / "summary.json"));
    EXPECT_EQ(summary["outcome"], "ok");
    EXPECT_EQ(summary["home_deg"].size(), 6u);
    // kuka-kdl view of the folder, as a user looks at it.
    const RunResult v = run("view " + urdf + " --weld " + out.string() + " --out " + (out / "again.html").string());
    EXPECT_EQ(v.code, 0) << v.err;
  }
}

TEST_F(CliWeldAnyArm, KrlIsRefusedWithTheReason) {
  const RunResult r =
      run("weld --cell " + cell("abb_irb2400.cell") + " --krl-name seam --out " + (dir_ / "x").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--krl-name: KRL is written for KUKA arms only (their joint values are the controller's axis "
                       "angles): joint 'joint_1' turns about (0, 0, 1) in the zero pose, KUKA's A1 about (0, 0, -1)"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "x"));
}

TEST_F(CliWeldAnyArm, HomeAndChainEndsAsOptions) {
  const std::string fanuc = arm("fanuc_m10ia.urdf");
  RunResult r = run("weld --robot " + fanuc + " --home 0,-100,0,0,0,0 --deg");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--home: HOME puts joint 'joint_2' at -100.0 deg, 10 deg below its range [-90.0, 159.9] deg"),
            std::string::npos)
      << r.err;
  r = run("weld --robot " + fanuc + " --home 0,0,0");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--home: 3 values"), std::string::npos) << r.err;
  // Radians without --deg; the summary names the HOME it ran with.
  r = run("weld --robot " + fanuc + " --home 0,0,0,0,-1.5707963267948966,0 --no-collisions");
  EXPECT_LE(r.code, 1) << r.err;
  EXPECT_NE(r.out.find("HOME:           0.00 0.00 0.00 0.00 -90.00 0.00 deg"), std::string::npos) << r.out;
  r = run("weld --robot " + arm("abb_irb2400.urdf") + " --tip nosuch");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("'nosuch'"), std::string::npos) << r.err;
  r = run("weld --robot " + arm("abb_irb2400.urdf") + " --no-collisions");  // no flange: the chain ends at tool0
  EXPECT_NE(r.out.find("base_link -> tool0 + torch TCP"), std::string::npos) << r.out;
}

TEST_F(CliWeldAnyArm, BadCellFilesAreNamed) {
  const fs::path bad = dir_ / "bad.cell";
  std::ofstream(bad) << "robot: " << arm("fanuc_m10ia.urdf") << "\nhome: 0 0 0 0 0\n";
  RunResult r = run("weld --cell " + bad.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find(bad.string() + ":2: home: 5 values for the 6 joints of base_link -> flange"), std::string::npos)
      << r.err;
  std::ofstream(bad) << "robot: kr16ks\npoint 1 ptp start\n";
  r = run("weld --cell " + bad.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find(":2: a cell file has no points"), std::string::npos) << r.err;
  std::ofstream(bad) << "home: 0 -100 0 0 0 0\n";
  r = run("weld --robot " + arm("fanuc_m10ia.urdf") + " --cell " + bad.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find(bad.string() + ":1: HOME puts joint 'joint_2' at -100.0 deg"), std::string::npos) << r.err;
  EXPECT_EQ(run("weld --cell /no/such.cell").code, 2);
}

TEST_F(CliWeldAnyArm, PlacementGridOptionsAndTheNearestRejection) {
  RunResult r =
      run("weld --search-placement --threads 1 --grid-x 750,750 --grid-y=-1750,-1750 --grid-z=-850,-850 "
          "--grid-a 45,45");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("best placement: --placement 750,-1750,-850,45,0,0"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("(X 750..750, Y -1750..-1750, Z -850..-850 mm"), std::string::npos) << r.err;
  r =
      run("weld --search-placement --threads 1 --grid-x 4000,4100 --grid-step 100 --grid-y=-1750,-1750 "
          "--grid-z=-850,-850 --grid-a 45,45");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find("rejected: 2 out of reach"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  nearest: --placement 4000,-1750,-850,45,0,0 (out of reach): point 1 (line"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(run("weld --grid-x 1,2").code, 2);  // not without --search-placement
  r = run("weld --search-placement --grid-x 2,1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--grid-x: expected MIN,MAX with MIN <= MAX, found '2,1'"), std::string::npos) << r.err;
  EXPECT_EQ(run("weld --search-placement --grid-step 0").code, 2);
  EXPECT_EQ(run("weld --search-placement --max-reach-ratio 1.5").code, 2);
}

}  // namespace
}  // namespace kuka_kdl
