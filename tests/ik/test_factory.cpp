// Solvers by name: every one reaches the target, they agree with each other, and KUKA Status/Turn
// selects the configuration a controller would take.
#include <kuka_kdl/conventions/status_turn.hpp>
#include <kuka_kdl/ik/chainiksolverpos_analytic.hpp>
#include <kuka_kdl/ik/factory.hpp>

#include "support/test_support.hpp"

#include <gtest/gtest.h>
#include <kdl/chainfksolverpos_recursive.hpp>

#include <cstdio>
#include <limits>
#include <string>
#include <random>

namespace kuka_kdl {
namespace {

using test::chainOf;
using test::fk;

TEST(IkFactory, NamesAndErrors) {
  const KinematicChain kc = chainOf("kr16ks");
  for (const auto& name : ik::ikSolverNames()) {
    const IkSolverHandle h = makeIkSolver(name, kc);
    EXPECT_TRUE(h) << name << ": " << h.error;
  }
  const IkSolverHandle unknown = makeIkSolver("ikfast", kc);
  EXPECT_FALSE(unknown);
  EXPECT_NE(unknown.error.find("unknown IK solver 'ikfast'"), std::string::npos);
  const KinematicChain short_chain = RobotModel::fromFile(test::urdfPath("kr16ks.urdf")).chain("base_link", "link_3");
  const IkSolverHandle not_opw = makeIkSolver("opw", short_chain);
  EXPECT_FALSE(not_opw);
  EXPECT_NE(not_opw.error.find("six_revolute_joints"), std::string::npos) << not_opw.error;
  IkLimits bad;
  bad.lower.resize(3);
  EXPECT_FALSE(makeIkSolver("kdl-nr-jl", kc.chain, bad));
}

TEST(IkFactory, SolversOwnTheirChain) {
  IkSolverHandle h;
  {
    const KinematicChain kc = chainOf("kr6");
    h = makeIkSolver("kdl-nr-jl", kc);
  }  // kc is gone
  KDL::JntArray q(6), out(6);
  q(1) = -1.2;
  q(2) = 1.0;
  q(4) = 0.5;
  const KinematicChain again = chainOf("kr6");
  const KDL::Frame target = fk(again.chain, q);
  KDL::JntArray seed = q;
  seed(0) += 0.05;
  EXPECT_GE(h.solver->CartToJnt(seed, target, out), 0);
  EXPECT_LT(test::translationError(fk(again.chain, out), target), 1e-9);
}

TEST(IkFactory, EveryBuiltinSolverSaysNonFiniteInputForNanOrInfTargetsAndSeeds) {
  // Issue 23: KDL's numeric solvers (kdl-nr-jl, kdl-lma) iterated on NaN and returned their own -5;
  // every built-in method returns the documented E_NON_FINITE_INPUT (-104) and its text, and leaves the
  // output as it was. A size mismatch is still E_SIZE_MISMATCH.
  const KinematicChain kc = chainOf("kr16ks");
  KDL::JntArray q(6);
  q(1) = -1.2, q(2) = 1.0, q(4) = 0.5;
  const KDL::Frame good = fk(kc.chain, q);
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  for (const std::string name : {"opw", "paul", "quadratic", "kdl-nr-jl", "kdl-lma"}) {
    SCOPED_TRACE(name);
    const IkSolverHandle h = makeIkSolver(name, kc);
    ASSERT_TRUE(h) << h.error;
    for (const double bad : {nan, inf, -inf}) {
      KDL::Frame target = good;
      target.p(2) = bad;
      KDL::Frame rotation = good;
      rotation.M(1, 1) = bad;
      KDL::JntArray seed = q, out(6);
      out(0) = 7;
      for (const KDL::Frame* f : {&target, &rotation}) {
        EXPECT_EQ(h.solver->CartToJnt(q, *f, out), ChainIkSolverPos_Analytic::E_NON_FINITE_INPUT);
        EXPECT_EQ(h.solver->getError(), ChainIkSolverPos_Analytic::E_NON_FINITE_INPUT);
      }
      seed(3) = bad;
      EXPECT_EQ(h.solver->CartToJnt(seed, good, out), ChainIkSolverPos_Analytic::E_NON_FINITE_INPUT);
      EXPECT_EQ(out(0), 7);
      EXPECT_NE(std::string(h.solver->strError(ChainIkSolverPos_Analytic::E_NON_FINITE_INPUT)).find("NaN or Inf"),
                std::string::npos);
    }
    KDL::JntArray small(5), out(6);
    EXPECT_EQ(h.solver->CartToJnt(small, good, out), KDL::SolverI::E_SIZE_MISMATCH);
    EXPECT_GE(h.solver->CartToJnt(q, good, out), 0);  // the same solver still solves
  }
}

class AllSolvers : public ::testing::TestWithParam<std::string> {};

// From a seed 0.1 rad away, KDL's numeric solvers converge to the closed form's nearest branch.
TEST_P(AllSolvers, AgreeWithTheClosedFormFromNearbySeeds) {
  SCOPED_TRACE(test::seedTrace());
  const KinematicChain kc = chainOf(GetParam());
  IkSolverHandle opw = makeIkSolver("opw", kc);
  IkSolverHandle nr = makeIkSolver("kdl-nr-jl", kc);
  IkSolverHandle lma = makeIkSolver("kdl-lma", kc);
  std::mt19937_64 rng(test::testSeed() + 21);
  int agreed = 0, same_nr = 0, same_lma = 0;
  double worst_nr = 0, worst_nr_rot = 0, worst_lma = 0, worst_lma_rot = 0;
  const int n = test::testSamples(2000);
  for (int s = 0; s < n; ++s) {
    KDL::JntArray q(6), seed(6), a(6), b(6), c(6);
    for (unsigned i = 0; i < 6; ++i) {
      // Stay 0.15 rad inside the limits so that the seed is in them too, and away from A5 = 0.
      q(i) = std::uniform_real_distribution<double>(kc.joints[i].limits.lower + 0.15,
                                                    kc.joints[i].limits.upper - 0.15)(rng);
      seed(i) = q(i) + (i % 2 ? 0.1 : -0.1);
    }
    // Away from the wrist, elbow and shoulder singularities, where another branch can be nearer the
    // seed and the numeric solvers' joint error grows: |sin A5| >= 0.2, A3 0.3 rad from stretched,
    // the wrist centre 0.15 m from the A1 axis.
    const ik::OpwModel& m = opw.analytic()->model();
    const double t2 = m.sign[1] * q(1) + m.offset[1], t23 = t2 + m.sign[2] * q(2) + m.offset[2];
    const double radius = m.g.a1 + m.g.c2 * std::cos(t2) + m.forearmLength() * std::cos(t23 + m.forearmAngle());
    if (std::abs(std::sin(q(4))) < 0.2 || std::abs(q(2) - m.q3Stretched()) < 0.3 || std::abs(radius) < 0.15) continue;
    const KDL::Frame target = fk(kc.chain, q);
    ASSERT_GE(opw.solver->CartToJnt(seed, target, a), 0);
    const int rn = nr.solver->CartToJnt(seed, target, b);
    const int rl = lma.solver->CartToJnt(seed, target, c);
    ASSERT_GE(rn, 0) << "sample " << s << ": " << nr.solver->strError(rn);
    ASSERT_GE(rl, 0) << "sample " << s << ": " << lma.solver->strError(rl);
    // Every numeric solution is one of the closed form's branches (mod 2π; to 1e-3 rad, as the numeric
    // solvers' 1e-6 rad orientation floor grows in joint space where the Jacobian is poorly
    // conditioned); from a seed this near, almost always the nearest one (Newton may jump branches).
    ik::IkSolutionSet all;
    opw.analytic()->CartToJntAll(target, all, &seed);
    const auto branchOf = [&](const KDL::JntArray& x) {
      for (const auto& sol : all.solutions) {
        bool same = sol.valid;
        for (unsigned i = 0; i < 6 && same; ++i) same = std::abs(std::remainder(sol.q[i] - x(i), 2 * M_PI)) < 1e-3;
        if (same) return static_cast<int>(sol.branch);
      }
      return -1;
    };
    const int ba = branchOf(a), bb = branchOf(b), bc = branchOf(c);
    ASSERT_GE(ba, 0);
    EXPECT_GE(bb, 0) << "nr-jl, sample " << s;
    EXPECT_GE(bc, 0) << "lma, sample " << s;
    same_nr += bb == ba;
    same_lma += bc == ba;
    for (unsigned i = 0; i < 6; ++i) EXPECT_NEAR(a(i), q(i), 1e-9);
    worst_nr = std::max(worst_nr, test::translationError(fk(kc.chain, b), target));
    worst_nr_rot = std::max(worst_nr_rot, test::rotationError(fk(kc.chain, b), target));
    worst_lma = std::max(worst_lma, test::translationError(fk(kc.chain, c), target));
    worst_lma_rot = std::max(worst_lma_rot, test::rotationError(fk(kc.chain, c), target));
    ++agreed;
  }
  EXPECT_GT(agreed, n / 2);
  std::printf(
      "%d targets: kdl-nr-jl on the nearest branch %d times, worst error %.3g m %.3g rad; "
      "kdl-lma %d times, %.3g m %.3g rad\n",
      agreed, same_nr, worst_nr, worst_nr_rot, same_lma, worst_lma, worst_lma_rot);
  EXPECT_GT(same_nr, agreed * 95 / 100);
  EXPECT_GT(same_lma, agreed * 95 / 100);
  // What KDL's numeric solvers achieve even with eps = 1e-12: positions to 1e-12 m, orientations only
  // to ~1e-6 rad, because KDL::diff() takes its rotation error from Rotation::GetRot(), which returns
  // zero below KDL::epsilon (1e-6 rad). The closed form has no such floor (docs/ik.md).
  EXPECT_LT(worst_nr, 1e-10);
  EXPECT_LT(worst_lma, 1e-10);
  EXPECT_LT(worst_nr_rot, 2e-6);
  EXPECT_LT(worst_lma_rot, 2e-6);
}

TEST_P(AllSolvers, StatusAndTurnGiveBackTheConfiguration) {
  SCOPED_TRACE(test::seedTrace());
  const KinematicChain kc = chainOf(GetParam());
  IkSolverHandle h = makeIkSolver("opw", kc);
  ChainIkSolverPos_Analytic& opw = *h.analytic();
  std::mt19937_64 rng(test::testSeed() + 23);
  for (int s = 0; s < test::testSamples(5000); ++s) {
    KDL::JntArray q(6), out(6);
    bool clear = true;
    for (unsigned i = 0; i < 6; ++i) {
      q(i) = std::uniform_real_distribution<double>(kc.joints[i].limits.lower, kc.joints[i].limits.upper)(rng);
      clear = clear && std::abs(q(i)) > 1e-6;
    }
    if (!clear || std::abs(std::sin(q(4))) < 1e-3) continue;
    const KDL::Frame target = fk(kc.chain, q);
    ik::IkSolutionSet all;
    opw.CartToJntAll(target, all, &q);
    int status = -1;
    for (const auto& sol : all.solutions) {
      bool same = sol.valid;
      for (unsigned i = 0; i < 6 && same; ++i) same = std::abs(std::remainder(sol.q[i] - q(i), 2 * M_PI)) < 1e-8;
      if (same) status = sol.status;
    }
    ASSERT_GE(status, 0);
    ASSERT_GE(
        opw.CartToJntStatusTurn(target, static_cast<std::uint8_t>(status), conventions::kukaTurn(q.data.data()), out),
        0);
    for (unsigned i = 0; i < 6; ++i) ASSERT_NEAR(out(i), q(i), 1e-8) << "sample " << s << " joint " << i;
  }
}

INSTANTIATE_TEST_SUITE_P(Models, AllSolvers, ::testing::Values("kr16ks", "kr6"));

}  // namespace
}  // namespace kuka_kdl
