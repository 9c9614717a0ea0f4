// The kuka-kdl command line: output formats and exit codes (0 valid, 1 findings, 2 usage or I/O).
#include "cli_runner.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace kuka_kdl {
namespace {

namespace fs = std::filesystem;

using RunResult = test::ShellRun;
using test::slurp;

class Cli : public test::ShellCliTest {};

TEST_F(Cli, FkJsonAtHome) {
  const RunResult r = run("fk " + test::urdfPath("kr16ks.urdf") + " --joints 0,-90,90,0,0,0 --deg --tip flange --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["position"][0].get<double>(), 1.088, 1e-12);
  EXPECT_NEAR(j["position"][2].get<double>(), 1.320, 1e-12);
  EXPECT_NEAR(j["frame"][0][3].get<double>(), 1.088, 1e-12);
  EXPECT_EQ(j["frame"].size(), 4u);
  EXPECT_EQ(j["frame"][3], nlohmann::json({0.0, 0.0, 0.0, 1.0}));
  EXPECT_NEAR(j["kuka_xyzabc"]["x"].get<double>(), 1088, 1e-9);
  EXPECT_NEAR(j["kuka_xyzabc"]["b"].get<double>(), 0, 1e-9);
  EXPECT_EQ(j["in_limits"], true);
  EXPECT_NEAR(j["q"][1].get<double>(), -M_PI / 2, 1e-15);
}

TEST_F(Cli, FkTextAndBuiltInModelNames) {
  const RunResult r = run("fk kr6 -q 0,0,0,0,0,0");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("KUKA"), std::string::npos);
  EXPECT_NE(r.out.find("quaternion"), std::string::npos);
  EXPECT_NE(r.out.find("1.725000"), std::string::npos) << r.out;  // tool0 = flange position
}

TEST_F(Cli, FkOutsideLimitsWarnsOnStderr) {
  const RunResult r = run("fk kr16ks -q 0,60,0,0,0,0 --deg --json");
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(nlohmann::json::parse(r.out)["in_limits"], false);
  EXPECT_NE(r.err.find("joint 'a2' is outside its limits"), std::string::npos) << r.err;
}

TEST_F(Cli, FkUsageErrors) {
  RunResult r = run("fk kr16ks -q 0,0,0");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--joints: 3 values given"), std::string::npos) << r.err;
  r = run("fk kr16ks -q 0,x,0,0,0,0");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("'x' is not a finite number"), std::string::npos) << r.err;
  r = run("fk /no/such.urdf -q 0,0,0,0,0,0");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("/no/such.urdf"), std::string::npos) << r.err;
  r = run("fk kr16ks -q 0,0,0,0,0,0 --tip nowhere");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("link 'nowhere'"), std::string::npos) << r.err;
  EXPECT_EQ(run("fk").code, 2);
  EXPECT_EQ(run("frobnicate").code, 2);
}

TEST_F(Cli, ValidateExitCodes) {
  EXPECT_EQ(run("validate kr16ks").code, 0);
  EXPECT_EQ(run("validate kr6 --strict").code, 0);
  const fs::path bad = dir_ / "bad.urdf";
  std::ofstream(bad) << R"(<robot name="b"><link name="base_link"/><link name="tool0"><inertial><mass value="-1"/>
    <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
    <joint name="j" type="revolute"><parent link="base_link"/><child link="tool0"/><axis xyz="0 0 1"/>
    <limit lower="1" upper="0" velocity="1" effort="1"/></joint></robot>)";
  const RunResult r = run("validate " + bad.string());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find("[limits.order] joint 'j'"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("[inertia.mass_negative] link 'tool0'"), std::string::npos) << r.out;
  EXPECT_EQ(run("validate /no/such.urdf").code, 2);
  EXPECT_EQ(run("validate").code, 2);
}

TEST_F(Cli, ValidateJsonFromStdin) {
  const RunResult r = run("validate - --json", slurp(test::urdfPath("kr6.urdf")));
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["source"], "-");
  EXPECT_EQ(j["robot"], "kr6");
  EXPECT_EQ(j["valid"], true);
  const RunResult broken = run("validate - --json", "<robot name=");
  EXPECT_EQ(broken.code, 1);
  EXPECT_EQ(nlohmann::json::parse(broken.out)["findings"][0]["code"], "load.xml");
}

