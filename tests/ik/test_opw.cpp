// ChainIkSolverPos_OPW: parameters measured on the chain, exact round trips on random configurations,
// singularities, limits and 2π variants, metrics, and KDL's error-code contract.
#include <kuka_kdl/ik/chainiksolverpos_opw.hpp>
#include <kuka_kdl/model/robot_model.hpp>
// The private kernel's model (src/ik/kernels/opw_kernel.hpp: what a solver derives from the public OpwModel):
// tests/CMakeLists.txt gives the IK tests the source root as an include path for the kernels' tests.
#include <kuka_kdl/core/constants.hpp>
#include <kuka_kdl/core/conversions.hpp>
#include "src/ik/kernels/opw_kernel.hpp"

#include "support/test_support.hpp"

#include <gtest/gtest.h>
#include <kdl/chainfksolverpos_recursive.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <thread>

namespace kuka_kdl {
namespace {

using core::kDeg;

struct Arm {
  KinematicChain kc;
  explicit Arm(const std::string& model, const std::string& tip = "tool0")
      : kc(RobotModel::fromFile(test::urdfPath(model + ".urdf")).chain("base_link", tip)) {}
  ChainIkSolverPos_OPW solver(ik::DistanceMetric metric = ik::DistanceMetric::l2) const {
    ChainIkSolverPos_OPW::Options o;
    o.metric = metric;
    return ChainIkSolverPos_OPW(kc.chain, kc.lowerLimits(), kc.upperLimits(), kc.velocityLimits(), o);
  }
  KDL::Frame fk(const double* q) const {
    KDL::JntArray j(6);
    for (unsigned i = 0; i < 6; ++i) j(i) = q[i];
    KDL::Frame f;
    KDL::ChainFkSolverPos_recursive(kc.chain).JntToCart(j, f);
    return f;
  }
  KDL::Frame fk(const KDL::JntArray& q) const { return fk(q.data.data()); }
};

double angleDiff(double a, double b) {
  return std::abs(std::remainder(a - b, 2 * M_PI));
}

// Round trips on \p n seeded random configurations, each joint uniform in [lo_i, hi_i]: every valid
// branch reaches the target to 1e-10 m and rad, and off the singular set the generating configuration
// is one of the branches and CartToJnt seeded with it gives it back.
void expectExactRoundTrips(const KDL::Chain& chain, ChainIkSolverPos_OPW& solver, const double* lo, const double* hi,
                           std::uint64_t seed, int n) {
  KDL::ChainFkSolverPos_recursive fk(chain);
  const auto forward = [&fk](const double* q) {
    KDL::JntArray j(6);
    for (unsigned i = 0; i < 6; ++i) j(i) = q[i];
    KDL::Frame f;
    fk.JntToCart(j, f);
    return f;
  };
  std::mt19937_64 rng(seed);
  int regular = 0;
  double worst_p = 0, worst_r = 0;
  ik::IkSolutionSet all;
  KDL::JntArray q(6), q_out(6);
  for (int s = 0; s < n; ++s) {
    for (unsigned i = 0; i < 6; ++i) q(i) = std::uniform_real_distribution<double>(lo[i], hi[i])(rng);
    const KDL::Frame target = forward(q.data.data());
    const int code = solver.CartToJntAll(target, all, &q);
    ASSERT_GE(code, 0) << "sample " << s;
    bool found = false;
    for (const ik::IkSolution& sol : all.solutions) {
      if (!sol.valid) continue;
      const KDL::Frame f = forward(sol.q.data());
      worst_p = std::max(worst_p, test::translationError(f, target));
      worst_r = std::max(worst_r, test::rotationError(f, target));
      bool same = true;
      for (unsigned i = 0; i < 6; ++i) same = same && angleDiff(sol.q[i], q(i)) < 1e-7;
      found = found || same;
    }
    // Off the singular set, the generating configuration is one of the branches.
    const bool near_singular =
        std::abs(std::sin(q(4))) < 1e-3 || all.solutions[0].singular || all.solutions[4].singular;
    if (!near_singular) {
      ++regular;
      ASSERT_TRUE(found) << "sample " << s;
      // And CartToJnt seeded with it gives it back.
      ASSERT_GE(solver.CartToJnt(q, target, q_out), 0);
      for (unsigned i = 0; i < 6; ++i) ASSERT_NEAR(q_out(i), q(i), 1e-7) << "sample " << s << " joint " << i;
    }
  }
  EXPECT_LT(worst_p, 1e-10);
  EXPECT_LT(worst_r, 1e-10);
  EXPECT_GT(regular, n * 9 / 10);
}

class OpwModels : public ::testing::TestWithParam<std::string> {};

TEST_P(OpwModels, ParametersAreMeasuredOnTheChain) {
  const Arm arm(GetParam(), "flange");
  const ik::OpwExtraction e = ik::extractOpwModel(arm.kc.chain);
  ASSERT_TRUE(e.ok) << e.property << ": " << e.message;
  const ik::OpwGeometry& g = e.model.g;
  EXPECT_NEAR(g.c1, 0.675, 1e-12);
  EXPECT_NEAR(g.a1, 0.260, 1e-12);
  EXPECT_NEAR(g.c2, 0.680, 1e-12);
  EXPECT_NEAR(g.a2, 0.035, 1e-12);
  EXPECT_NEAR(g.c3, 0.670, 1e-12);
  EXPECT_NEAR(g.b, 0.0, 1e-12);
  EXPECT_NEAR(g.c4, GetParam() == "kr6" ? 0.115 : 0.158, 1e-12);
  EXPECT_EQ(e.model.sign, (std::array<double, 6>{-1, 1, 1, -1, 1, -1}));
  for (double o : e.model.offset) EXPECT_NEAR(o, 0.0, 1e-12);
  EXPECT_LT(e.fk_residual, 1e-13);
  // KUKA Status bit 1 flips at φ = atan2(−a2, c3) ≈ −2.99° (docs/kuka_data.md §3).
  EXPECT_NEAR(e.model.q3Stretched(), std::atan2(-0.035, 0.670), 1e-12);
  // To tool0 the same arm, and the REP-199 rotation becomes the tool transform.
  const ik::OpwExtraction t = ik::extractOpwModel(Arm(GetParam(), "tool0").kc.chain);
  ASSERT_TRUE(t.ok);
  EXPECT_NEAR(t.model.g.c4, g.c4, 1e-12);
  EXPECT_LT((t.model.tool.linear() - Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix())
                .cwiseAbs()
                .maxCoeff(),
            1e-12);
}

TEST_P(OpwModels, RandomRoundTripsAreExact) {
  SCOPED_TRACE(test::seedTrace());
  const Arm arm(GetParam());
  ChainIkSolverPos_OPW solver = arm.solver();
  double lo[6], hi[6];
  for (unsigned i = 0; i < 6; ++i) lo[i] = arm.kc.joints[i].limits.lower, hi[i] = arm.kc.joints[i].limits.upper;
  expectExactRoundTrips(arm.kc.chain, solver, lo, hi, test::testSeed() + 3, test::testSamples(100000));
}

TEST_P(OpwModels, StatusAndTurnAtHome) {
  const Arm arm(GetParam());
  ChainIkSolverPos_OPW solver = arm.solver();
  const double home[6] = {0, -90 * kDeg, 90 * kDeg, 0, 30 * kDeg, 0};
  ik::IkSolutionSet all;
  ASSERT_GE(solver.CartToJntAll(arm.fk(home), all), 0);
  int matches = 0;
  for (const ik::IkSolution& s : all.solutions) {
    bool same = s.valid;
    for (int i = 0; i < 6 && same; ++i) same = angleDiff(s.q[i], home[i]) < 1e-9;
    if (!same) continue;
    ++matches;
    EXPECT_EQ(s.status, 2);  // front, A3 above φ, A5 >= 0
    EXPECT_EQ(s.turn, 2);    // A2 < 0
    EXPECT_EQ(s.branch, 2);  // shoulder 0, elbow 1, wrist 0
    EXPECT_TRUE(s.in_limits);
  }
  EXPECT_EQ(matches, 1);
  // Every branch has a distinct status (off singularities).
  for (int a = 0; a < 8; ++a)
    for (int b = a + 1; b < 8; ++b)
      if (all.solutions[a].valid && all.solutions[b].valid) EXPECT_NE(all.solutions[a].status, all.solutions[b].status);
}

INSTANTIATE_TEST_SUITE_P(Models, OpwModels, ::testing::Values("kr16ks", "kr6"));

TEST(OpwSingularities, WristExactlyAndNearlySingular) {
  const Arm arm("kr16ks");
  ChainIkSolverPos_OPW solver = arm.solver();
  for (const double a5 : {0.0, 1e-9, -1e-9, 1e-7}) {
    const double q[6] = {0.3, -1.2, 1.1, 0.7, a5, -0.4};
    const KDL::Frame target = arm.fk(q);
    KDL::JntArray seed(6), out(6);
    for (unsigned i = 0; i < 6; ++i) seed(i) = q[i];
    const int code = solver.CartToJnt(seed, target, out);
    EXPECT_EQ(code, ChainIkSolverPos_OPW::W_SINGULAR + ik::kWristSingular) << a5;
    EXPECT_LT(test::translationError(arm.fk(out), target), 1e-10) << a5;
    EXPECT_LT(test::rotationError(arm.fk(out), target), 1e-10) << a5;
    EXPECT_NEAR(out(3) + out(5), q[3] + q[5], 1e-6) << a5;  // only A4 + A6 is defined
    ik::IkSolutionSet all;
    EXPECT_GT(solver.CartToJntAll(target, all, &seed), ChainIkSolverPos_OPW::W_SINGULAR);
    for (const auto& s : all.solutions)
      if (s.valid) {
        for (double v : s.q) EXPECT_TRUE(std::isfinite(v));
        EXPECT_LT(test::translationError(arm.fk(s.q.data()), target), 1e-10);
        EXPECT_LT(test::rotationError(arm.fk(s.q.data()), target), 1e-10);
      }
  }
}

TEST(OpwSingularities, ShoulderWristCentreOnTheA1Axis) {
  const Arm arm("kr16ks", "flange");
  ChainIkSolverPos_OPW solver = arm.solver();
  // Wrist centre straight above A1 at 1.6 m, tool pointing along +x: flange = W + c4·x.
  const KDL::Frame target(KDL::Rotation::Identity(), KDL::Vector(0.158, 0, 1.6));
  KDL::JntArray seed(6), out(6);
  seed(0) = 0.4;
  seed(1) = -1.5;
  seed(2) = 0.5;
  const int code = solver.CartToJnt(seed, target, out);
  ASSERT_GT(code, ChainIkSolverPos_OPW::W_SINGULAR);
  EXPECT_TRUE((code - ChainIkSolverPos_OPW::W_SINGULAR) & ik::kShoulderSingular);
  EXPECT_LT(test::translationError(arm.fk(out), target), 1e-10);
  EXPECT_LT(test::rotationError(arm.fk(out), target), 1e-10);
  // A1 is free and chosen by the metric (the brute-force check is tests/ik/test_ik_edges.cpp): no
  // farther from the seed than the solution with the seed's own A1, which a solver whose A1 range is
  // that single value must return.
  KDL::JntArray lo = arm.kc.lowerLimits(), hi = arm.kc.upperLimits();
  lo(0) = hi(0) = 0.4;
  ChainIkSolverPos_OPW pinned(arm.kc.chain, lo, hi);
  KDL::JntArray at_seed(6);
  ASSERT_GE(pinned.CartToJnt(seed, target, at_seed), 0);
  EXPECT_NEAR(at_seed(0), 0.4, 1e-12);
  const auto cost = [&](const KDL::JntArray& q) {
    double c = 0;
    for (unsigned i = 0; i < 6; ++i) c += (q(i) - seed(i)) * (q(i) - seed(i));
    return c;
  };
  EXPECT_LE(cost(out), cost(at_seed) + 1e-12);
  EXPECT_GT(std::abs(out(0) - 0.4), 1e-3);  // here the nearest is elsewhere: the wrist moves less
}

TEST(OpwSingularities, ElbowFullyStretched) {
  const Arm arm("kr6");
  ChainIkSolverPos_OPW solver = arm.solver();
  const double q[6] = {0.2, -0.8, std::atan2(-0.035, 0.670), 0.3, 0.9, 0.1};
  const KDL::Frame target = arm.fk(q);
  KDL::JntArray seed(6), out(6);
  const int code = solver.CartToJnt(seed, target, out);
  ASSERT_GT(code, ChainIkSolverPos_OPW::W_SINGULAR);
  EXPECT_TRUE((code - ChainIkSolverPos_OPW::W_SINGULAR) & ik::kElbowSingular);
  EXPECT_LT(test::translationError(arm.fk(out), target), 1e-10);
}

TEST(OpwLimits, OutOfReachAndOutsideLimits) {
  const Arm arm("kr16ks");
  ChainIkSolverPos_OPW solver = arm.solver();
  KDL::JntArray seed(6), out(6);
  out(0) = 42;
  EXPECT_EQ(solver.CartToJnt(seed, KDL::Frame(KDL::Vector(3.0, 0, 1)), out), ChainIkSolverPos_OPW::E_OUT_OF_REACH);
  EXPECT_EQ(out(0), 42);  // untouched
  ik::IkSolutionSet all;
  EXPECT_EQ(solver.CartToJntAll(KDL::Frame(KDL::Vector(0, 0, 3.0)), all), ChainIkSolverPos_OPW::E_OUT_OF_REACH);
  EXPECT_EQ(all.valid_count, 0);
  for (const auto& s : all.solutions)
    for (double v : s.q) EXPECT_EQ(v, 0.0);
  // Reachable, but only with A2 beyond +35 deg: the arm pointing far down in front.
  const double low[6] = {0, 80 * kDeg, 0, 0, 0, 0};
  EXPECT_EQ(solver.CartToJnt(seed, arm.fk(low), out), ChainIkSolverPos_OPW::E_NO_SOLUTION_IN_LIMITS);
  ChainIkSolverPos_OPW unlimited(arm.kc.chain);
  EXPECT_GE(unlimited.CartToJnt(seed, arm.fk(low), out), 0);
}

TEST(OpwLimits, TwoPiVariantsOfTheWristAxes) {
  const Arm arm("kr16ks");
  ChainIkSolverPos_OPW solver = arm.solver();
  const double q[6] = {0.1, -1.0, 1.2, 300 * kDeg, 0.8, -320 * kDeg};
  const KDL::Frame target = arm.fk(q);
  KDL::JntArray seed(6), out(6);
  for (unsigned i = 0; i < 6; ++i) seed(i) = q[i] + 0.05;
  ASSERT_EQ(solver.CartToJnt(seed, target, out), 0);
  for (unsigned i = 0; i < 6; ++i) EXPECT_NEAR(out(i), q[i], 1e-9) << i;
  // From a seed at zero the wrapped values are nearer.
  KDL::JntArray zero(6);
  ASSERT_EQ(solver.CartToJnt(zero, target, out), 0);
  EXPECT_NEAR(out(3), 300 * kDeg - 2 * M_PI, 1e-9);
  EXPECT_NEAR(out(5), -320 * kDeg + 2 * M_PI, 1e-9);
}

// Brute force over the 8 branches and the 2π variants k ∈ {−2..2} of every joint: an independent
// check of the nearest-seed selection for each metric.
TEST(OpwLimits, NearestVariantIsTheBruteForceOne) {
  SCOPED_TRACE(test::seedTrace());
  std::mt19937_64 rng(test::testSeed() + 5);
  std::uniform_real_distribution<double> value(-M_PI, M_PI), ref(-8.0, 8.0), bound(0.5, 7.0);
  for (int s = 0; s < 20000; ++s) {
    const double v = value(rng), r = ref(rng), lo = s % 5 == 0 ? -INFINITY : -bound(rng),
                 hi = s % 7 == 0 ? INFINITY : bound(rng);
    double best = NAN;
    for (int k = -3; k <= 3; ++k) {
      const double c = v + 2 * M_PI * k;
      if (c >= lo && c <= hi && !(std::abs(c - r) >= std::abs(best - r))) best = c;
    }
    double got = 42;
    ASSERT_EQ(ik::nearestVariant(v, r, lo, hi, &got), !std::isnan(best)) << v << " " << r << " " << lo << " " << hi;
    if (std::isnan(best))
      ASSERT_EQ(got, 42);  // unchanged
    else
      ASSERT_NEAR(got, best, 1e-12) << v << " " << r << " " << lo << " " << hi;
  }
  double out = 0;
  EXPECT_TRUE(ik::nearestVariant(1.0 + 1e-13, 0.0, -1.0, 1.0, &out));  // rounding past a limit: on it
  EXPECT_EQ(out, 1.0);
  EXPECT_FALSE(ik::nearestVariant(2.0, 0.0, -1.0, 1.0, &out));
  // Past a limit by more than the tolerance, but another turn fits.
  EXPECT_TRUE(ik::nearestVariant(-1.0 - 5e-12, 0.0, -1.0, 10.0, &out));
  EXPECT_NEAR(out, -1.0 - 5e-12 + 2 * M_PI, 1e-15);
  EXPECT_TRUE(ik::nearestVariant(1.0 + 5e-12, 0.0, -10.0, 1.0, &out));
  EXPECT_NEAR(out, 1.0 + 5e-12 - 2 * M_PI, 1e-15);
}

// The other wrist is θ4 + π, −θ5, θ6 + π; with A4 or A6 at exactly 0 a rounding residue of either sign
// must not put the flipped value at −π, outside (−π, π], which would also set its Turn bit.
TEST(OpwLimits, FlippedWristStaysInsideMinusPiPi) {
  SCOPED_TRACE(test::seedTrace());
  const Arm arm("kr16ks");
  ChainIkSolverPos_OPW solver = arm.solver();
  std::mt19937_64 rng(test::testSeed() + 9);
  ik::IkSolutionSet all;
  KDL::JntArray q(6);
  for (int s = 0; s < 2000; ++s) {
    for (unsigned i = 0; i < 6; ++i)
      q(i) = std::uniform_real_distribution<double>(arm.kc.joints[i].limits.lower, arm.kc.joints[i].limits.upper)(rng);
    q(s % 2 == 0 ? 3 : 5) = 0.0;
    ASSERT_GE(solver.CartToJntAll(arm.fk(q), all, &q), 0);
    for (const ik::IkSolution& sol : all.solutions) {
      if (!sol.valid) continue;
      for (unsigned i : {3u, 5u}) {
        ASSERT_GT(sol.q[i], -M_PI) << "sample " << s << " branch " << int(sol.branch) << " A" << i + 1;
        ASSERT_LE(sol.q[i], M_PI);
        ASSERT_EQ((sol.turn >> i) & 1u, sol.q[i] < 0 ? 1u : 0u);
      }
    }
  }
}

TEST(OpwMetrics, CartToJntIsTheBruteForceOptimum) {
  SCOPED_TRACE(test::seedTrace());
  const Arm arm("kr16ks");
  const KDL::JntArray lo = arm.kc.lowerLimits(), hi = arm.kc.upperLimits(), v = arm.kc.velocityLimits();
  std::mt19937_64 rng(test::testSeed() + 11);
  for (const auto metric : {ik::DistanceMetric::l2, ik::DistanceMetric::max_abs, ik::DistanceMetric::time}) {
    ChainIkSolverPos_OPW solver = arm.solver(metric);
    for (int s = 0; s < test::testSamples(2000); ++s) {
      KDL::JntArray q(6), seed(6), out(6);
      for (unsigned i = 0; i < 6; ++i) {
        q(i) = std::uniform_real_distribution<double>(lo(i), hi(i))(rng);
        seed(i) = std::uniform_real_distribution<double>(lo(i), hi(i))(rng);
      }
      const KDL::Frame target = arm.fk(q);
      ik::IkSolutionSet all;
      solver.CartToJntAll(target, all, &seed);
      double best = std::numeric_limits<double>::infinity();
      for (const auto& sol : all.solutions) {
        if (!sol.valid) continue;
        double cost = 0;
        bool ok = true;
        for (unsigned i = 0; i < 6; ++i) {
          double bd = std::numeric_limits<double>::infinity();
          for (int k = -2; k <= 2; ++k) {
            const double c = sol.q[i] + 2 * M_PI * k;
            if (c >= lo(i) - 1e-12 && c <= hi(i) + 1e-12) bd = std::min(bd, std::abs(c - seed(i)));
          }
          ok = ok && std::isfinite(bd);
          cost = metric == ik::DistanceMetric::l2        ? cost + bd * bd
                 : metric == ik::DistanceMetric::max_abs ? std::max(cost, bd)
                                                         : std::max(cost, bd / v(i));
        }
        if (ok) best = std::min(best, cost);
      }
      const int code = solver.CartToJnt(seed, target, out);
      if (!std::isfinite(best)) {
        EXPECT_EQ(code, ChainIkSolverPos_OPW::E_NO_SOLUTION_IN_LIMITS);
        continue;
      }
      ASSERT_GE(code, 0);
      double cost = 0;
      for (unsigned i = 0; i < 6; ++i) {
        const double d = std::abs(out(i) - seed(i));
        cost = metric == ik::DistanceMetric::l2        ? cost + d * d
               : metric == ik::DistanceMetric::max_abs ? std::max(cost, d)
                                                       : std::max(cost, d / v(i));
        EXPECT_GE(out(i), lo(i) - 1e-12);
        EXPECT_LE(out(i), hi(i) + 1e-12);
      }
      EXPECT_NEAR(cost, best, 1e-9 * (1 + best));
    }
  }
}

TEST(OpwContract, KdlErrorCodes) {
  Arm arm("kr16ks");
  ChainIkSolverPos_OPW solver = arm.solver();
  const double q[6] = {0.1, -1.0, 1.2, 0.3, 0.8, -0.2};
  const KDL::Frame target = arm.fk(q);
  KDL::JntArray seed(6), out(6), small(5);
  EXPECT_EQ(solver.CartToJnt(small, target, out), KDL::SolverI::E_SIZE_MISMATCH);
  EXPECT_EQ(solver.CartToJnt(seed, target, small), KDL::SolverI::E_SIZE_MISMATCH);
  EXPECT_EQ(solver.getError(), KDL::SolverI::E_SIZE_MISMATCH);
  KDL::JntArray nan_seed(6);
  nan_seed(2) = std::nan("");
  EXPECT_EQ(solver.CartToJnt(nan_seed, target, out), ChainIkSolverPos_OPW::E_NON_FINITE_INPUT);
  KDL::Frame bad = target;
  bad.p.x(std::numeric_limits<double>::infinity());
  EXPECT_EQ(solver.CartToJnt(seed, bad, out), ChainIkSolverPos_OPW::E_NON_FINITE_INPUT);
  // Changing the chain makes the solver stale until updateInternalDataStructures().
  arm.kc.chain.addSegment(KDL::Segment("extra", KDL::Joint(KDL::Joint::None), KDL::Frame(KDL::Vector(0, 0, 0.1))));
  EXPECT_EQ(solver.CartToJnt(seed, target, out), KDL::SolverI::E_NOT_UP_TO_DATE);
  solver.updateInternalDataStructures();
  EXPECT_GE(solver.CartToJnt(seed, arm.fk(q), out), 0);
  // Every code has its own text.
  for (const auto& c : ChainIkSolverPos_OPW::kCodes) {
    EXPECT_STREQ(solver.strError(c.code), c.text);
    EXPECT_TRUE(c.code > 100 || c.code < -100) << c.name;
  }
  EXPECT_STRNE(solver.strError(ChainIkSolverPos_OPW::W_SINGULAR + 3), "UNKNOWN ERROR");
  EXPECT_STREQ(solver.strError(KDL::SolverI::E_SIZE_MISMATCH),
               "The size of the input does not match the internal state");
}

TEST(OpwContract, NonOpwChainsAreNamed) {
  const Arm arm("kr16ks");
  // A wrist whose axis 6 is tilted: not spherical.
  KDL::Chain tilted;
  for (unsigned s = 0; s + 1 < arm.kc.chain.getNrOfSegments(); ++s) {
    const KDL::Segment& seg = arm.kc.chain.getSegment(s);
    if (seg.getJoint().getName() == "a6") {
      tilted.addSegment(KDL::Segment(
          "tilted", KDL::Joint("a6", KDL::Vector(0, 0.01, 0), KDL::Vector(-1, 0, 0), KDL::Joint::RotAxis)));
    } else {
      tilted.addSegment(seg);
    }
  }
  const ik::OpwExtraction e = ik::extractOpwModel(tilted);
  EXPECT_FALSE(e.ok);
  EXPECT_EQ(e.property, "spherical_wrist") << e.message;
  ChainIkSolverPos_OPW solver(tilted);
  KDL::JntArray seed(6), out(6);
  EXPECT_EQ(solver.CartToJnt(seed, KDL::Frame(), out), ChainIkSolverPos_OPW::E_NOT_OPW_CHAIN);
  EXPECT_EQ(
      ik::extractOpwModel(RobotModel::fromFile(test::urdfPath("kr6.urdf")).chain("base_link", "link_4").chain).property,
      "six_revolute_joints");
}

TEST(OpwContract, DeterministicAndThreadSafe) {
  const Arm arm("kr6");
  const int n = 2000;
  std::vector<KDL::Frame> targets;
  std::mt19937_64 rng(5);
  for (int s = 0; s < n; ++s) {
    double q[6];
    for (unsigned i = 0; i < 6; ++i)
      q[i] = std::uniform_real_distribution<double>(arm.kc.joints[i].limits.lower, arm.kc.joints[i].limits.upper)(rng);
    targets.push_back(arm.fk(q));
  }
  const auto run = [&](std::vector<double>* out) {
    ChainIkSolverPos_OPW solver = arm.solver();
    KDL::JntArray seed(6), q(6);
    for (const auto& t : targets) {
      solver.CartToJnt(seed, t, q);
      for (unsigned i = 0; i < 6; ++i) out->push_back(q(i));
    }
  };
  std::vector<double> a, b, c;
  run(&a);
  std::thread t1(run, &b), t2(run, &c);
  t1.join();
  t2.join();
  EXPECT_EQ(a, b);
  EXPECT_EQ(a, c);
}

// Synthetic OPW arms beyond the two KUKA ones: a lateral offset b (the KUKA arms have b = 0, so the
// b ≠ 0 branch of the kernel is only exercised here), a negative a1 and a2, reversed joint axes, a
// joint whose zero is not the stretched arm (an offset), a rotated and shifted base and a tool.
struct SyntheticArm {
  const char* name;
  ik::OpwGeometry g;
  std::array<double, 6> axis_sign;  // +1: the canonical axis, −1: reversed
  double q3_zero;                   // the forearm's canonical θ3 at chain q = 0 (offset)
};
void PrintTo(const SyntheticArm& a, std::ostream* os) {
  *os << a.name;
}

// \p fixed_ends: a rotated and shifted base segment and a tool segment around the arm.
KDL::Chain syntheticChain(const SyntheticArm& a, bool fixed_ends = true) {
  const ik::OpwGeometry& g = a.g;
  const auto axis = [&](int i, const KDL::Vector& v) { return a.axis_sign[static_cast<std::size_t>(i)] * v; };
  const KDL::Vector z(0, 0, 1), y(0, 1, 0), x(1, 0, 0);
  KDL::Chain c;
  if (fixed_ends)
    c.addSegment(KDL::Segment("base", KDL::Joint("fixed_base", KDL::Joint::Fixed),
                              KDL::Frame(KDL::Rotation::RPY(0.1, -0.2, 0.3), KDL::Vector(0.2, -0.1, 0.05))));
  c.addSegment(KDL::Segment("l1", KDL::Joint("j1", KDL::Vector::Zero(), axis(0, z), KDL::Joint::RotAxis),
                            KDL::Frame(KDL::Vector(g.a1, g.b, g.c1))));
  // Link 2 ends rotated by the offset of joint 3 (canonical θ3 = q3 + q3_zero for a canonical axis), so
  // at the chain's zero the forearm is bent.
  c.addSegment(KDL::Segment("l2", KDL::Joint("j2", KDL::Vector::Zero(), axis(1, y), KDL::Joint::RotAxis),
                            KDL::Frame(KDL::Rotation::RotY(a.q3_zero), KDL::Vector(g.c2, 0, 0))));
  c.addSegment(KDL::Segment("l3", KDL::Joint("j3", KDL::Vector::Zero(), axis(2, y), KDL::Joint::RotAxis),
                            KDL::Frame(KDL::Vector(g.c3, 0, -g.a2))));
  c.addSegment(KDL::Segment("l4", KDL::Joint("j4", KDL::Vector::Zero(), axis(3, x), KDL::Joint::RotAxis)));
  c.addSegment(KDL::Segment("l5", KDL::Joint("j5", KDL::Vector::Zero(), axis(4, y), KDL::Joint::RotAxis)));
  c.addSegment(KDL::Segment("l6", KDL::Joint("j6", KDL::Vector::Zero(), axis(5, x), KDL::Joint::RotAxis),
                            KDL::Frame(KDL::Vector(g.c4, 0, 0))));
  if (fixed_ends)
    c.addSegment(KDL::Segment("tool", KDL::Joint("fixed_tool", KDL::Joint::Fixed),
                              KDL::Frame(KDL::Rotation::RPY(0.4, 0.2, -0.3), KDL::Vector(0.05, 0.02, 0.3))));
  return c;
}

class OpwSynthetic : public ::testing::TestWithParam<SyntheticArm> {};

TEST_P(OpwSynthetic, RandomRoundTripsAreExact) {
  SCOPED_TRACE(test::seedTrace());
  const SyntheticArm& a = GetParam();
  const KDL::Chain chain = syntheticChain(a);
  const ik::OpwExtraction e = ik::extractOpwModel(chain);
  ASSERT_TRUE(e.ok) << e.property << ": " << e.message;
  EXPECT_NEAR(std::abs(e.model.g.b), std::abs(a.g.b), 1e-12);
  EXPECT_NEAR(std::abs(e.model.g.a1), std::abs(a.g.a1), 1e-12);
  EXPECT_NEAR(e.model.forearmLength(), std::hypot(a.g.c3, a.g.a2), 1e-12);
  EXPECT_FALSE(ik::KernelModel(e.model).base_is_identity);
  ChainIkSolverPos_OPW solver(chain);
  const double lo[6] = {-M_PI, -M_PI, -M_PI, -M_PI, -M_PI, -M_PI}, hi[6] = {M_PI, M_PI, M_PI, M_PI, M_PI, M_PI};
  expectExactRoundTrips(chain, solver, lo, hi, test::testSeed() + 11, test::testSamples(20000));
}

INSTANTIATE_TEST_SUITE_P(
    Arms, OpwSynthetic,
    ::testing::Values(
        SyntheticArm{"lateral_offset", {0.15, 0.1, 0.12, 0.5, 0.6, 0.7, 0.1}, {1, 1, 1, 1, 1, 1}, 0.0},
        SyntheticArm{
            "negative_offsets_reversed_axes", {-0.1, -0.05, -0.2, 0.4, 0.55, 0.5, 0.08}, {-1, 1, -1, -1, 1, -1}, 0.0},
        SyntheticArm{"forearm_zero_bent", {0.2, 0.0, 0.09, 0.45, 0.7, 0.65, 0.12}, {1, -1, 1, 1, -1, 1}, -M_PI / 2}),
    [](const ::testing::TestParamInfo<SyntheticArm>& info) { return std::string(info.param.name); });

// The chain tip frame whose canonical wrist centre is \p w (a fixed flange orientation).
KDL::Frame targetWithWristCentre(const ik::OpwModel& m, const Eigen::Vector3d& w) {
  Eigen::Isometry3d f = Eigen::Isometry3d::Identity();
  f.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  f.translation() = w + m.g.c4 * f.linear().col(0);
  return core::toKdl(Eigen::Isometry3d(m.base * f * m.tool));
}

// A forearm one ulp longer than the upper arm, folded onto the A2 axis with the wrist centre 1e-158 m
// from it: |z|²·|v|² underflows to 0, so both factors are normalised separately (no NaN, no Inf). No base
// or tool segment, so that the canonical wrist centre is exactly the one given.
TEST(OpwSingularities, FoldedArmWithTheWristCentreOnTheA2Axis) {
  const KDL::Chain chain = syntheticChain(
      {"folded", {0.0, 0.0, 0.0, 0.45, 0.6, std::nextafter(0.6, 1.0), 0.0}, {1, 1, 1, 1, 1, 1}, 0.0}, false);
  const ik::OpwExtraction e = ik::extractOpwModel(chain);
  ASSERT_TRUE(e.ok) << e.message;
  ASSERT_TRUE(ik::KernelModel(e.model).base_is_identity);
  ChainIkSolverPos_OPW solver(chain);
  ik::IkSolutionSet all;
  solver.CartToJntAll(targetWithWristCentre(e.model, Eigen::Vector3d(1e-158, 0, e.model.g.c1)), all);
  ASSERT_GT(all.valid_count, 0);
  for (const ik::IkSolution& sol : all.solutions)
    for (double v : sol.q) ASSERT_TRUE(std::isfinite(v)) << "branch " << int(sol.branch);
}

// A lateral offset b within the reach tolerance and the wrist centre exactly on the A1 axis: the
// modulus of e^{iθ1}'s numerator is 0, so A1 is free (from the seed) and nothing may be NaN.
TEST(OpwSingularities, WristCentreOnTheAxisWithATinyLateralOffset) {
  const KDL::Chain chain = syntheticChain({"tiny_b", {0.2, 0.0, 1e-6, 0.45, 0.7, 0.65, 0.12}, {1, 1, 1, 1, 1, 1}, 0.0});
  const ik::OpwExtraction e = ik::extractOpwModel(chain);
  ASSERT_TRUE(e.ok) << e.message;
  const KDL::Frame target = targetWithWristCentre(e.model, Eigen::Vector3d(0, 0, e.model.g.c1 + 0.5));
  ChainIkSolverPos_OPW solver(chain);
  KDL::ChainFkSolverPos_recursive fk(chain);
  ik::IkSolutionSet all;
  KDL::JntArray seed(6);
  seed(0) = 0.3;
  const int code = solver.CartToJntAll(target, all, &seed);
  ASSERT_GT(code, ChainIkSolverPos_OPW::W_SINGULAR) << solver.strError(code);
  EXPECT_TRUE((code - ChainIkSolverPos_OPW::W_SINGULAR) & ik::kShoulderSingular);
  ASSERT_GT(all.valid_count, 0);
  for (const ik::IkSolution& sol : all.solutions) {
    if (!sol.valid) continue;
    KDL::JntArray q(6);
    for (unsigned i = 0; i < 6; ++i) {
      ASSERT_TRUE(std::isfinite(sol.q[i]));
      q(i) = sol.q[i];
    }
    KDL::Frame got;
    fk.JntToCart(q, got);
    EXPECT_LT(test::translationError(got, target), 1e-5);  // b = 1 µm is the distance to the axis
    EXPECT_LT(test::rotationError(got, target), 1e-10);
    // A1 is free: one value (θ1 and θ1 + π) for every branch, chosen as CartToJnt chooses it.
    EXPECT_TRUE(sol.free & ik::kShoulderSingular);
    EXPECT_LT(std::min(angleDiff(sol.q[0], all.solutions[0].q[0]), angleDiff(sol.q[0], all.solutions[0].q[0] + M_PI)),
              1e-12)
        << sol.q[0];
  }
  KDL::JntArray out(6);
  ASSERT_GT(solver.CartToJnt(seed, target, out), ChainIkSolverPos_OPW::W_SINGULAR);
  EXPECT_LT(std::min(angleDiff(out(0), all.solutions[0].q[0]), angleDiff(out(0), all.solutions[0].q[0] + M_PI)), 1e-12);
}

}  // namespace
}  // namespace kuka_kdl
