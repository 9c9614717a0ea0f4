// kuka-kdl reach: the files of --out (CSV, summary text and JSON, PNG slices), the summary against the
// geometry, threads, the progress bar, and the exit codes (0 done, 1 nothing reachable, 2 usage or I/O,
// with nothing written). Coarse grids keep every run well under a second of solving.
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace kuka_kdl {
namespace {

namespace fs = std::filesystem;

struct ReachRun {
  int code;
  std::string out, err;
};

std::string readAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

class CliReach : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("kuka_kdl_cli_reach_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  ReachRun run(const std::string& args) const {
    const fs::path out = dir_ / "stdout", err = dir_ / "stderr";
    const std::string cmd = "timeout 120 " + std::string(KUKA_KDL_CLI) + " reach " + args + " </dev/null >" +
                            out.string() + " 2>" + err.string();
    const int status = std::system(cmd.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, readAll(out), readAll(err)};
  }

  fs::path dir_;
};

const std::string kCoarse = " --resolution 0.25 --orientations 6 --turns 1";

std::size_t lines(const std::string& text) {
  std::size_t n = 0;
  for (char c : text) n += c == '\n';
  return n;
}

TEST_F(CliReach, WritesCsvSummaryAndSlices) {
  const fs::path out = dir_ / "map";
  const ReachRun r = run(test::urdfPath("kr16ks.urdf") + kCoarse + " --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"reach.csv", "summary.txt", "summary.json", "reach_xz.png", "reach_xy.png"}) {
    ASSERT_TRUE(fs::exists(out / f)) << f;
    EXPECT_GT(fs::file_size(out / f), 0u) << f;
  }
  EXPECT_EQ(readAll(out / "reach_xz.png").substr(1, 3), "PNG");
  EXPECT_EQ(readAll(out / "summary.txt") + "  written to " + out.string() + "/\n", r.out);
  const std::string csv = readAll(out / "reach.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "x,y,z,reached,fraction,manipulability");
  const auto j = nlohmann::json::parse(readAll(out / "summary.json"));
  EXPECT_EQ(lines(csv), j["voxels"].get<std::size_t>() + 1);
  EXPECT_EQ(j["orientations"].get<int>(), 6);
  EXPECT_EQ(j["targets"].get<std::size_t>(), 6 * j["candidates"].get<std::size_t>());
  EXPECT_GT(j["reachable"].get<std::size_t>(), 0u);
  EXPECT_NEAR(j["geometry"]["wrist_reach_m"].get<double>(), 1.611, 0.0005);  // KUKA's data sheet, KR 16
  EXPECT_LE(j["wrist_radius_m"][1].get<double>(), j["geometry"]["wrist_reach_m"].get<double>() + 1e-9);
  EXPECT_NEAR(j["xy_slice_z_m"].get<double>(), 0.640, 1e-9);  // the wrist centre at all axes 0
  EXPECT_EQ(j["tip"], "tool0");
  EXPECT_NE(r.err.find("targets solved in"), std::string::npos) << r.err;
}

TEST_F(CliReach, JsonThreadsAndNoPlot) {
  const std::string model = test::urdfPath("kr16ks.urdf");
  const fs::path a = dir_ / "a", b = dir_ / "b";
  const ReachRun one = run(model + kCoarse + " --threads 1 --no-plot --json --out " + a.string());
  ASSERT_EQ(one.code, 0) << one.err;
  const auto j = nlohmann::json::parse(one.out);
  EXPECT_EQ(j["threads"].get<int>(), 1);
  EXPECT_FALSE(fs::exists(a / "reach_xz.png"));
  const ReachRun two = run(model + kCoarse + " --threads 2 --no-plot --out " + b.string());
  ASSERT_EQ(two.code, 0) << two.err;
  EXPECT_EQ(readAll(a / "reach.csv"), readAll(b / "reach.csv"));
}

TEST_F(CliReach, CollisionsAreCheckedOnlyWhenAskedAndSaidEitherWay) {
  const std::string model = test::urdfPath("kr16ks.urdf");
  const ReachRun plain = run(model + kCoarse + " --no-plot --json --out " + (dir_ / "a").string());
  ASSERT_EQ(plain.code, 0) << plain.err;
  const ReachRun checked =
      run(model + kCoarse + " --collisions --floor -0.2 --no-plot --json --out " + (dir_ / "b").string());
  ASSERT_EQ(checked.code, 0) << checked.err;
  const auto a = nlohmann::json::parse(plain.out), b = nlohmann::json::parse(checked.out);
  EXPECT_FALSE(a["collisions"]["checked"].get<bool>());
  EXPECT_TRUE(b["collisions"]["checked"].get<bool>());
  EXPECT_EQ(b["collisions"]["objects"], nlohmann::json::array({"floor"}));
  EXPECT_GT(b["collisions"]["rejected_solutions"].get<long>(), 0);
  EXPECT_LT(b["reachable"].get<long>(), a["reachable"].get<long>());
  EXPECT_NE(readAll(dir_ / "b" / "summary.txt").find("collisions: checked"), std::string::npos);
  const ReachRun self =
      run(model + kCoarse + " --collisions --no-floor --no-plot --json --out " + (dir_ / "c").string());
  ASSERT_EQ(self.code, 0) << self.err;
  EXPECT_EQ(nlohmann::json::parse(self.out)["collisions"]["objects"], nlohmann::json::array());
  // --cell: a program file's objects and tool shapes are checked too; frame=workpiece ones are refused.
  std::ofstream(dir_ / "cell.weld") << "program: cell\npoint 1 ptp start x=0 y=0 z=0\nobject: wall box 0.2 4 4 x=1.0\n"
                                       "tool_shape: torch cylinder 0.02 0.3 x=0.15 b=90\n";
  const ReachRun cell = run(model + kCoarse + " --collisions --cell " + (dir_ / "cell.weld").string() +
                            " --no-plot --json --out " + (dir_ / "e").string());
  ASSERT_EQ(cell.code, 0) << cell.err;
  const auto e = nlohmann::json::parse(cell.out);
  EXPECT_EQ(e["collisions"]["objects"], nlohmann::json::array({"floor", "wall"}));
  EXPECT_GT(e["collisions"]["rejected_solutions"].get<long>(), b["collisions"]["rejected_solutions"].get<long>());
  std::ofstream(dir_ / "bad.weld")
      << "program: cell\npoint 1 ptp start x=0 y=0 z=0\nobject: wall box 1 1 1 frame=workpiece\n";
  const ReachRun bad = run(model + kCoarse + " --collisions --cell " + (dir_ / "bad.weld").string() +
                           " --no-plot --out " + (dir_ / "f").string());
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("bad.weld:3: object 'wall' is in frame=workpiece"), std::string::npos) << bad.err;
  EXPECT_EQ(run(model + kCoarse + " --floor -0.2 --no-plot --out " + (dir_ / "d").string()).code, 2);
  EXPECT_FALSE(fs::exists(dir_ / "d"));
}

TEST_F(CliReach, WristCentreFixedOrientationAndProgress) {
  const fs::path out = dir_ / "w";
  const ReachRun r =
      run("kr16ks --resolution 0.2 --wrist-centre --orientation 0,90,0 --tip flange --progress "
          "--no-plot --json --out " +
          out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["point"], "wrist_centre");
  EXPECT_EQ(j["orientations"].get<int>(), 1);
  EXPECT_EQ(j["reachable"], j["dexterous"]);  // one orientation: reached or not
  EXPECT_LE(j["point_radius_m"][1].get<double>(), j["geometry"]["wrist_reach_m"].get<double>() + 1e-9);
  EXPECT_NE(r.err.find("] 100 % ("), std::string::npos) << r.err;
}

TEST_F(CliReach, SliceHeightAndThePlotScriptsOwnErrors) {
  const fs::path out = dir_ / "z";
  const ReachRun r = run("kr16ks" + kCoarse + " --slice-z 1.25 --json --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["xy_slice_z_m"].get<double>(), 1.25);
  EXPECT_TRUE(fs::exists(out / "reach_xy.png"));
  // The script alone: a folder without the map is exit 2 with a message naming the file.
  fs::create_directories(dir_ / "empty");
  const std::string script = std::string(KUKA_KDL_SOURCE_DIR) + "/tools/scripts/plot_reach.py";
  const std::string cmd =
      "/usr/bin/python3 " + script + " " + (dir_ / "empty").string() + " 2>" + (dir_ / "script_err").string();
  const int status = std::system(cmd.c_str());
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 2);
  EXPECT_NE(readAll(dir_ / "script_err").find("reach.csv"), std::string::npos) << readAll(dir_ / "script_err");
}

TEST_F(CliReach, NothingReachableIsExitOne) {
  const fs::path out = dir_ / "far";
  const ReachRun r = run("kr16ks --resolution 0.05 --region 1.7,1.7,2.0,1.8,1.8,2.1 --no-plot --out " + out.string());
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("no voxel is reachable"), std::string::npos) << r.err;
}