TEST_F(Cli, IkJsonAllBranchesAtAKukaPose) {
  // HOME with A5 = +30 deg: the flange at X 1088 − ..., as fk prints it; ik must find HOME's branch.
  const RunResult fk = run("fk kr16ks -q 0,-90,90,0,30,0 --deg --tip flange --json");
  ASSERT_EQ(fk.code, 0);
  const auto k = nlohmann::json::parse(fk.out)["kuka_xyzabc"];
  char pose[256];
  std::snprintf(pose, sizeof pose, "%.12f,%.12f,%.12f,%.12f,%.12f,%.12f", k["x"].get<double>(), k["y"].get<double>(),
                k["z"].get<double>(), k["a"].get<double>(), k["b"].get<double>(), k["c"].get<double>());
  const RunResult r = run(std::string("ik kr16ks --tip flange --all --json --pose ") + pose);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["error_code"], 0);
  EXPECT_GE(j["solutions"].size(), 4u);
  bool home = false;
  for (const auto& s : j["solutions"]) {
    ASSERT_EQ(s["q"].size(), 6u);
    if (std::abs(s["q"][1].get<double>() + M_PI / 2) < 1e-9 && std::abs(s["q"][2].get<double>() - M_PI / 2) < 1e-9 &&
        std::abs(s["q"][4].get<double>() - M_PI / 6) < 1e-9) {
      home = true;
      EXPECT_EQ(s["status"], 2);
      EXPECT_EQ(s["turn"], 2);
      EXPECT_EQ(s["in_limits"], true);
    }
  }
  EXPECT_TRUE(home);
  // The same through KUKA's Status and Turn, and through the 4x4 frame.
  const RunResult st = run(std::string("ik kr16ks --tip flange --status 2 --turn 2 --json --pose ") + pose);
  ASSERT_EQ(st.code, 0) << st.err;
  EXPECT_NEAR(nlohmann::json::parse(st.out)["solutions"][0]["q"][4].get<double>(), M_PI / 6, 1e-9);
  std::string frame;
  const auto fk_json = nlohmann::json::parse(fk.out);
  for (const auto& row : fk_json["frame"])
    for (const auto& v : row) {
      char buf[40];
      std::snprintf(buf, sizeof buf, "%s%.15g", frame.empty() ? "" : ",", v.get<double>());
      frame += buf;
    }
  const RunResult fr = run("ik kr16ks --tip flange --json --seed 0,-80,80,0,20,0 --deg --frame " + frame);
  ASSERT_EQ(fr.code, 0) << fr.err << " (frame " << frame << ")";
  EXPECT_NEAR(nlohmann::json::parse(fr.out)["solutions"][0]["q"][2].get<double>(), M_PI / 2, 1e-9);
}

TEST_F(Cli, IkNumericSolversAndFailures) {
  const RunResult nr = run("ik kr6 --solver kdl-nr-jl --xyz-rpy 1.0,0.2,1.2,0,1.2,0 --seed 0,-1.4,1.4,0,0.3,0 --json");
  ASSERT_EQ(nr.code, 0) << nr.err << nr.out;
  EXPECT_EQ(nlohmann::json::parse(nr.out)["solutions"].size(), 1u);
  const RunResult far = run("ik kr6 --xyz-rpy 4,0,0,0,0,0 --json");
  EXPECT_EQ(far.code, 1);
  const auto j = nlohmann::json::parse(far.out);
  EXPECT_EQ(j["error_code"], -101);
  EXPECT_TRUE(j["solutions"].empty());
  EXPECT_FALSE(j["message"].get<std::string>().empty());
  EXPECT_EQ(run("ik kr6").code, 2);                                                 // no target
  EXPECT_EQ(run("ik kr6 --pose 1,2,3 ").code, 2);                                   // 3 values
  EXPECT_EQ(run("ik kr6 --pose 1000,0,1000,0,0,0 --xyz-rpy 1,0,1,0,0,0").code, 2);  // two targets
  EXPECT_EQ(run("ik kr6 --frame 1,0,0,0,0,2,0,0,0,0,1,0,0,0,0,1").code, 2);         // not a rotation
  EXPECT_EQ(run("ik kr6 --pose 1000,0,1000,0,0,0 --solver ikfast").code, 2);
  EXPECT_EQ(run("ik kr6 --pose 1000,0,1000,0,0,0 --solver kdl-lma --all").code, 2);
  EXPECT_EQ(run("ik kr6 --pose 1000,0,1000,0,0,0 --seed 1,2").code, 2);
  EXPECT_EQ(run("ik kr6 --pose 1000,0,1000,0,0,0 --status 258 --turn 2").code, 2);  // S has 3 bits
  EXPECT_EQ(run("ik kr6 --pose 1000,0,1000,0,0,0 --status 2").code, 2);             // without --turn
}

