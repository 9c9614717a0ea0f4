// kuka-kdl view on the command line: exit codes, messages, no partial file; kuka-kdl weld --out's
// weld_cell.html with and without three.js. The pages themselves: test_view_browser.py.
#include "cli/cli_runner.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace {

namespace fs = std::filesystem;
using kuka_kdl::test::CliResult;
using kuka_kdl::test::CliRun;
using kuka_kdl::test::runCli;
using kuka_kdl::test::slurp;

class CliView : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("kuka_kdl_cli_view_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  CliResult run(std::vector<std::string> args, std::vector<std::string> env = {}) const {
    CliRun r;
    r.args = std::move(args);
    r.env = std::move(env);
    r.out_dir = dir_.string();
    r.timeout = 120;
    return runCli(r);
  }
  fs::path dir_;
};

TEST_F(CliView, WritesOnePageWithEverythingInlined) {
  const std::string out = (dir_ / "kr6.html").string();
  const CliResult r = run({"view", "kr6", "--joints", "0,-90,90,0,45,0", "--deg", "--out", out});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("written: " + out, 0), 0u) << r.out;
  const std::string page = slurp(out);
  EXPECT_EQ(page.substr(0, 15), "<!DOCTYPE html>");
  EXPECT_NE(page.find("OrbitControls"), std::string::npos);
  EXPECT_NE(page.find("REVISION"), std::string::npos);  // three.js itself
  EXPECT_EQ(page.find("<script src"), std::string::npos);
}

TEST_F(CliView, UsageAndInputErrorsExit2AndWriteNothing) {
  const std::string out = (dir_ / "p.html").string();
  CliResult r = run({"view", "kr16ks", "--out", out}, {"KUKA_KDL_THREE_DIR=/nonexistent/three"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("/nonexistent/three/three.min.js"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("libjs-three"), std::string::npos) << r.err;
  r = run({"view", "kr16ks", "--out", (dir_ / "p.txt").string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("ending in .html"), std::string::npos) << r.err;
  r = run({"view", "kr16ks", "--weld", (dir_ / "nothing").string(), "--out", out});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("summary.json"), std::string::npos) << r.err;
  r = run({"view", "kr16ks", "--joints", "1,2", "--out", out});
  EXPECT_EQ(r.code, 2);
  r = run({"view", "kr16ks", "--weld", "a", "--trajectory", "b", "--out", out});
  EXPECT_EQ(r.code, 2);
  r = run({"view", "nosuchrobot", "--out", out});
  EXPECT_EQ(r.code, 2);
  r = run({"view", "-", "--validate", "--out", out});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("not '-'"), std::string::npos) << r.err;
  // A weld folder with a broken CSV: the file and line named.
  fs::create_directories(dir_ / "w");
  std::ofstream(dir_ / "w" / "summary.json") << R"({"placement": {"x": 0, "y": 0, "z": 0, "a": 0, "b": 0, "c": 0},
    "tool": {"x": 0, "y": 0, "z": 0, "a": 0, "b": 0, "c": 0}, "points": []})";
  std::ofstream(dir_ / "w" / "weld_path.csv") << "t,x,y,z,q_a1\n0,1,2\n";
  r = run({"view", "kr16ks", "--weld", (dir_ / "w").string(), "--out", out});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("weld_path.csv: line 2: 3 fields, the header has 5"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(CliView, ValidatorErrorsExit1WithThePageWritten) {
  const std::string out = (dir_ / "v.html").string();
  CliResult r =
      run({"view", KUKA_KDL_TEST_DATA_DIR "/kr16ks_view_defects.urdf", "--validate", "--states", "100", "--out", out});
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.out.find("validator: INVALID"), std::string::npos) << r.out;
  EXPECT_NE(slurp(out).find("inertia.triangle"), std::string::npos);
  r = run({"view", "kr16ks", "--validate", "--states", "100", "--out", out});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("validator: valid"), std::string::npos) << r.out;
}

TEST_F(CliView, WeldWritesTheCellPageOrSaysWhyNot) {
  CliResult r = run({"weld", "--no-plot", "--dt", "0.05", "--out", (dir_ / "w").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string page = slurp(dir_ / "w" / "weld_cell.html");
  EXPECT_NE(page.find("\"kind\":\"weld\""), std::string::npos);
  // The same page as kuka-kdl view --weld of that folder.
  r = run({"view", "kr16ks", "--weld", (dir_ / "w").string(), "--out", (dir_ / "v.html").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(slurp(dir_ / "v.html"), page);
  // Without three.js the job still succeeds, without the page, and says so.
  r = run({"weld", "--no-plot", "--dt", "0.05", "--out", (dir_ / "w2").string()}, {"KUKA_KDL_THREE_DIR=/nonexistent"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("weld_cell.html not written"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "w2" / "weld_cell.html"));
  EXPECT_TRUE(fs::exists(dir_ / "w2" / "weld_path.csv"));
}

TEST_F(CliView, TrajectoryWritesItsPageAsViewDoes) {
  CliResult r = run({"trajectory", "kr6", "--speed", "1", "--dt", "0.01", "--out", (dir_ / "t").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string page = slurp(dir_ / "t" / "trajectory.html");
  EXPECT_NE(page.find("\"kind\":\"trajectory\""), std::string::npos);
  r = run({"view", "kr6", "--trajectory", (dir_ / "t").string(), "--out", (dir_ / "v.html").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(slurp(dir_ / "v.html"), page);
}

}  // namespace