TEST_F(CliReach, UsageErrorsAreExitTwoAndWriteNothing) {
  const fs::path out = dir_ / "none";
  const std::string o = " --no-plot --out " + out.string();
  const struct {
    std::string args, message;
  } cases[] = {
      {"kr16ks --resolution 0" + o, "--resolution"},
      {"kr16ks --resolution -1" + o, "--resolution"},
      {"kr16ks --resolution 0.001" + o, "--resolution: the grid would have"},
      {"kr16ks --orientations 0" + o, "--orientations"},
      {"kr16ks --orientation 1,2" + o, "--orientation: expected A,B,C"},
      {"kr16ks --orientation 0,0,0 --orientations 4" + o, "excludes"},
      {"kr16ks --region 1,2,3" + o, "--region: expected"},
      {"kr16ks --region 1,0,0,0,1,1" + o, "--region"},
      {"kr16ks --tip link_4" + o, "not OPW-class"},
      {"/nonexistent.urdf" + o, "nonexistent"},
      {"kr16ks --threads -1" + o, "--threads"},
  };
  for (const auto& c : cases) {
    const ReachRun r = run(c.args);
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_TRUE(!fs::exists(out) || fs::is_empty(out)) << c.args;
  }
}

TEST_F(CliReach, TooMuchWorkIsRefusedAtOnceAndMaxTargetsRaisesTheCap) {
  // Issue 23: 6.4e10 targets were accepted (hours). Refused before any work, exit 2, the estimate and the
  // option in the message; --max-targets below a small map's targets refuses it too, at its count runs it.
  const fs::path out = dir_ / "none";
  const ReachRun r = run("kr16ks --resolution 0.022 --orientations 32768 --turns 1 --no-plot --out " + out.string());
  // No clock: the work refused takes hours, and run() stops any run after 120 s (exit 124, not 2).
  EXPECT_EQ(r.code, 2) << r.err;
  for (const char* part :
       {"--max-targets: the map would solve 6.42e+10 IK targets", " h at ", " MB", "--max-targets N"})
    EXPECT_NE(r.err.find(part), std::string::npos) << part << " in: " << r.err;
  EXPECT_TRUE(!fs::exists(out) || fs::is_empty(out));
  const ReachRun small = run("kr16ks" + kCoarse + " --no-plot --json --out " + (dir_ / "a").string());
  ASSERT_EQ(small.code, 0) << small.err;
  const std::size_t targets = nlohmann::json::parse(small.out)["targets"].get<std::size_t>();
  EXPECT_EQ(run("kr16ks" + kCoarse + " --no-plot --max-targets " + std::to_string(targets - 1) + " --out " +
                (dir_ / "b").string())
                .code,
            2);
  EXPECT_EQ(run("kr16ks" + kCoarse + " --no-plot --max-targets " + std::to_string(targets) + " --out " +
                (dir_ / "c").string())
                .code,
            0);
  EXPECT_EQ(run("kr16ks --max-targets 0 --no-plot --out " + out.string()).code, 2);
}

