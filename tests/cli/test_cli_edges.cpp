// The kuka-kdl command line at the edges of IK and validation: targets that are not rigid transforms,
// chains a solver cannot serve (a finding, exit 1, not a usage error), chains without joints, the
// default chain ends, and kinematics-only models.
#include "cli/cli_runner.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace kuka_kdl {
namespace {

namespace fs = std::filesystem;

class CliEdges : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("kuka_kdl_cli_edges_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // \p args split at spaces; '' is an empty argument.
  test::CliResult run(const std::string& args) const {
    test::CliRun r;
    std::istringstream words(args);
    for (std::string w; words >> w;) r.args.push_back(w == "''" ? std::string() : w);
    r.out_dir = dir_.string();
    const test::CliResult res = test::runCli(r);
    EXPECT_EQ(res.signal, 0) << args << ": killed by a signal";
    EXPECT_FALSE(res.timed_out) << args;
    return res;
  }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }

  fs::path dir_;
};

// A serial chain of \p n revolute joints alternating z and y axes, 0.3 m apart, ending at tool0
// (without tool0 when \p tool0 is false): not OPW-class for any n.
std::string serialUrdf(int n, bool tool0 = true) {
  std::string s = R"(<robot name="serial"><link name="base_link"/>)";
  std::string parent = "base_link";
  for (int i = 1; i <= n; ++i) {
    const std::string link = "l" + std::to_string(i);
    s += "<link name=\"" + link + "\"/><joint name=\"j" + std::to_string(i) + "\" type=\"revolute\"><parent link=\"" +
         parent + "\"/><child link=\"" + link + "\"/><origin xyz=\"0 0 0.3\"/><axis xyz=\"0 " +
         (i % 2 ? "0 1" : "1 0") + "\"/><limit lower=\"-3\" upper=\"3\" velocity=\"2\" effort=\"50\"/></joint>";
    parent = link;
  }
  if (tool0)
    s += "<link name=\"tool0\"/><joint name=\"jt\" type=\"fixed\"><parent link=\"" + parent +
         "\"/><child link=\"tool0\"/></joint>";
  return s + "</robot>";
}

TEST_F(CliEdges, MirrorAndNonOrthonormalFramesAreUsageErrorsNamingTheArgument) {
  test::CliResult r = run("ik kr16ks --frame -1,0,0,1,0,1,0,0,0,0,1,1,0,0,0,1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--frame"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("determinant"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
  r = run("ik kr16ks --frame 1.01,0,0,1,0,1,0,0,0,0,1,1,0,0,0,1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--frame: the rotation part is not orthonormal"), std::string::npos) << r.err;
}

TEST_F(CliEdges, ANonOpwChainIsAFindingWithItsCodeAndProperty) {
  for (const int n : {6, 7}) {
    const std::string urdf = write("serial" + std::to_string(n) + ".urdf", serialUrdf(n));
    for (const std::string opts : {"--all --json", "--json", "--solver paul --json"}) {
      SCOPED_TRACE(std::to_string(n) + " joints, " + opts);
      const test::CliResult r = run("ik " + urdf + " --xyz-rpy 0.3,0,1,0,0,0 " + opts);
      EXPECT_EQ(r.code, 1) << r.err;
      const nlohmann::json j = nlohmann::json::parse(r.out);
      EXPECT_EQ(j["error_code"], -103);
      EXPECT_FALSE(j["property"].get<std::string>().empty());
      EXPECT_TRUE(j["solutions"].empty());
      EXPECT_EQ(j["joint_names"].size(), static_cast<std::size_t>(n));
    }
    const test::CliResult text = run("ik " + urdf + " --xyz-rpy 0.3,0,1,0,0,0");
    EXPECT_EQ(text.code, 1);
    EXPECT_NE(text.out.find("not OPW-class"), std::string::npos) << text.out;
    EXPECT_NE(text.out.find("code -103"), std::string::npos) << text.out;
  }
  // A numeric solver does serve it.
  const test::CliResult nr =
      run("ik " + write("s6.urdf", serialUrdf(6)) + " --solver kdl-nr-jl --xyz-rpy 0.3,0,1,0,0,0 --json");
  EXPECT_EQ(nlohmann::json::parse(nr.out)["error_code"].get<int>() == -103, false);
}

TEST_F(CliEdges, AChainWithoutJointsIsRefusedByEverySolverAndFkPrintsItsFixedFrame) {
  for (const std::string solver : {"opw", "paul", "quadratic", "kdl-nr-jl", "kdl-lma"}) {
    const test::CliResult r = run("ik kr16ks --pose 1000,0,1000,0,0,0 --tip base_link --json --solver " + solver);
    EXPECT_EQ(r.code, 1) << solver << ": " << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["error_code"], -4) << solver;
    EXPECT_NE(j["message"].get<std::string>().find("no movable joint"), std::string::npos);
  }
  const test::CliResult fk = run("fk kr16ks --joints '' --base base_link --tip base_link --json");
  EXPECT_EQ(fk.code, 0) << fk.err;
  const nlohmann::json j = nlohmann::json::parse(fk.out);
  EXPECT_TRUE(j["q"].empty());
  EXPECT_EQ(j["frame"][0][0], 1.0);
  EXPECT_EQ(j["position"][2], 0.0);
}