TEST_F(Cli, DynamicsJsonAgreesBetweenRneAndLagrangeEuler) {
  const RunResult r = run(
      "dynamics kr6 --joints 0.1,-1.2,1.4,0.3,0.6,-0.2 --qd 0.5,-0.4,0.3,1,1,1 --qdd 1,2,3,4,5,6 --payload 6 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["tau_rne"].size(), 6u);
  ASSERT_EQ(j["tau_lagrange"].size(), 6u);
  EXPECT_LT(j["max_rel_diff"].get<double>(), 1e-10);
  EXPECT_EQ(j["mass_matrix"].size(), 6u);
  EXPECT_EQ(j["mass_matrix"][0].size(), 6u);
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(j["gravity"][i].get<double>(), j["kdl"]["gravity"][i].get<double>(), 1e-9);
    EXPECT_NEAR(j["coriolis"][i].get<double>(), j["kdl"]["coriolis"][i].get<double>(), 1e-9);
  }
  EXPECT_EQ(run("dynamics kr6").code, 2);
  EXPECT_EQ(run("dynamics kr6 --joints 1,2,3").code, 2);
  EXPECT_EQ(run("dynamics kr6 --joints 0,0,0,0,0,0 --payload -3").code, 2);
  EXPECT_EQ(run("dynamics kr6 --joints 0,0,0,0,0,0 --payload-cog 1,2").code, 2);
}

