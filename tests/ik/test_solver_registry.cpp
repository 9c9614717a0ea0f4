// ik::registerSolver: a program's own solver by name through makeIkSolver and ikSolverNames; refused names,
// the handle convention of factories, unregistering and scoped registrations, and many threads at once.
#include <kuka_kdl/ik/solver_registry.hpp>

#include "support/test_support.hpp"

#include <gtest/gtest.h>
#include <kdl/chainiksolverpos_lma.hpp>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <thread>

// docs/ik.md "Your own solver", compiled and run (TheIkPageShowsTheSnippetVerbatim holds the two together).
bool registerWrapped() {
  // docs/ik.md begin
  const kuka_kdl::core::Result r = kuka_kdl::ik::registerSolver(
      "nr-jl-wrapped",
      [](const KDL::Chain& chain, const kuka_kdl::IkLimits& limits, const kuka_kdl::ik::SolverOptions& options) {
        return kuka_kdl::makeIkSolver("kdl-nr-jl", chain, limits, options);  // a factory may call the factory
      });
  if (!r) std::fprintf(stderr, "%s\n", r.message.c_str());  // e.g. "solver name 'opw' is a built-in solver's: ..."
  // docs/ik.md end
  return r.ok();
}

namespace kuka_kdl {
namespace {

using test::chainOf;
using test::fk;

// A factory that wraps a built-in (calls makeIkSolver from inside a factory) and counts its calls.
ik::SolverFactory wrapping(const std::string& builtin, std::atomic<int>* calls = nullptr) {
  return [builtin, calls](const KDL::Chain& c, const IkLimits& l, const ik::SolverOptions& o) {
    if (calls) ++*calls;
    return makeIkSolver(builtin, c, l, o);
  };
}

bool listed(const std::string& name) {
  const auto names = ik::ikSolverNames();
  return std::find(names.begin(), names.end(), name) != names.end();
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(SolverRegistry, ARegisteredSolverIsMadeByNameAndSolves) {
  SCOPED_TRACE(test::seedTrace());
  const KinematicChain kc = chainOf("kr6");
  const ik::ScopedSolverRegistration reg("registry-lma", wrapping("kdl-lma"));
  ASSERT_TRUE(reg) << reg.result().message;
  const auto names = ik::ikSolverNames();
  ASSERT_GE(names.size(), 6u);
  EXPECT_EQ(std::vector<std::string>(names.begin(), names.begin() + 5),
            std::vector<std::string>({"opw", "paul", "quadratic", "kdl-nr-jl", "kdl-lma"}));  // built-ins first
  EXPECT_TRUE(listed("registry-lma"));
  IkSolverHandle h = makeIkSolver("registry-lma", kc);
  ASSERT_TRUE(h) << h.error;
  EXPECT_EQ(h.name, "registry-lma");
  std::mt19937_64 rng(test::testSeed() + 61);
  for (int s = 0; s < 20; ++s) {
    KDL::JntArray q(6), seed(6), out(6);
    for (unsigned i = 0; i < 6; ++i) {
      q(i) =
          std::uniform_real_distribution<double>(kc.joints[i].limits.lower + 0.2, kc.joints[i].limits.upper - 0.2)(rng);
      seed(i) = q(i) + 0.05;
    }
    const KDL::Frame target = fk(kc.chain, q);
    ASSERT_GE(h.solver->CartToJnt(seed, target, out), 0) << s;
    EXPECT_LT(test::translationError(fk(kc.chain, out), target), 1e-9) << s;
    EXPECT_LT(test::rotationError(fk(kc.chain, out), target), 1e-5) << s;
  }
}

TEST(SolverRegistry, TheFactoryGetsTheChainTheLimitsAndTheOptions) {
  const KinematicChain kc = chainOf("kr16ks");
  unsigned joints = 0;
  IkLimits seen;
  ik::SolverOptions seen_options;
  const ik::ScopedSolverRegistration reg("registry-spy",
                                         [&](const KDL::Chain& c, const IkLimits& l, const ik::SolverOptions& o) {
                                           joints = c.getNrOfJoints();
                                           seen = l;
                                           seen_options = o;
                                           return makeIkSolver("kdl-nr-jl", c, l, o);
                                         });
  ASSERT_TRUE(reg);
  ik::SolverOptions options;
  options.metric = ik::DistanceMetric::time;
  options.tolerances.singular = 1e-4;
  ASSERT_TRUE(makeIkSolver("registry-spy", kc, options));
  EXPECT_EQ(joints, kc.dof());
  ASSERT_EQ(seen.lower.rows(), kc.dof());
  for (unsigned i = 0; i < kc.dof(); ++i) {
    EXPECT_EQ(seen.lower(i), kc.lowerLimits()(i));
    EXPECT_EQ(seen.upper(i), kc.upperLimits()(i));
    EXPECT_EQ(seen.velocity(i), kc.velocityLimits()(i));
  }
  EXPECT_EQ(seen_options.metric, ik::DistanceMetric::time);
  EXPECT_EQ(seen_options.tolerances.singular, 1e-4);
  ASSERT_TRUE(makeIkSolver("registry-spy", kc.chain));  // no limits: empty arrays, as given
  EXPECT_EQ(seen.lower.rows(), 0u);
}

TEST(SolverRegistry, BadAndTakenNamesAreRefusedWithTheReason) {
  const std::pair<std::string, std::string> bad[] = {
      {"", "empty"},           {std::string(65, 'a'), "longer than 64"},
      {"MyLma", "malformed"},  {"9lma", "malformed"},
      {"-lma", "malformed"},   {"my lma", "malformed"},
      {"my/lma", "malformed"}, {"list", "reserved"},
  };
  for (const auto& [name, why] : bad) {
    const core::Result r = ik::registerSolver(name, wrapping("kdl-lma"));
    EXPECT_FALSE(r) << name;
    EXPECT_EQ(r.outcome, core::Outcome::invalid_input) << name;
    EXPECT_TRUE(contains(r.message, why)) << name << ": " << r.message;
    EXPECT_EQ(r.where, name);
  }
  for (const std::string& builtin : {"opw", "paul", "quadratic", "kdl-nr-jl", "kdl-lma"}) {
    const core::Result r = ik::registerSolver(builtin, wrapping("kdl-lma"));
    EXPECT_FALSE(r) << builtin;
    EXPECT_TRUE(contains(r.message, "built-in")) << r.message;
    EXPECT_FALSE(ik::unregisterSolver(builtin)) << builtin;  // and cannot be removed
  }
  EXPECT_TRUE(ik::solverNameProblem(std::string(64, 'a')).empty());
  EXPECT_TRUE(ik::solverNameProblem("my-lma_2.0").empty());
  const core::Result empty = ik::registerSolver("registry-empty", ik::SolverFactory{});
  EXPECT_FALSE(empty);
  EXPECT_TRUE(contains(empty.message, "empty factory")) << empty.message;
  EXPECT_FALSE(listed("registry-empty"));

  // A taken name: refused, the first registration stays and keeps its factory.
  std::atomic<int> first{0}, second{0};
  const ik::ScopedSolverRegistration reg("registry-taken", wrapping("kdl-lma", &first));
  ASSERT_TRUE(reg);
  const core::Result again = ik::registerSolver("registry-taken", wrapping("kdl-nr-jl", &second));
  EXPECT_FALSE(again);
  EXPECT_TRUE(contains(again.message, "already registered, by the program")) << again.message;
  ASSERT_TRUE(makeIkSolver("registry-taken", chainOf("kr6")));
  EXPECT_EQ(first.load(), 1);
  EXPECT_EQ(second.load(), 0);
  const auto names = ik::ikSolverNames();
  EXPECT_EQ(std::count(names.begin(), names.end(), "registry-taken"), 1);
}

TEST(SolverRegistry, FactoriesReportAsTheHandleConventionSays) {
  const KinematicChain kc = chainOf("kr16ks");
  std::atomic<int> calls{0};
  const ik::ScopedSolverRegistration refuses("registry-refuses",
                                             [&](const KDL::Chain&, const IkLimits&, const ik::SolverOptions&) {
                                               ++calls;
                                               IkSolverHandle h;
                                               h.name = "something else";
                                               h.code = ik::ChainIkSolverPos_Analytic::E_NOT_OPW_CHAIN;
                                               h.property = "spherical_wrist";
                                               h.error = "not my kind of arm";
                                               return h;
                                             });
  const ik::ScopedSolverRegistration throws(
      "registry-throws", [](const KDL::Chain&, const IkLimits&, const ik::SolverOptions&) -> IkSolverHandle {
        throw std::runtime_error("out of licences");
      });
  const ik::ScopedSolverRegistration silent(
      "registry-silent", [](const KDL::Chain&, const IkLimits&, const ik::SolverOptions&) { return IkSolverHandle{}; });
  const ik::ScopedSolverRegistration sloppy("registry-sloppy",
                                            [](const KDL::Chain& c, const IkLimits& l, const ik::SolverOptions& o) {
                                              IkSolverHandle h = makeIkSolver("kdl-lma", c, l, o);
                                              h.error = "a stray message";
                                              h.code = -1;
                                              return h;
                                            });
  ASSERT_TRUE(refuses && throws && silent && sloppy);

  const IkSolverHandle r = makeIkSolver("registry-refuses", kc);
  EXPECT_FALSE(r);
  EXPECT_EQ(r.name, "registry-refuses");  // the name asked for, whatever the factory set
  EXPECT_EQ(r.code, ik::ChainIkSolverPos_Analytic::E_NOT_OPW_CHAIN);
  EXPECT_EQ(r.property, "spherical_wrist");
  EXPECT_EQ(r.error, "not my kind of arm");

  const IkSolverHandle t = makeIkSolver("registry-throws", kc);  // makeIkSolver itself never throws
  EXPECT_FALSE(t);
  EXPECT_EQ(t.code, KDL::SolverI::E_UNDEFINED);
  EXPECT_TRUE(contains(t.error, "out of licences")) << t.error;

  const IkSolverHandle s = makeIkSolver("registry-silent", kc);
  EXPECT_FALSE(s);
  EXPECT_EQ(s.code, KDL::SolverI::E_UNDEFINED);
  EXPECT_FALSE(s.error.empty());

  const IkSolverHandle ok = makeIkSolver("registry-sloppy", kc);
  EXPECT_TRUE(ok);
  EXPECT_TRUE(ok.error.empty());
  EXPECT_EQ(ok.code, 0);

  // The chain and the limits are checked before the factory is called, as for the built-ins.
  const int before = calls.load();
  const IkSolverHandle no_joints = makeIkSolver("registry-refuses", KDL::Chain());
  EXPECT_EQ(no_joints.code, KDL::SolverI::E_SIZE_MISMATCH);
  IkLimits wrong;
  wrong.upper.resize(3);
  const IkSolverHandle bad_limits = makeIkSolver("registry-refuses", kc.chain, wrong);
  EXPECT_EQ(bad_limits.code, KDL::SolverI::E_SIZE_MISMATCH);
  EXPECT_TRUE(contains(bad_limits.error, "3 values for a chain of 6")) << bad_limits.error;
  EXPECT_EQ(calls.load(), before);
}

TEST(SolverRegistry, UnregisteringEndsTheNameNotTheSolversMadeBefore) {
  const KinematicChain kc = chainOf("kr6");
  ASSERT_TRUE(ik::registerSolver("registry-gone", wrapping("kdl-nr-jl")));
  IkSolverHandle h = makeIkSolver("registry-gone", kc);
  ASSERT_TRUE(h);
  EXPECT_TRUE(ik::unregisterSolver("registry-gone"));
  EXPECT_FALSE(ik::unregisterSolver("registry-gone"));
  EXPECT_FALSE(listed("registry-gone"));
  const IkSolverHandle after = makeIkSolver("registry-gone", kc);
  EXPECT_FALSE(after);
  EXPECT_EQ(after.code, 0);  // an unknown name again
  EXPECT_TRUE(contains(after.error, "unknown IK solver 'registry-gone'")) << after.error;
  KDL::JntArray q(6), out(6);
  q(1) = -1.0;
  q(2) = 0.8;
  q(4) = 0.6;
  const KDL::Frame target = fk(kc.chain, q);
  EXPECT_GE(h.solver->CartToJnt(q, target, out), 0);  // the solver made before still works
  EXPECT_LT(test::translationError(fk(kc.chain, out), target), 1e-9);
  // The name can be registered again.
  EXPECT_TRUE(ik::registerSolver("registry-gone", wrapping("kdl-lma")));
  EXPECT_TRUE(ik::unregisterSolver("registry-gone"));
}

TEST(SolverRegistry, AScopedRegistrationRemovesOnlyItsOwn) {
  {
    ik::ScopedSolverRegistration a("registry-scoped", wrapping("kdl-lma"));
    ASSERT_TRUE(a);
    EXPECT_TRUE(listed("registry-scoped"));
    ik::ScopedSolverRegistration moved(std::move(a));
    EXPECT_FALSE(a);  // NOLINT(bugprone-use-after-move): moved from, registers nothing
    EXPECT_TRUE(moved);
    EXPECT_EQ(moved.name(), "registry-scoped");
    const ik::ScopedSolverRegistration refused("registry-scoped", wrapping("kdl-lma"));
    EXPECT_FALSE(refused);
    EXPECT_TRUE(contains(refused.result().message, "already registered")) << refused.result().message;
  }  // `refused` registered nothing, so removes nothing; `moved` removes the name
  EXPECT_FALSE(listed("registry-scoped"));

  // Unregistered and registered again by someone else meanwhile: the scope's end leaves the new one.
  {
    const ik::ScopedSolverRegistration mine("registry-reused", wrapping("kdl-lma"));
    ASSERT_TRUE(mine);
    ASSERT_TRUE(ik::unregisterSolver("registry-reused"));
    ASSERT_TRUE(ik::registerSolver("registry-reused", wrapping("kdl-nr-jl")));
  }
  EXPECT_TRUE(listed("registry-reused"));
  EXPECT_TRUE(ik::unregisterSolver("registry-reused"));
}

// Registering, unregistering, listing and making solvers from several threads at once.
TEST(SolverRegistry, IsThreadSafe) {
  const KinematicChain kc = chainOf("kr6");
  const ik::ScopedSolverRegistration stable("registry-stable", wrapping("kdl-lma"));
  ASSERT_TRUE(stable);
  std::atomic<int> failures{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      const std::string mine = "registry-thread-" + std::to_string(t);
      for (int i = 0; i < 200; ++i) {
        if (!ik::registerSolver(mine, wrapping("kdl-nr-jl"))) ++failures;
        if (!makeIkSolver(mine, kc.chain)) ++failures;
        if (!makeIkSolver("registry-stable", kc.chain)) ++failures;
        const auto names = ik::ikSolverNames();
        if (std::find(names.begin(), names.end(), mine) == names.end()) ++failures;
        if (!ik::unregisterSolver(mine)) ++failures;
      }
    });
  for (auto& th : threads) th.join();
  EXPECT_EQ(failures.load(), 0);
  for (const std::string& n : ik::registeredSolverNames()) EXPECT_FALSE(contains(n, "registry-thread-")) << n;
  EXPECT_TRUE(listed("registry-stable"));
}

TEST(SolverRegistry, TheIkPagesSnippetRegistersOnceAndRefusesTheSecondTime) {
  ASSERT_TRUE(registerWrapped());
  EXPECT_TRUE(makeIkSolver("nr-jl-wrapped", chainOf("kr6")));
  testing::internal::CaptureStderr();
  EXPECT_FALSE(registerWrapped());
  EXPECT_TRUE(contains(testing::internal::GetCapturedStderr(), "'nr-jl-wrapped' is already registered"));
  EXPECT_TRUE(ik::unregisterSolver("nr-jl-wrapped"));
}

TEST(SolverRegistry, TheIkPageShowsTheSnippetVerbatim) {
  std::ifstream self(__FILE__), page(KUKA_KDL_SOURCE_DIR "/docs/ik.md");
  std::stringstream a, b;
  a << self.rdbuf();
  b << page.rdbuf();
  const std::string text = a.str(), begin = "  // docs/ik.md begin\n", end = "  // docs/ik.md end";
  const std::size_t from = text.find(begin) + begin.size();
  std::string snippet;  // without the function body's indentation
  std::istringstream lines(text.substr(from, text.find(end, from) - from));
  for (std::string line; std::getline(lines, line);)
    snippet += line.substr(std::min<std::size_t>(2, line.size())) + "\n";
  ASSERT_GT(snippet.size(), 100u);
  EXPECT_TRUE(contains(b.str(), snippet)) << "docs/ik.md must show, verbatim:\n" << snippet;
}

}  // namespace
}  // namespace kuka_kdl
