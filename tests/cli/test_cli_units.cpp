// One vocabulary and unit mistakes caught (issue 22 items 4 and 5): --joints everywhere with the old
// spellings as deprecated aliases, and the warnings of model::UnitCheck on stderr (exit codes unchanged).
#include "cli_runner.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

namespace kuka_kdl {
namespace {

namespace fs = std::filesystem;

using RunResult = test::ShellRun;
using test::slurp;

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

std::size_t countOf(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (std::size_t p = text.find(part); p != std::string::npos; p = text.find(part, p + 1)) ++n;
  return n;
}

class CliUnits : public test::ShellCliTest {};

std::string csv(const std::vector<double>& v) {
  std::ostringstream s;
  s.precision(17);
  for (std::size_t i = 0; i < v.size(); ++i) s << (i ? "," : "") << v[i];
  return s.str();
}

const double kPi = std::acos(-1.0);

TEST_F(CliUnits, DynamicsTakesJointsAndMinusQAndTheDeprecatedQWithANote) {
  const std::string q = "0.1,-1.2,1.4,0.3,0.6,-0.2";
  const RunResult joints = run("dynamics kr6 --joints " + q + " --json");
  ASSERT_EQ(joints.code, 0) << joints.err;
  EXPECT_EQ(joints.err, "");
  const RunResult short_q = run("dynamics kr6 -q " + q + " --json");
  EXPECT_EQ(short_q.code, 0) << short_q.err;
  EXPECT_EQ(short_q.out, joints.out);
  EXPECT_EQ(short_q.err, "");
  const RunResult old = run("dynamics kr6 --q " + q + " --json");
  EXPECT_EQ(old.code, 0) << old.err;
  EXPECT_EQ(old.out, joints.out);
  EXPECT_EQ(old.err, "kuka-kdl dynamics: note: --q is deprecated, use --joints\n");
  const RunResult both = run("dynamics kr6 --q " + q + " --joints " + q);
  EXPECT_EQ(both.code, 2);
  EXPECT_EQ(both.out, "");
  EXPECT_TRUE(has(both.err, "--q is the deprecated spelling of --joints")) << both.err;
  const RunResult help = run("dynamics --help");
  EXPECT_EQ(help.code, 0);
  EXPECT_TRUE(has(help.out, "-q,--joints")) << help.out;
  EXPECT_FALSE(has(help.out, "--q ")) << help.out;  // the deprecated spelling is hidden
  const RunResult missing = run("dynamics kr6");
  EXPECT_EQ(missing.code, 2);
  EXPECT_TRUE(has(missing.err, "--joints is required")) << missing.err;
}

TEST_F(CliUnits, FkWarnsOfDegreesGivenAsRadiansAndDegGivesTheSameAnswer) {
  const RunResult deg = run("fk kr16ks --joints 5,-80,100,20,45,30 --deg --json");
  ASSERT_EQ(deg.code, 0) << deg.err;
  EXPECT_EQ(deg.err, "");
  std::vector<double> rad;
  for (const double d : {5.0, -80.0, 100.0, 20.0, 45.0, 30.0}) rad.push_back(d * kPi / 180);
  const RunResult r = run("fk kr16ks --joints " + csv(rad) + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const auto jd = nlohmann::json::parse(deg.out), jr = nlohmann::json::parse(r.out);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(jd["position"][i].get<double>(), jr["position"][i].get<double>(), 1e-12);
  // The degrees typed without --deg: a2 (-80) and a3 (100) are more than a turn outside their limits.
  const RunResult wrong = run("fk kr16ks --joints 5,-80,100,20,45,30");
  EXPECT_EQ(wrong.code, 0);  // the exit code is not changed
  EXPECT_TRUE(has(wrong.err, "kuka-kdl fk: warning: --joints: joint 'a2' = -80 rad")) << wrong.err;
  EXPECT_TRUE(has(wrong.err, "joint 'a3' = 100 rad")) << wrong.err;
  EXPECT_TRUE(has(wrong.err, "degrees given as radians? (--deg takes degrees)")) << wrong.err;
  EXPECT_FALSE(has(wrong.err, "joint 'a1' =")) << wrong.err;  // 5 rad: within a turn of its limits
}

TEST_F(CliUnits, NoWarningAtHomeNorForRandomStatesInsideTheLimits) {
  EXPECT_EQ(run("fk kr16ks --joints 0,-90,90,0,0,0 --deg").err, "");
  EXPECT_EQ(run("dynamics kr16ks --joints 0,-90,90,0,0,0 --deg").err, "");
  std::mt19937 rng(20261221);
  const double lo[6] = {-3.2, -2.7, -1.1, -6.1, -2.2, -6.1}, hi[6] = {3.2, 0.6, 2.6, 6.1, 2.2, 6.1};
  for (int k = 0; k < 5; ++k) {
    std::vector<double> q;
    for (int i = 0; i < 6; ++i) q.push_back(std::uniform_real_distribution<double>(lo[i], hi[i])(rng));
    const RunResult r = run("fk kr16ks --joints " + csv(q));
    EXPECT_EQ(r.code, 0);
    EXPECT_FALSE(has(r.err, "radians?")) << r.err;
    const RunResult d = run("dynamics kr16ks --joints " + csv(q));
    EXPECT_EQ(d.err, "") << csv(q);
  }
}

TEST_F(CliUnits, DynamicsWarnsOfJointValuesAndDegGivesTheSameTorques) {
  const RunResult wrong = run("dynamics kr6 --joints 0,-90,90,0,30,0");
  EXPECT_EQ(wrong.code, 0);
  EXPECT_TRUE(has(wrong.err, "kuka-kdl dynamics: warning: --joints: joint 'a2' = -90 rad")) << wrong.err;
  const RunResult deg = run("dynamics kr6 --joints 0,-90,90,0,30,0 --deg --json");
  EXPECT_EQ(deg.err, "");
  std::vector<double> rad;
  for (const double d : {0.0, -90.0, 90.0, 0.0, 30.0, 0.0}) rad.push_back(d * kPi / 180);
  const RunResult r = run("dynamics kr6 --joints " + csv(rad) + " --json");
  const auto jd = nlohmann::json::parse(deg.out), jr = nlohmann::json::parse(r.out);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(jd["tau_rne"][i].get<double>(), jr["tau_rne"][i].get<double>(), 1e-9);
}

TEST_F(CliUnits, TrajectoryDegTakesRpyInDegrees) {
  const std::string common = "trajectory kr6 --dt 0.02 --json --out ";
  const RunResult deg = run(common + (dir_ / "deg").string() + " --rpy 0,5,0 --deg");
  const RunResult rad = run(common + (dir_ / "rad").string() + " --rpy 0," + csv({5 * kPi / 180}) + ",0");
  const RunResult zero = run(common + (dir_ / "zero").string() + " --rpy 0,0,0");
  ASSERT_EQ(deg.code, 0) << deg.err;
  ASSERT_EQ(rad.code, 0) << rad.err;
  ASSERT_EQ(zero.code, 0) << zero.err;
  const auto jd = nlohmann::json::parse(deg.out), jr = nlohmann::json::parse(rad.out),
             jz = nlohmann::json::parse(zero.out);
  double moved = 0;
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(jd["max_abs_tau"][i].get<double>(), jr["max_abs_tau"][i].get<double>(), 1e-6);
    moved = std::max(moved, std::abs(jd["max_abs_tau"][i].get<double>() - jz["max_abs_tau"][i].get<double>()));
  }
  EXPECT_GT(moved, 1e-3);  // 5 degrees, not 5 rad nor nothing: the torques differ from the unrotated path
}

TEST_F(CliUnits, IkWarnsOfTargetsInMillimetresAndOfSeedsInDegrees) {
  // The HOME flange frame in m: no warning; in mm (m expected): the warning, and still exit 1 (no solution).
  const RunResult ok = run("ik kr16ks --tip flange --xyz-rpy 1.088,0,1.32,0,0,0");
  EXPECT_EQ(ok.code, 0) << ok.err;
  EXPECT_EQ(ok.err, "");
  const RunResult mm = run("ik kr16ks --tip flange --xyz-rpy 1088,0,1320,0,0,0");
  EXPECT_EQ(mm.code, 1);
  EXPECT_TRUE(has(mm.err, "kuka-kdl ik: warning: --xyz-rpy: the target is 1710.6 m from the base")) << mm.err;
  EXPECT_TRUE(has(mm.err, "millimetres given as metres?")) << mm.err;
  const RunResult frame = run("ik kr16ks --tip flange --frame 1,0,0,1088,0,1,0,0,0,0,1,1320,0,0,0,1");
  EXPECT_EQ(frame.code, 1);
  EXPECT_TRUE(has(frame.err, "warning: --frame: the target is")) << frame.err;
  // --pose is in mm already: no such warning for it.
  EXPECT_EQ(run("ik kr16ks --tip flange --pose 1088,0,1320,0,0,0").err, "");
  // A seed in degrees without --deg: warned; with --deg the same solution as the seed in rad.
  const RunResult seed = run("ik kr16ks --tip flange --pose 1088,0,1320,0,0,0 --seed 0,-90,90,0,0,0");
  EXPECT_EQ(seed.code, 0);
  EXPECT_TRUE(has(seed.err, "kuka-kdl ik: warning: --seed: joint 'a2' = -90 rad")) << seed.err;
  const RunResult deg = run("ik kr16ks --tip flange --pose 1088,0,1320,0,0,0 --seed 10,-80,80,10,10,10 --deg --json");
  EXPECT_EQ(deg.err, "");
  std::vector<double> rad;
  for (const double d : {10.0, -80.0, 80.0, 10.0, 10.0, 10.0}) rad.push_back(d * kPi / 180);
  const RunResult r = run("ik kr16ks --tip flange --pose 1088,0,1320,0,0,0 --seed " + csv(rad) + " --json");
  EXPECT_EQ(r.err, "");
  const auto jd = nlohmann::json::parse(deg.out), jr = nlohmann::json::parse(r.out);
  ASSERT_EQ(jd["solutions"].size(), 1u);
  for (int i = 0; i < 6; ++i)
    EXPECT_NEAR(jd["solutions"][0]["q"][i].get<double>(), jr["solutions"][0]["q"][i].get<double>(), 1e-12);
}

TEST_F(CliUnits, IkBatchWarnsOncePerRunWithTheCount) {
  std::string lines;
  for (int k = 0; k < 50; ++k) {
    const bool mm = k % 10 == 3;  // 5 of 50 targets in mm
    const double x = mm ? 1088 : 1.088, z = mm ? 1320 : 1.32;
    lines += "1 0 0 " + std::to_string(x) + " 0 1 0 0 0 0 1 " + std::to_string(z) + " 0 0 0 1\n";
  }
  const RunResult r = run("ik kr16ks --tip flange --batch -", lines);
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(countOf(r.err, "warning"), 1u) << r.err;
  EXPECT_TRUE(has(r.err,
                  "kuka-kdl ik: warning: --batch: 5 of 50 targets are farther from the base than twice the "
                  "arm's reach"))
      << r.err;
  std::string good;
  for (int k = 0; k < 50; ++k) good += "1 0 0 1.088 0 1 0 0 0 0 1 1.32 0 0 0 1\n";
  const RunResult g = run("ik kr16ks --tip flange --batch -", good);
  EXPECT_EQ(g.code, 0);
  EXPECT_EQ(g.err, "");
  // The one seed of the run, in degrees without --deg: warned once (a line per joint, a2 and a3), not per target.
  const RunResult s = run("ik kr16ks --tip flange --batch - --seed 0,-90,90,0,0,0", good);
  EXPECT_EQ(countOf(s.err, "warning: --seed"), 2u) << s.err;
  EXPECT_TRUE(has(s.err, "joint 'a2'") && has(s.err, "joint 'a3'")) << s.err;
  const RunResult sd = run("ik kr16ks --tip flange --batch - --seed 0,-90,90,0,0,0 --deg", good);
  EXPECT_EQ(sd.err, "");
}

TEST_F(CliUnits, ViewWarnsOfJointValuesInDegreesWithoutDeg) {
  if (!fs::exists("/usr/share/javascript/three/three.min.js") && !std::getenv("KUKA_KDL_THREE_DIR"))
    GTEST_SKIP() << "libjs-three is not installed";
  const std::string page = (dir_ / "arm.html").string();
  const RunResult wrong = run("view kr16ks --joints 0,-90,90,0,30,0 --out " + page);
  EXPECT_EQ(wrong.code, 0) << wrong.err;
  EXPECT_TRUE(has(wrong.err, "kuka-kdl view: warning: --joints: joint 'a2' = -90 rad")) << wrong.err;
  const std::string page_deg = (dir_ / "arm_deg.html").string();
  const RunResult deg = run("view kr16ks --joints 0,-90,90,0,30,0 --deg --out " + page_deg);
  EXPECT_EQ(deg.code, 0) << deg.err;
  EXPECT_EQ(deg.err, "");
  std::vector<double> rad;
  for (const double d : {0.0, -90.0, 90.0, 0.0, 30.0, 0.0}) rad.push_back(d * kPi / 180);
  const std::string page_rad = (dir_ / "arm_rad.html").string();
  const RunResult r = run("view kr16ks --joints " + csv(rad) + " --out " + page_rad);
  EXPECT_EQ(r.err, "");
  EXPECT_TRUE(slurp(page_rad) == slurp(page_deg));  // the same joint values: the same page
}

TEST_F(CliUnits, TheWeldJobsPointsGiveNoWarning) {
  const RunResult w = run("weld --json --no-plot");
  ASSERT_EQ(w.code, 0) << w.err;
  const auto j = nlohmann::json::parse(w.out);
  ASSERT_FALSE(j["points"].empty());
  for (const auto& p : j["points"]) {
    std::vector<double> q = p["q"].get<std::vector<double>>();
    const RunResult fk = run("fk kr16ks --tip flange --joints " + csv(q));
    EXPECT_EQ(fk.code, 0);
    EXPECT_EQ(fk.err, "") << csv(q);
    const RunResult d = run("dynamics kr16ks --joints " + csv(q));
    EXPECT_EQ(d.err, "") << csv(q);
  }
}

}  // namespace
}  // namespace kuka_kdl
