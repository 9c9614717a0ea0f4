// ik::loadSolverPlugin: the test plugin of docs/ik.md (KDL's LMA solver as "plugin-lma") solves through
// makeIkSolver exactly as the built-in kdl-lma does; the plugins of tests/ik/plugin/broken_plugin.cpp and
// files that are no plugin at all are refused, each with its reason and the file's name.
#include <kuka_kdl/core/version.hpp>
#include <kuka_kdl/ik/solver_registry.hpp>

#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <unistd.h>
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <thread>

namespace kuka_kdl {
namespace {

namespace fs = std::filesystem;

std::string plugin(const std::string& name) {
  return std::string(KUKA_KDL_TEST_PLUGIN_DIR) + "/libkuka_kdl_plugin_" + name + ".so";
}

using test::chainOf;
using test::fk;

bool listed(const std::string& name) {
  const auto names = ik::ikSolverNames();
  return std::find(names.begin(), names.end(), name) != names.end();
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

class SolverPlugin : public ::testing::TestWithParam<std::string> {};

// The plugin's solver round-trips FK and gives, from the same seed, what the built-in kdl-lma gives (the
// same KDL solver with the same settings: the same joint values to the last bit).
TEST_P(SolverPlugin, ItsSolverRoundTripsAndEqualsTheBuiltInLma) {
  SCOPED_TRACE(test::seedTrace());
  const ik::PluginLoad load = ik::loadSolverPlugin(plugin("lma"));
  ASSERT_TRUE(load) << load.error;
  EXPECT_EQ(load.names, std::vector<std::string>({"plugin-lma"}));
  EXPECT_TRUE(load.error.empty());
  EXPECT_TRUE(listed("plugin-lma"));
  const KinematicChain kc = chainOf(GetParam());
  IkSolverHandle mine = makeIkSolver("plugin-lma", kc);
  IkSolverHandle builtin = makeIkSolver("kdl-lma", kc);
  ASSERT_TRUE(mine) << mine.error;
  ASSERT_TRUE(builtin);
  EXPECT_EQ(mine.name, "plugin-lma");
  EXPECT_EQ(mine.analytic(), nullptr);
  std::mt19937_64 rng(test::testSeed() + 62);
  const int n = test::testSamples(200);
  for (int s = 0; s < n; ++s) {
    KDL::JntArray q(6), seed(6), a(6), b(6);
    for (unsigned i = 0; i < 6; ++i) {
      q(i) =
          std::uniform_real_distribution<double>(kc.joints[i].limits.lower + 0.2, kc.joints[i].limits.upper - 0.2)(rng);
      seed(i) = q(i) + std::uniform_real_distribution<double>(-0.1, 0.1)(rng);
    }
    const KDL::Frame target = fk(kc.chain, q);
    const int ca = mine.solver->CartToJnt(seed, target, a);
    const int cb = builtin.solver->CartToJnt(seed, target, b);
    ASSERT_EQ(ca, cb) << s;
    ASSERT_GE(ca, 0) << s << ": " << mine.solver->strError(ca);
    for (unsigned i = 0; i < 6; ++i) EXPECT_EQ(a(i), b(i)) << s << " joint " << i;
    EXPECT_LT(test::translationError(fk(kc.chain, a), target), 1e-9) << s;
    EXPECT_LT(test::rotationError(fk(kc.chain, a), target), 1e-5) << s;
  }
  EXPECT_STREQ(mine.solver->strError(KDL::SolverI::E_NOERROR), builtin.solver->strError(KDL::SolverI::E_NOERROR));
}

INSTANTIATE_TEST_SUITE_P(BothArms, SolverPlugin, ::testing::Values("kr16ks", "kr6"));

TEST(SolverPluginLoad, LoadingTheSameFileAgainIsHarmless) {
  const ik::PluginLoad first = ik::loadSolverPlugin(plugin("lma"));
  ASSERT_TRUE(first) << first.error;
  // The same file by other paths: with "/./", relative to the working directory, through a symbolic link.
  const fs::path file = plugin("lma");
  const fs::path link = fs::temp_directory_path() / ("kuka_kdl_plugin_link_" + std::to_string(::getpid()) + ".so");
  fs::remove(link);
  fs::create_symlink(file, link);
  const fs::path cwd = fs::current_path();
  fs::current_path(file.parent_path());
  const ik::PluginLoad relative = ik::loadSolverPlugin(file.filename().string());
  fs::current_path(cwd);
  for (const ik::PluginLoad& again :
       {ik::loadSolverPlugin(file.parent_path().string() + "/./" + file.filename().string()), relative,
        ik::loadSolverPlugin(link.string())}) {
    EXPECT_TRUE(again) << again.error;
    EXPECT_TRUE(again.already_loaded) << again.path;
    EXPECT_EQ(again.names, std::vector<std::string>({"plugin-lma"}));
  }
  fs::remove(link);
  const auto names = ik::ikSolverNames();
  EXPECT_EQ(std::count(names.begin(), names.end(), "plugin-lma"), 1);
  EXPECT_TRUE(makeIkSolver("plugin-lma", chainOf("kr6")));
}

TEST(SolverPluginLoad, FromManyThreadsAtOnceItRegistersOnce) {
  std::vector<ik::PluginLoad> loads(4);
  std::vector<std::thread> threads;
  for (auto& l : loads) threads.emplace_back([&l] { l = ik::loadSolverPlugin(plugin("lma")); });
  for (auto& t : threads) t.join();
  for (const auto& l : loads) EXPECT_TRUE(l) << l.error;
  const auto names = ik::ikSolverNames();
  EXPECT_EQ(std::count(names.begin(), names.end(), "plugin-lma"), 1);
}

// In a child process (gtest's death-test fork): the name is unregistered there, not for the other tests.
int unregisterAndSolve() {
  if (!ik::loadSolverPlugin(plugin("lma"))) return 2;
  const KinematicChain kc = chainOf("kr16ks");
  IkSolverHandle h = makeIkSolver("plugin-lma", kc);
  if (!h || !ik::unregisterSolver("plugin-lma") || makeIkSolver("plugin-lma", kc)) return 3;
  KDL::JntArray q(6), out(6);
  q(1) = -1.3;
  q(2) = 1.1;
  q(4) = 0.7;
  const KDL::Frame target = fk(kc.chain, q);
  // The plugin's code is still there: the solver made before works.
  if (h.solver->CartToJnt(q, target, out) < 0 || test::translationError(fk(kc.chain, out), target) > 1e-9) return 4;
  // Loading it again runs nothing again: the name stays unregistered, and the load says so.
  const ik::PluginLoad again = ik::loadSolverPlugin(plugin("lma"));
  if (!again || !again.already_loaded || listed("plugin-lma")) return 5;
  return 0;
}

TEST(SolverPluginLoad, ASolverOutlivesItsNameBecauseThePluginStaysLoaded) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(std::exit(unregisterAndSolve()), ::testing::ExitedWithCode(0), "");
}

void expectRefused(const ik::PluginLoad& r, const std::string& path, ik::PluginFailure why, const std::string& part) {
  EXPECT_FALSE(r) << path;
  EXPECT_EQ(r.failure, why) << path << ": " << r.error;
  EXPECT_EQ(r.path, path);
  EXPECT_TRUE(r.names.empty());
  EXPECT_TRUE(contains(r.error, "'" + path + "'")) << r.error;  // names the file
  EXPECT_TRUE(contains(r.error, part)) << r.error;
}

TEST(SolverPluginLoad, FilesThatAreNoPluginAreRefusedWithTheReason) {
  expectRefused(ik::loadSolverPlugin("/no/such/plugin.so"), "/no/such/plugin.so", ik::PluginFailure::no_file,
                "no such file");
  expectRefused(ik::loadSolverPlugin(""), "", ik::PluginFailure::no_file, "empty");
  expectRefused(ik::loadSolverPlugin(KUKA_KDL_TEST_PLUGIN_DIR), KUKA_KDL_TEST_PLUGIN_DIR, ik::PluginFailure::no_file,
                "not a regular file");
  // A text file: dlopen's own words (glibc: "invalid ELF header") after the file's name.
  const std::string urdf = test::urdfPath("kr6.urdf");
  const ik::PluginLoad text = ik::loadSolverPlugin(urdf);
  expectRefused(text, urdf, ik::PluginFailure::cannot_open, "cannot be loaded: ");
  EXPECT_GT(text.error.size(), std::string("solver plugin '" + urdf + "': cannot be loaded: ").size());
  // A shared library without the entry point.
  expectRefused(ik::loadSolverPlugin(plugin("no_entry")), plugin("no_entry"), ik::PluginFailure::no_entry_point,
                "not a kuka_kdl solver plugin");
}

TEST(SolverPluginLoad, APluginOfAnotherMinorVersionIsRefusedBeforeItsCodeRuns) {
  const ik::PluginLoad r = ik::loadSolverPlugin(plugin("other_version"));
  expectRefused(r, plugin("other_version"), ik::PluginFailure::version_mismatch, "built against kuka_kdl ");
  const std::string ours = core::version();
  EXPECT_TRUE(contains(r.error, "this is kuka_kdl " + ours)) << r.error;
  // The plugin says major.(minor + 1).0 of this library (tests/CMakeLists.txt).
  const std::size_t dot = ours.find('.');
  const std::string next = ours.substr(0, dot + 1) + std::to_string(std::stoi(ours.substr(dot + 1)) + 1) + ".0";
  EXPECT_TRUE(contains(r.error, "built against kuka_kdl " + next)) << r.error;
  EXPECT_FALSE(r.error.empty());
}

TEST(SolverPluginLoad, TakenNamesRefuseThePluginWithAllItsNames) {
  ASSERT_TRUE(ik::loadSolverPlugin(plugin("lma")));
  const ik::PluginLoad dup = ik::loadSolverPlugin(plugin("duplicate"));
  expectRefused(dup, plugin("duplicate"), ik::PluginFailure::registration_refused,
                "solver name 'plugin-lma' is already registered, by the plugin '" + plugin("lma") + "'");
  const ik::PluginLoad builtin = ik::loadSolverPlugin(plugin("builtin"));
  expectRefused(builtin, plugin("builtin"), ik::PluginFailure::registration_refused, "'opw' is a built-in");
  // All or none: the good name of a plugin with one taken name is not registered either.
  const ik::PluginLoad partial = ik::loadSolverPlugin(plugin("partial"));
  expectRefused(partial, plugin("partial"), ik::PluginFailure::registration_refused, "'plugin-lma'");
  EXPECT_FALSE(listed("plugin-partial-good"));
  // A failed load leaves nothing behind and can be tried again, with the same answer.
  const ik::PluginLoad dup2 = ik::loadSolverPlugin(plugin("duplicate"));
  EXPECT_EQ(dup2.error, dup.error);
  EXPECT_FALSE(dup2.already_loaded);
  const auto names = ik::ikSolverNames();
  EXPECT_EQ(std::count(names.begin(), names.end(), "plugin-lma"), 1);
  EXPECT_EQ(std::count(names.begin(), names.end(), "opw"), 1);
}

TEST(SolverPluginLoad, AnEntryPointThatThrowsOrAddsNothingFailsTheLoad) {
  const ik::PluginLoad throws = ik::loadSolverPlugin(plugin("throws"));
  expectRefused(throws, plugin("throws"), ik::PluginFailure::registration_refused, "no licence for this solver");
  EXPECT_FALSE(listed("plugin-throws"));  // it had added one before it threw
  expectRefused(ik::loadSolverPlugin(plugin("empty")), plugin("empty"), ik::PluginFailure::registration_refused,
                "registers no solver");
}

}  // namespace
}  // namespace kuka_kdl
