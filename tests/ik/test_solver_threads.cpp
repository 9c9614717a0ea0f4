// Threads: separate solver instances on separate threads, built from one shared chain, must not race
// (run under ThreadSanitizer by `bash tools/dev.sh tsan`, label "threads") and must give exactly the
// results of one thread. One instance is not shareable between threads (see chainiksolverpos_analytic.hpp).
#include <kuka_kdl/ik/batch.hpp>
#include <kuka_kdl/ik/factory.hpp>
#include <kuka_kdl/model/robot_model.hpp>

#include "support/test_support.hpp"

#include <gtest/gtest.h>
#include <kdl/chainfksolverpos_recursive.hpp>

#include <random>
#include <thread>
#include <vector>

namespace kuka_kdl {
namespace {

constexpr int kThreads = 4;

struct Case {
  const char* model;
  const char* solver;
  int targets;  // the numeric solvers are slow: fewer targets, seeded near the answer
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.model << " " << c.solver;
}

class SolverThreads : public ::testing::TestWithParam<Case> {};

// Everything one thread computes, in order: CartToJnt codes and q, and for the closed forms every
// branch of CartToJntAll and the CartToJntStatusTurn answer for the Status/Turn of branch 0.
std::vector<double> solveAll(const KinematicChain& kc, const std::string& name, const std::vector<KDL::Frame>& targets,
                             const std::vector<KDL::JntArray>& seeds) {
  std::vector<double> out;
  IkSolverHandle h = makeIkSolver(name, kc);  // its own instance (and its own copy of the chain)
  if (!h) {
    out.push_back(-1e300);
    return out;
  }
  KDL::JntArray q(6);
  for (std::size_t k = 0; k < targets.size(); ++k) {
    out.push_back(h.solver->CartToJnt(seeds[k], targets[k], q));
    for (unsigned i = 0; i < 6; ++i) out.push_back(q(i));
    if (ChainIkSolverPos_Analytic* a = h.analytic()) {
      ik::IkSolutionSet set;
      out.push_back(a->CartToJntAll(targets[k], set, &seeds[k]));
      for (const auto& s : set.solutions) {
        out.push_back(s.valid + 2 * s.in_limits + 4 * s.status + 32 * s.turn);
        out.insert(out.end(), s.q.begin(), s.q.end());
      }
      out.push_back(a->CartToJntStatusTurn(targets[k], set.solutions[0].status, set.solutions[0].turn, q));
      for (unsigned i = 0; i < 6; ++i) out.push_back(q(i));
    }
  }
  return out;
}

TEST_P(SolverThreads, SeparateInstancesOnOneChainAgreeWithOneThread) {
  const Case c = GetParam();
  SCOPED_TRACE(test::seedTrace());
  const RobotModel model = RobotModel::fromFile(test::urdfPath(std::string(c.model) + ".urdf"));
  const KinematicChain kc = model.chain("base_link", "flange");  // shared, read-only, by every thread
  std::mt19937_64 rng(test::testSeed());
  std::vector<KDL::Frame> targets;
  std::vector<KDL::JntArray> seeds;
  {
    KDL::Chain copy = kc.chain;  // FK on the test's own copy (KDL::Joint::pose writes a cache)
    KDL::ChainFkSolverPos_recursive fk(copy);
    for (int k = 0; k < c.targets; ++k) {
      KDL::JntArray q(6), seed(6);
      for (unsigned i = 0; i < 6; ++i) {
        const double lo = std::max(-3.0, kc.joints[i].limits.lower), hi = std::min(3.0, kc.joints[i].limits.upper);
        q(i) = std::uniform_real_distribution<double>(lo, hi)(rng);
        seed(i) = q(i) + std::uniform_real_distribution<double>(-0.05, 0.05)(rng);
      }
      KDL::Frame f;
      ASSERT_GE(fk.JntToCart(q, f), 0);
      targets.push_back(f);
      seeds.push_back(seed);
    }
  }
  const std::vector<double> reference = solveAll(kc, c.solver, targets, seeds);
  ASSERT_GT(reference.size(), 1u) << c.solver << " could not be made";
  std::vector<std::vector<double>> results(kThreads);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] { results[t] = solveAll(kc, c.solver, targets, seeds); });
  for (auto& t : threads) t.join();
  for (int t = 0; t < kThreads; ++t) EXPECT_EQ(results[t], reference) << "thread " << t;
}