TEST_F(CliReach, AFailedRunLeavesTheEarlierSetAndARerunReplacesIt) {
  const fs::path out = dir_ / "set";
  ASSERT_EQ(run("kr16ks" + kCoarse + " --out " + out.string()).code, 0);
  ASSERT_TRUE(fs::exists(out / "reach_xz.png"));
  const std::string csv = readAll(out / "reach.csv"), json = readAll(out / "summary.json");
  const ReachRun bad = run("kr16ks --resolution 0.001 --out " + out.string());
  EXPECT_EQ(bad.code, 2);
  EXPECT_EQ(readAll(out / "reach.csv"), csv);
  EXPECT_EQ(readAll(out / "summary.json"), json);
  ASSERT_EQ(run("kr16ks --resolution 0.3 --orientations 4 --turns 1 --no-plot --out " + out.string()).code, 0);
  EXPECT_FALSE(fs::exists(out / "reach_xz.png"));  // the whole set replaced: no plot of the earlier run
  EXPECT_NE(readAll(out / "reach.csv"), csv);
  for (const auto& e : fs::directory_iterator(dir_))  // no temporary folder left beside it
    EXPECT_EQ(e.path().filename().string().find(".kuka-kdl-tmp"), std::string::npos) << e.path();
}

TEST_F(CliReach, HostileFoldersAndArguments) {
  const fs::path foreign = dir_ / "foreign";
  fs::create_directories(foreign);
  std::ofstream(foreign / "notes.txt") << "mine";
  ReachRun r = run("kr16ks" + kCoarse + " --no-plot --out " + foreign.string());
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(readAll(foreign / "notes.txt"), "mine");
  std::ofstream(dir_ / "afile") << "x";
  r = run("kr16ks" + kCoarse + " --no-plot --out " + (dir_ / "afile").string());
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(readAll(dir_ / "afile"), "x");
  fs::create_directories(dir_ / "adir");
  r = run((dir_ / "adir").string() + " --no-plot --out " + (dir_ / "o").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("is a directory"), std::string::npos) << r.err;
  r = run("kr16ks --region \"$(printf '1,2,3,4,5,\\377\\033')\" --no-plot --out " + (dir_ / "o").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err.find('\x1b'), std::string::npos) << "raw control byte on stderr";
  EXPECT_NE(r.err.find("\\xFF"), std::string::npos) << r.err;  // the culprit, escaped
  EXPECT_FALSE(fs::exists(dir_ / "o"));
}

}  // namespace
}  // namespace kuka_kdl
