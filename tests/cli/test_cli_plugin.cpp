// kuka-kdl ik --plugin LIB.so --solver NAME: a plugin's solver from the command line gives what the built-in
// kdl-lma gives from the same seed; `--solver list`; a bad --plugin exits 2 naming the file.
#include <kuka_kdl/model/robot_model.hpp>

#include "cli_runner.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

namespace kuka_kdl {
namespace {

namespace fs = std::filesystem;

std::string plugin(const std::string& name) {
  return std::string(KUKA_KDL_TEST_PLUGIN_DIR) + "/libkuka_kdl_plugin_" + name + ".so";
}

using CliRun = test::ShellRun;
using test::slurp;

class CliPlugin : public test::ShellCliTest {};

std::string numbers(const std::vector<double>& v) {
  std::string s;
  char buf[40];
  for (double x : v) {
    std::snprintf(buf, sizeof buf, "%.17g", x);
    s += (s.empty() ? "" : ",") + std::string(buf);
  }
  return s;
}

TEST_F(CliPlugin, APluginSolverGivesWhatTheBuiltInLmaGivesFromTheSameSeed) {
  SCOPED_TRACE(test::seedTrace());
  const KinematicChain kc = RobotModel::fromFile(test::urdfPath("kr16ks.urdf")).chain("base_link", "tool0");
  std::mt19937_64 rng(test::testSeed() + 63);
  for (int s = 0; s < 5; ++s) {
    KDL::JntArray q(6);
    std::vector<double> seed(6);
    for (unsigned i = 0; i < 6; ++i) {
      q(i) =
          std::uniform_real_distribution<double>(kc.joints[i].limits.lower + 0.2, kc.joints[i].limits.upper - 0.2)(rng);
      seed[i] = q(i) + std::uniform_real_distribution<double>(-0.1, 0.1)(rng);
    }
    KDL::Frame target;
    KDL::ChainFkSolverPos_recursive(kc.chain).JntToCart(q, target);
    std::vector<double> frame(16, 0.0);
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) frame[4 * r + c] = target.M(r, c);
      frame[4 * r + 3] = target.p(r);
    }
    frame[15] = 1;
    const std::string common =
        "ik " + test::urdfPath("kr16ks.urdf") + " --frame " + numbers(frame) + " --seed " + numbers(seed) + " --json";
    const CliRun mine = run(common + " --plugin " + plugin("lma") + " --solver plugin-lma");
    const CliRun builtin = run(common + " --solver kdl-lma");
    ASSERT_EQ(mine.code, 0) << mine.err;
    ASSERT_EQ(builtin.code, 0) << builtin.err;
    const auto a = nlohmann::json::parse(mine.out), b = nlohmann::json::parse(builtin.out);
    EXPECT_EQ(a["solver"], "plugin-lma");
    EXPECT_EQ(a["error_code"], b["error_code"]);
    EXPECT_EQ(a["message"], b["message"]);
    ASSERT_EQ(a["solutions"].size(), 1u);
    EXPECT_EQ(a["solutions"], b["solutions"]);  // q, Status, Turn, in_limits
    KDL::JntArray out(6);
    for (unsigned i = 0; i < 6; ++i) out(i) = a["solutions"][0]["q"][i].get<double>();
    KDL::Frame reached;
    KDL::ChainFkSolverPos_recursive(kc.chain).JntToCart(out, reached);
    EXPECT_LT(test::translationError(reached, target), 1e-8) << s;
  }
}

TEST_F(CliPlugin, SolverListShowsTheBuiltInsThenThePluginsNames) {
  const CliRun bare = run("ik --solver list");
  ASSERT_EQ(bare.code, 0) << bare.err;
  EXPECT_EQ(bare.out, "opw\npaul\nquadratic\nkdl-nr-jl\nkdl-lma\n");
  // Before or after --solver, given twice: one plugin, one name.
  for (const std::string& args : {"ik --plugin " + plugin("lma") + " --solver list",
                                  "ik --solver list --plugin " + plugin("lma") + " --plugin " + plugin("lma")}) {
    const CliRun r = run(args);
    ASSERT_EQ(r.code, 0) << args << "\n" << r.err;
    EXPECT_EQ(r.out, bare.out + "plugin-lma\n") << args;
  }
  const CliRun help = run("ik --help");
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.out.find("--plugin"), std::string::npos);
  EXPECT_NE(help.out.find("'list' prints them all"), std::string::npos);
}

TEST_F(CliPlugin, ARepeatedPluginAndOneNotUsedAreHarmless) {
  const std::string model = test::urdfPath("kr6.urdf");
  const CliRun r =
      run("ik " + model + " --pose 500,0,600,0,90,0 --plugin " + plugin("lma") + " --plugin " + plugin("lma"));
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("solver opw"), std::string::npos) << r.out;
}

TEST_F(CliPlugin, ABadPluginExitsTwoNamingTheFile) {
  const std::string ik = "ik " + test::urdfPath("kr6.urdf") + " --pose 500,0,600,0,90,0 --solver plugin-lma";
  const std::string missing = (dir_ / "missing.so").string();
  const std::pair<std::string, std::string> cases[] = {
      {" --plugin " + missing, "solver plugin '" + missing + "': no such file"},
      {" --plugin " + test::urdfPath("kr6.urdf"),
       "solver plugin '" + test::urdfPath("kr6.urdf") + "': cannot be loaded"},
      {" --plugin " + plugin("no_entry"), "solver plugin '" + plugin("no_entry") + "': not a kuka_kdl solver plugin"},
      {" --plugin " + plugin("other_version"), "solver plugin '" + plugin("other_version") + "': it was built against"},
      {" --plugin " + plugin("lma") + " --plugin " + plugin("duplicate"),
       "solver plugin '" + plugin("duplicate") + "': solver name 'plugin-lma' is already registered"},
  };
  for (const auto& [args, message] : cases) {
    for (const std::string& cmd : {ik + args, "ik --solver list" + args}) {
      const CliRun r = run(cmd);
      EXPECT_EQ(r.code, 2) << cmd;
      EXPECT_NE(r.err.find(message), std::string::npos) << cmd << "\n" << r.err;
      EXPECT_EQ(r.out, "") << cmd;
    }
  }
  const CliRun unknown = run(ik);  // the plugin's name without the plugin
  EXPECT_EQ(unknown.code, 2);
  EXPECT_NE(unknown.err.find("unknown IK solver 'plugin-lma'"), std::string::npos) << unknown.err;
}

}  // namespace
}  // namespace kuka_kdl