TEST_F(Cli, TrajectoryWritesCsvSummaryAndPlots) {
  const fs::path out = dir_ / "traj";
  const RunResult r = run("trajectory kr6 --speed 0.5 --dt 0.004 --json --plot --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_LT(j["max_rel_diff_rne_lagrange"].get<double>(), 1e-10);
  EXPECT_EQ(j["max_abs_tau"].size(), 6u);
  EXPECT_EQ(j["chapter"]["max_torque_nm"], 1250);
  EXPECT_GT(j["ours"]["max_torque_nm"].get<double>(), 100);
  for (const char* f : {"trajectory.csv", "summary.json", "summary.txt", "q.png", "qd.png", "qdd.png", "tau.png",
                        "path_and_control.png"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  const std::string csv = slurp(out / "trajectory.csv");
  EXPECT_EQ(csv.substr(0, 12), "t,x,y,z,q_a1");
  EXPECT_GT(std::count(csv.begin(), csv.end(), '\n'), 700);
  const RunResult bad = run("trajectory kr6 --to 3,0,1 --out " + (dir_ / "bad").string());
  EXPECT_EQ(bad.code, 1);
  EXPECT_NE(bad.err.find("out of reach"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(dir_ / "bad" / "trajectory.csv"));
  EXPECT_EQ(run("trajectory kr6 --speed 0").code, 2);
  EXPECT_EQ(run("trajectory kr6 --speed inf").code, 2);
  EXPECT_EQ(run("trajectory kr6 --dt 1e-12 --out " + (dir_ / "many").string()).code, 1);  // 10^12 samples
  // An output folder with a quote in its name reaches the plot script intact.
  const fs::path odd = dir_ / "it's here";
  EXPECT_EQ(run("trajectory kr6 --speed 1 --dt 0.01 --plot --out \"" + odd.string() + "\"").code, 0);
  EXPECT_TRUE(fs::exists(odd / "tau.png"));
}

TEST_F(Cli, WeldDefaultRunsThePaperProgramAsJson) {
  const RunResult r = run("weld --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["ok"], true);
  EXPECT_EQ(j["robot"], "kr16ks");
  ASSERT_EQ(j["points"].size(), 11u);
  for (int k = 0; k < 11; ++k) {
    const auto& p = j["points"][k];
    SCOPED_TRACE("point " + std::to_string(k + 1));
    EXPECT_EQ(p["index"], k + 1);
    EXPECT_EQ(p["frame"].size(), 16u);
    EXPECT_EQ(p["paper_frame"].size(), 16u);
    EXPECT_EQ(p["q"].size(), 6u);
    // Points 1-5 are right in the paper; from point 6 on the printed frames are wrong.
    EXPECT_EQ(p["errata"].is_null(), k < 5);
    EXPECT_EQ(p["max_abs_diff"].get<double>() <= 1.5e-4, k < 5);
    EXPECT_EQ(p["status"], j["status"]);
  }
  EXPECT_NEAR(j["points"][1]["frame"][7].get<double>(), 1 + 0.17 * std::sin(50 * M_PI / 180), 1e-12);  // Eq. 9 p_y
  EXPECT_TRUE(j["violations"].empty());
  // The text report prints both matrices and the errata.
  const RunResult t = run("weld --robot kr16ks");
  ASSERT_EQ(t.code, 0) << t.err;
  EXPECT_NE(t.out.find("Errata: 6 of 11 printed frames are wrong"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("Limits: all respected"), std::string::npos);
}

TEST_F(Cli, WeldOutWritesPathSummaryPlotsAndKrl) {
  const fs::path out = dir_ / "weld";
  const RunResult r = run("weld --dt 0.05 --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f :
       {"weld_path.csv", "summary.txt", "summary.json", "weld_paper.src", "weld_paper.dat", "weld_joints.png",
        "weld_speeds.png", "weld_torques.png", "weld_tool_path.png", "weld_cell.html"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  EXPECT_EQ(slurp(out / "weld_cell.html").substr(0, 15), "<!DOCTYPE html>");  // kuka-kdl view's page, tests/view
  const std::string csv = slurp(out / "weld_path.csv");
  EXPECT_EQ(csv.substr(0, 40), "t,segment,from,to,motion,x,y,z,q_a1,q_a2");
  EXPECT_NE(slurp(out / "weld_paper.dat").find("DECL E6POS XP11={"), std::string::npos);
  EXPECT_EQ(slurp(out / "summary.txt"), r.out.substr(0, r.out.find("\nwritten:")));
  // A program from stdin, with another KRL name and no plots.
  const fs::path out2 = dir_ / "weld2";
  const RunResult s = run("weld - --no-plot --krl-name seam --out " + out2.string(),
                          "point 1 ptp start x=0 y=1 z=1.3\npoint 2 lin cartesian x=-0.1\n");
  ASSERT_EQ(s.code, 0) << s.err;
  EXPECT_TRUE(fs::exists(out2 / "seam.src"));
  EXPECT_FALSE(fs::exists(out2 / "weld_joints.png"));
}

TEST_F(Cli, WeldErrorsNameTheLineAndLeaveNoFiles) {
  std::ofstream(dir_ / "bad.weld") << "point 1 ptp start x=0\npoint 2 lin cartesian q=1\n";
  RunResult r = run("weld " + (dir_ / "bad.weld").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("bad.weld:2: a cartesian move has no parameter 'q'"), std::string::npos) << r.err;
  EXPECT_EQ(run("weld /nonexistent.weld").code, 2);
  EXPECT_EQ(run("weld --placement 1,2,3").code, 2);
  EXPECT_EQ(run("weld --robot nosuchrobot").code, 2);
  r = run("weld --dt 0");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("kuka-kdl weld: --dt must be in (0, 1] s\n"), std::string::npos) << r.err;
  EXPECT_EQ(run("weld --status 9").code, 2);
  const fs::path out = dir_ / "none";
  r = run("weld --krl-name 9lives --out " + out.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--krl-name '9lives': use letters, digits and '_', start with a letter, at most 24 characters"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(!fs::exists(out) || fs::is_empty(out));
  EXPECT_NE(run("weld --payload -3").err.find("kuka-kdl weld: --payload must be a finite mass >= 0 (kg)"),
            std::string::npos);
  r = run("weld --ptp-override 0.001");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("kuka-kdl weld: --ptp-override must be in [0.01, 1] (KUKA $VEL_AXIS 1 to 100 %)"),
            std::string::npos)
      << r.err;
  // A failed run into a folder leaves the earlier run's complete set there, and says so.
  const fs::path reuse = dir_ / "reuse";
  ASSERT_EQ(run("weld --no-plot --dt 0.05 --out " + reuse.string()).code, 0);
  const std::string dat = slurp(reuse / "weld_paper.dat"), csv = slurp(reuse / "weld_path.csv");
  ASSERT_FALSE(dat.empty());
  r = run("weld --no-plot --placement 3000,0,0,0,0,0 --out " + reuse.string());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("left as it was"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(reuse / "weld_paper.dat"), dat);
  EXPECT_EQ(slurp(reuse / "weld_path.csv"), csv);
  // A rerun replaces the whole set: no plot of an earlier run stays beside a run without plots.
  ASSERT_EQ(run("weld --dt 0.05 --out " + reuse.string()).code, 0);
  ASSERT_TRUE(fs::exists(reuse / "weld_joints.png"));
  ASSERT_EQ(run("weld --no-plot --dt 0.05 --krl-name other --out " + reuse.string()).code, 0);
  EXPECT_FALSE(fs::exists(reuse / "weld_joints.png"));
  EXPECT_FALSE(fs::exists(reuse / "weld_paper.dat"));
  EXPECT_TRUE(fs::exists(reuse / "other.dat"));
  // Out of reach: a finding (exit 1), named, and the summary says so.
  r = run("weld --placement 3000,0,0,0,0,0 --json");
  EXPECT_EQ(r.code, 1);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["ok"], false);
  EXPECT_NE(j["message"].get<std::string>().find("point 1"), std::string::npos);
  EXPECT_EQ(j["points"].size(), 11u);  // every frame and erratum is still reported
  EXPECT_TRUE(j["points"][10]["q"].is_null());
  EXPECT_FALSE(j["points"][10]["errata"].is_null());
}

TEST_F(Cli, InertiaCheckAndWrite) {
  EXPECT_EQ(run("inertia kr16ks --check").code, 0);
  // A copy whose solid model changed: --check finds it, --write mends it, --check is then clean.
  fs::create_directories(dir_ / "solids");
  fs::copy_file(test::urdfPath("kr16ks.urdf"), dir_ / "r.urdf");
  std::string solids = slurp(test::urdfPath("solids/kr16ks.json"));
  const std::size_t at = solids.find("\"mass\": 20.0");
  ASSERT_NE(at, std::string::npos);
  solids.replace(at, 12, "\"mass\": 21.0");
  std::ofstream(dir_ / "solids" / "r.json") << solids;
  const fs::path urdf = dir_ / "r.urdf";
  RunResult r = run("inertia " + urdf.string() + " --check");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("link 'link_4'"), std::string::npos) << r.err;
  EXPECT_EQ(run("inertia " + urdf.string() + " --write").code, 0);
  EXPECT_EQ(run("inertia " + urdf.string() + " --check").code, 0);
  EXPECT_NE(slurp(urdf).find("<mass value=\"21\"/>"), std::string::npos);
}

TEST_F(Cli, InertiaWriteLeavesNoPartialFileOnError) {
  fs::create_directories(dir_ / "solids");
  fs::copy_file(test::urdfPath("kr6.urdf"), dir_ / "r.urdf");
  std::ofstream(dir_ / "solids" / "r.json") << "{ \"model\": \"r\", \"links\": [";  // truncated
  const std::string before = slurp(dir_ / "r.urdf");
  const RunResult r = run("inertia " + (dir_ / "r.urdf").string() + " --write");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("r.json: not valid JSON"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(dir_ / "r.urdf"), before);
  for (const auto& e : fs::directory_iterator(dir_))
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
}

}  // namespace
}  // namespace kuka_kdl