INSTANTIATE_TEST_SUITE_P(Ik, SolverThreads,
                         ::testing::Values(Case{"kr16ks", "opw", 500}, Case{"kr16ks", "paul", 300},
                                           Case{"kr16ks", "quadratic", 300}, Case{"kr6", "opw", 500},
                                           Case{"kr6", "kdl-lma", 20}, Case{"kr6", "kdl-nr-jl", 20}),
                         [](const ::testing::TestParamInfo<Case>& i) {
                           std::string n = std::string(i.param.model) + "_" + i.param.solver;
                           for (char& ch : n)
                             if (ch == '-') ch = '_';
                           return n;
                         });

// The batch API on worker threads, and two batches at once on ONE solver (the batch only reads it):
// the same answers as one thread, and no race for ThreadSanitizer to find.
TEST(BatchThreads, WorkersAndConcurrentBatchesOnOneSolverAgreeWithOneThread) {
  SCOPED_TRACE(test::seedTrace());
  const RobotModel model = RobotModel::fromFile(test::urdfPath("kr16ks.urdf"));
  const KinematicChain kc = model.chain("base_link", "tool0");
  ChainIkSolverPos_OPW solver(kc.chain, kc.lowerLimits(), kc.upperLimits());
  std::mt19937_64 rng(test::testSeed());
  std::vector<KDL::Frame> targets;
  std::vector<double> seeds;
  {
    KDL::Chain copy = kc.chain;
    KDL::ChainFkSolverPos_recursive fk(copy);
    for (int k = 0; k < 3000; ++k) {
      KDL::JntArray q(6);
      for (unsigned i = 0; i < 6; ++i) {
        q(i) = std::uniform_real_distribution<double>(kc.joints[i].limits.lower, kc.joints[i].limits.upper)(rng);
        seeds.push_back(q(i) + 0.05);
      }
      KDL::Frame f;
      ASSERT_GE(fk.JntToCart(q, f), 0);
      targets.push_back(f);
    }
  }
  const auto run = [&](unsigned threads, std::vector<double>& q, std::vector<int>& codes) {
    q.assign(6 * targets.size(), 0.0);
    codes.assign(targets.size(), 0);
    ik::BatchOptions o;
    o.threads = threads;
    std::vector<ik::IkSolutionSet> all(targets.size());
    std::vector<int> all_codes(targets.size());
    ik::solveAllBatch(solver, targets.data(), targets.size(), all.data(), all_codes.data(), {}, o);
    ik::solveNearestBatch(solver, targets.data(), targets.size(), {seeds.data(), targets.size()}, q.data(),
                          codes.data(), o);
    for (std::size_t k = 0; k < all.size(); ++k) {  // fold the all-solutions answer into the compared values
      codes[k] += 1000 * all_codes[k];
      for (const auto& s : all[k].solutions) q.push_back(s.q[0] + s.q[5] + s.status + s.in_limits);
    }
  };
  std::vector<double> q1, qa, qb;
  std::vector<int> c1, ca, cb;
  run(1, q1, c1);
  std::thread other([&] { run(2, qa, ca); });
  run(2, qb, cb);
  other.join();
  EXPECT_EQ(qa, q1);
  EXPECT_EQ(qb, q1);
  EXPECT_EQ(ca, c1);
  EXPECT_EQ(cb, c1);
}

}  // namespace
}  // namespace kuka_kdl