TEST_F(CliEdges, DefaultChainEndsWithoutTool0) {
  const std::string urdf = write("notool.urdf", serialUrdf(2, false));
  test::CliResult r = run("fk " + urdf + " -q 0,0 --json");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["tip"], "l2");
  r = run("validate " + urdf + " --states 20");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("chain 'base_link' -> 'l2'"), std::string::npos) << r.out;
  // An explicit end that does not exist stays an error.
  r = run("validate " + urdf + " --tip tool0 --states 20");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find("structure.no_such_link"), std::string::npos);
  r = run("fk " + urdf + " -q 0,0 --tip tool0");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("link 'tool0'"), std::string::npos) << r.err;
  // A branching tree: fk and ik need --tip, and say which.
  std::string branching = serialUrdf(2, false);
  branching.insert(
      branching.size() - 8,
      R"(<link name="camera"/><joint name="jc" type="fixed"><parent link="l1"/><child link="camera"/></joint>)");
  const std::string b = write("branching.urdf", branching);
  r = run("fk " + b + " -q 0,0");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("give the tip link (one of camera, l2)"), std::string::npos) << r.err;
  r = run("validate " + b + " --states 20");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("structure.checks_skipped"), std::string::npos) << r.out;
}

TEST_F(CliEdges, AKinematicsOnlyModelIsValidWithOneWarning) {
  const std::string urdf = write("kin.urdf", serialUrdf(6));
  test::CliResult r = run("validate " + urdf + " --states 20 --json");
  EXPECT_EQ(r.code, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["counts"]["warning"], 1);
  EXPECT_EQ(j["counts"]["error"], 0);
  bool warned = false;
  for (const auto& f : j["findings"]) warned |= f["code"] == "inertia.kinematics_only";
  EXPECT_TRUE(warned);
  r = run("validate " + urdf + " --states 20 --strict");
  EXPECT_EQ(r.code, 1);
}

TEST_F(CliEdges, AHugeFiniteSeedStillGivesTheNearestSolution) {
  // Issue 23: a seed of 1e154 made the L2 distances overflow and the answer -102 (no solution in limits);
  // max-abs gave 0. Every distance to such a seed ties in double precision, so every metric takes the
  // same branch (the first in branch order); the one-target and the batch paths agree.
  const std::string pose = "ik kr16ks --tip flange --pose 1088,0,1320,0,30,0 --json";
  for (const std::string seed : {"1e154", "1e300", "-1e300", "1.7976931348623157e308"}) {
    SCOPED_TRACE(seed);
    const std::string seeds = seed + "," + seed + "," + seed + "," + seed + "," + seed + "," + seed;
    std::vector<std::vector<double>> answers;
    for (const std::string metric : {"l2", "max-abs", "time"}) {
      const test::CliResult r = run(pose + " --seed " + seeds + " --metric " + metric);
      EXPECT_EQ(r.code, 0) << metric << ": " << r.out << r.err;
      const nlohmann::json j = nlohmann::json::parse(r.out);
      EXPECT_EQ(j["error_code"], 0) << metric;
      ASSERT_EQ(j["solutions"].size(), 1u) << metric;
      answers.push_back(j["solutions"][0]["q"].get<std::vector<double>>());
    }
    EXPECT_EQ(answers[0], answers[1]);
    EXPECT_EQ(answers[0], answers[2]);
    test::CliRun batch;
    batch.args = {
        "ik",   "kr16ks", "--tip",  "flange", "--batch", write("t.txt", "1088,0,1320,0,30,0\n"), "--pose-format",
        "kuka", "--json", "--seed", seeds};
    batch.out_dir = dir_.string();
    const test::CliResult b = test::runCli(batch);
    EXPECT_EQ(b.code, 0) << b.out << b.err;
    const nlohmann::json line = nlohmann::json::parse(b.out.substr(0, b.out.find('\n')));
    EXPECT_EQ(line["error_code"], 0) << b.out;
    EXPECT_EQ(line["solutions"][0]["q"].get<std::vector<double>>(), answers[0]) << b.out;
  }
}

TEST_F(CliEdges, ATrajectoryOfTooManySamplesIsRefusedAtOnceAndMaxSamplesRaisesTheCap) {
  // Issue 23: --dt 0.000003 (2 million samples) took 4.4 GB. Refused before any work (exit 1, as a study
  // that cannot run; nothing written) with the estimate and the option; --max-samples moves the cap.
  const fs::path out = dir_ / "t";
  test::CliResult r = run("trajectory kr6 --dt 0.000003 --out " + out.string());
  // No clock: the work refused takes minutes and GBs, and run() fails a run past the runner's 60 s.
  EXPECT_EQ(r.code, 1) << r.err;
  for (const char* part : {"the path would have 1.99e+06 samples", " GB and ", "the cap is 800000", "--max-samples N"})
    EXPECT_NE(r.err.find(part), std::string::npos) << part << " in: " << r.err;
  EXPECT_FALSE(fs::exists(out));
  // The default path at dt = 0.02 s has 299 samples.
  EXPECT_EQ(run("trajectory kr6 --dt 0.02 --max-samples 298 --out " + out.string()).code, 1);
  EXPECT_FALSE(fs::exists(out));
  r = run("trajectory kr6 --dt 0.02 --max-samples 299 --out " + out.string());
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(out / "trajectory.csv"));
  EXPECT_EQ(run("trajectory kr6 --max-samples 0 --out " + (dir_ / "u").string()).code, 2);
}

}  // namespace
}  // namespace kuka_kdl
