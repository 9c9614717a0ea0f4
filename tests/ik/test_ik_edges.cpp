// The analytic solvers at their edges: which targets they accept, how they choose the joints the
// closed form leaves free (never a false E_NO_SOLUTION_IN_LIMITS), the order of their checks, and
// the chains the factory refuses. The expected choices come from brute force over the free joint,
// which shares no selection code with the solver (only the kernel that solves a given A1).
#include <kuka_kdl/core/constants.hpp>
#include <kuka_kdl/ik/batch.hpp>
#include <kuka_kdl/ik/chainiksolverpos_opw.hpp>
#include <kuka_kdl/ik/factory.hpp>
#include <kuka_kdl/model/robot_model.hpp>
// The private kernel (src/ik/kernels/opw_kernel.hpp): tests/CMakeLists.txt gives the IK tests the source
// root as an include path, for the kernels' own tests only.
#include <kuka_kdl/core/conversions.hpp>
#include "src/ik/kernels/opw_kernel.hpp"

#include "support/test_support.hpp"

#include <gtest/gtest.h>
#include <kdl/chainfksolverpos_recursive.hpp>

#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace kuka_kdl {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
using Analytic = ChainIkSolverPos_Analytic;

struct Arm {
  KDL::Chain chain;
  KDL::JntArray lo, hi, v;
  explicit Arm(const std::string& model, const std::string& tip = "tool0") {
    const KinematicChain kc = RobotModel::fromFile(test::urdfPath(model + ".urdf")).chain("base_link", tip);
    chain = kc.chain;
    lo = kc.lowerLimits();
    hi = kc.upperLimits();
    v = kc.velocityLimits();
  }
  Arm(const KDL::Chain& c, double limit) : chain(c), lo(6), hi(6), v(6) {
    for (unsigned i = 0; i < 6; ++i) lo(i) = -limit, hi(i) = limit, v(i) = 1 + i;
  }
  Arm& limitA5(double limit) {  // a narrower A5 range: the seed's A1 then often fails at the shoulder
    lo(4) = -limit;
    hi(4) = limit;
    return *this;
  }
  Arm& limitA1(double lower, double upper) {
    lo(0) = lower;
    hi(0) = upper;
    return *this;
  }
  KDL::Frame fk(const double* q) const {
    KDL::JntArray j(6);
    for (unsigned i = 0; i < 6; ++i) j(i) = q[i];
    KDL::Frame f;
    KDL::ChainFkSolverPos_recursive(chain).JntToCart(j, f);
    return f;
  }
  KDL::Frame fk(const KDL::JntArray& q) const { return fk(q.data.data()); }
  IkSolverHandle make(const std::string& name, ik::DistanceMetric metric = ik::DistanceMetric::l2) const {
    ik::SolverOptions o;
    o.metric = metric;
    return makeIkSolver(name, chain, IkLimits{lo, hi, v}, o);
  }
};

// An OPW arm along +x at zero (a KUKA-like layout) with the given a1 and a2, to the flange.
// \p a6_reversed: the A6 axis along −x, so that dA6/dA4 along the aligned wrist is +1 at A5 = 0.
KDL::Chain opwChain(double a1, double a2, bool a6_reversed = false) {
  using J = KDL::Joint;
  KDL::Chain c;
  c.addSegment(KDL::Segment(J(J::RotZ), KDL::Frame(KDL::Vector(a1, 0, 0.675))));
  c.addSegment(KDL::Segment(J(J::RotY), KDL::Frame(KDL::Vector(0.68, 0, 0))));
  c.addSegment(KDL::Segment(J(J::RotY), KDL::Frame(KDL::Vector(0, 0, -a2))));
  c.addSegment(KDL::Segment(J(J::RotX), KDL::Frame(KDL::Vector(0.67, 0, 0))));
  c.addSegment(KDL::Segment(J(J::RotY)));
  c.addSegment(KDL::Segment(J("a6", KDL::Vector::Zero(), KDL::Vector(a6_reversed ? -1 : 1, 0, 0), J::RotAxis),
                            KDL::Frame(KDL::Vector(0.158, 0, 0))));
  return c;
}

// The metric of \p q from \p seed; in long double (F), the sums and ratios of doubles up to the largest
// do not overflow.
template <class F = double>
F metricCost(ik::DistanceMetric m, const double* q, const double* seed, const KDL::JntArray& v) {
  F c = 0;
  for (unsigned i = 0; i < 6; ++i) {
    const F d = std::abs(static_cast<F>(q[i]) - static_cast<F>(seed[i]));
    c = m == ik::DistanceMetric::l2        ? c + d * d
        : m == ik::DistanceMetric::max_abs ? std::max(c, d)
                                           : std::max(c, d / static_cast<F>(v(i)));
  }
  return c;
}

// dA6/dA4 along the aligned wrist at \p q, measured: the sign that keeps the flange still (−1 or +1,
// depending on the axis directions and on whether A5 is at 0 or at π).
double lineDirection(const Arm& arm, const double* q) {
  const KDL::Frame f = arm.fk(q);
  for (const double s : {-1.0, 1.0}) {
    const double p[6] = {q[0], q[1], q[2], q[3] + 0.5, q[4], q[5] + 0.5 * s};
    if (test::rotationError(arm.fk(p), f) < 1e-9 && test::translationError(arm.fk(p), f) < 1e-9) return s;
  }
  ADD_FAILURE() << "no aligned-wrist line";
  return 0;
}

// The brute-force evaluator: the best cost over the branches \p br (each joint its 2π variant in
// limits nearest the seed; where the wrist is exactly aligned, every A4 on a grid, A6 following along
// the aligned-wrist line, then refined). The line's direction dA6/dA4 is measured on the FK of the branch.
double bruteCost(const Arm& arm, const ik::Branches& br, const double* seed, ik::DistanceMetric m,
                 bool* wrist_free = nullptr) {
  double best = kInf;
  const auto variant = [&](unsigned i, double value, double* out) {
    double bd = kInf;
    for (int k = -3; k <= 3; ++k) {
      const double c = value + 2 * M_PI * k;
      if (c < arm.lo(i) - 1e-12 || c > arm.hi(i) + 1e-12) continue;
      if (std::abs(c - seed[i]) < bd) bd = std::abs(c - seed[i]), *out = c;
    }
    return std::isfinite(bd);
  };
  for (const ik::Branch& b : br) {
    if (!b.valid) continue;
    double q[6];
    bool ok = true;
    for (unsigned i : {0u, 1u, 2u, 4u}) ok = ok && variant(i, b.q[i], &q[i]);
    if (!ok) continue;
    const bool free = b.free & ik::kWristSingular;
    if (wrist_free) *wrist_free |= free;
    const double sigma = free ? lineDirection(arm, b.q.data()) : 0;
    const auto at = [&](double t) {  // A4 = b.q4 + t, A6 = b.q6 + σ·t
      double qq[6] = {q[0], q[1], q[2], 0, q[4], 0};
      if (!variant(3, b.q[3] + t, &qq[3]) || !variant(5, b.q[5] + sigma * t, &qq[5])) return kInf;
      return metricCost(m, qq, seed, arm.v);
    };
    if (!free) {
      best = std::min(best, at(0));
      continue;
    }
    const int n = 4000;
    double bt = 0, bc = kInf;
    for (int j = 0; j < n; ++j) {
      const double t = -2 * M_PI + 4 * M_PI * j / n;
      const double c = at(t);
      if (c < bc) bc = c, bt = t;
    }
    double a = bt - 4 * M_PI / n, z = bt + 4 * M_PI / n;
    for (int it = 0; it < 100; ++it) {  // ternary search: the best probe is kept either way
      const double t1 = a + (z - a) / 3, t2 = z - (z - a) / 3;
      const double c1 = at(t1), c2 = at(t2);
      bc = std::min({bc, c1, c2});
      (c1 <= c2 ? z : a) = c1 <= c2 ? t2 : t1;
    }
    best = std::min(best, bc);
  }
  return best;
}

// The solver's answer \p out: exact, inside the limits, and as near to the seed as the brute force's
// best \p best: never farther by more than \p slack (relative), never nearer by more than 1e-6
// (relative: the brute force is fine enough to find the optimum).
void expectExactAndNearest(const Arm& arm, const KDL::JntArray& out, const KDL::Frame& target, ik::DistanceMetric m,
                           const double* seed, double best, double slack) {
  EXPECT_LT(test::translationError(arm.fk(out), target), 1e-10);
  EXPECT_LT(test::rotationError(arm.fk(out), target), 1e-10);
  for (unsigned i = 0; i < 6; ++i) {
    EXPECT_GE(out(i), arm.lo(i) - 1e-12);
    EXPECT_LE(out(i), arm.hi(i) + 1e-12);
  }
  const double cost = metricCost(m, out.data.data(), seed, arm.v);
  EXPECT_LE(cost, best + slack * (1 + best));
  EXPECT_GE(cost, best - 1e-6 * (1 + best));
}

// ---- targets ----

TEST(IkTargets, MirrorAndNonOrthonormalFramesAreRefusedByEveryClosedForm) {
  const Arm arm("kr16ks");
  const KDL::Frame mirror(KDL::Rotation(-1, 0, 0, 0, 1, 0, 0, 0, 1), KDL::Vector(1, 0, 1));  // det −1
  const KDL::Frame scaled(KDL::Rotation(1.001, 0, 0, 0, 1.001, 0, 0, 0, 1.001), KDL::Vector(1, 0, 1));
  const KDL::Frame sheared(KDL::Rotation(1, 1e-4, 0, 0, 1, 0, 0, 0, 1), KDL::Vector(1, 0, 1));
  // Within the tolerance (1e-6): a rotation printed to 9 digits is a rotation.
  const KDL::Frame rounded(KDL::Rotation(1, 1e-9, 0, -1e-9, 1, 0, 0, 0, 1), KDL::Vector(1, 0, 1));
  for (const std::string name : {"opw", "paul", "quadratic"}) {
    SCOPED_TRACE(name);
    IkSolverHandle h = arm.make(name);
    ASSERT_TRUE(h) << h.error;
    KDL::JntArray seed(6), out(6);
    out(0) = 42;
    for (const KDL::Frame* f : {&mirror, &scaled, &sheared}) {
      EXPECT_EQ(h.solver->CartToJnt(seed, *f, out), Analytic::E_INVALID_TARGET);
      EXPECT_EQ(out(0), 42);  // untouched
      ik::IkSolutionSet all;
      EXPECT_EQ(h.analytic()->CartToJntAll(*f, all), Analytic::E_INVALID_TARGET);
      EXPECT_EQ(all.valid_count, 0);
      EXPECT_EQ(h.analytic()->CartToJntStatusTurn(*f, 2, 0, out), Analytic::E_INVALID_TARGET);
    }
    EXPECT_GE(h.solver->CartToJnt(seed, rounded, out), 0);
    EXPECT_STREQ(h.solver->strError(Analytic::E_INVALID_TARGET),
                 "Target rotation is not a proper rotation (not orthonormal, or a mirror with determinant -1)");
  }
}

TEST(IkTargets, TheClassCheckComesBeforeTheSizeCheck) {
  // A 7-joint chain: not OPW-class, whatever the sizes of the seed and the output.
  KDL::Chain chain;
  for (int i = 0; i < 7; ++i)
    chain.addSegment(
        KDL::Segment(KDL::Joint(i % 2 ? KDL::Joint::RotY : KDL::Joint::RotZ), KDL::Frame(KDL::Vector(0, 0, 0.3))));
  ChainIkSolverPos_OPW solver(chain);
  KDL::JntArray seed(7), out(7), six(6);
  EXPECT_EQ(solver.CartToJnt(seed, KDL::Frame::Identity(), out), Analytic::E_NOT_OPW_CHAIN);
  EXPECT_EQ(solver.CartToJnt(six, KDL::Frame::Identity(), six), Analytic::E_NOT_OPW_CHAIN);
  EXPECT_EQ(solver.CartToJntStatusTurn(KDL::Frame::Identity(), 2, 0, out), Analytic::E_NOT_OPW_CHAIN);
  ik::IkSolutionSet all;
  EXPECT_EQ(solver.CartToJntAll(KDL::Frame::Identity(), all, &seed), Analytic::E_NOT_OPW_CHAIN);
  // The factory says the same, with the property.
  const IkSolverHandle h = makeIkSolver("opw", chain);
  EXPECT_FALSE(h);
  EXPECT_EQ(h.code, Analytic::E_NOT_OPW_CHAIN);
  EXPECT_FALSE(h.property.empty());
}

TEST(IkFactory, AChainWithoutJointsGetsNoSolverFromAnyMethod) {
  const Arm arm("kr16ks");
  const KinematicChain fixed = RobotModel::fromFile(test::urdfPath("kr16ks.urdf")).chain("base_link", "base_link");
  ASSERT_EQ(fixed.dof(), 0u);
  for (const std::string& name : ik::ikSolverNames()) {
    const IkSolverHandle h = makeIkSolver(name, fixed);
    EXPECT_FALSE(h) << name;
    EXPECT_EQ(h.code, KDL::SolverI::E_SIZE_MISMATCH) << name;
    EXPECT_NE(h.error.find("no movable joint"), std::string::npos) << name << ": " << h.error;
  }
  const IkSolverHandle unknown = makeIkSolver("newton", arm.chain);
  EXPECT_FALSE(unknown);
  EXPECT_EQ(unknown.code, 0);  // a usage error, not a chain the method refuses
}

TEST(IkFactory, PaulAndQuadraticSayTheyNeedBZeroOnAnOpwArmWithAnOffset) {
  // The KR 16 KS with a lateral offset b = 0.1 m between A1 and A2: OPW-class, but not for these methods.
  KDL::Chain chain;
  const KinematicChain kc = RobotModel::fromFile(test::urdfPath("kr16ks.urdf")).chain("base_link", "flange");
  for (unsigned s = 0; s < kc.chain.getNrOfSegments(); ++s) {
    KDL::Segment seg = kc.chain.getSegment(s);
    if (s == 1)
      seg = KDL::Segment(seg.getName(), seg.getJoint(), KDL::Frame(KDL::Vector(0, 0.1, 0)) * seg.getFrameToTip());
    chain.addSegment(seg);
  }
  EXPECT_TRUE(makeIkSolver("opw", chain)) << makeIkSolver("opw", chain).error;
  for (const std::string name : {"paul", "quadratic"}) {
    const IkSolverHandle h = makeIkSolver(name, chain);
    EXPECT_FALSE(h) << name;
    EXPECT_EQ(h.code, Analytic::E_NOT_OPW_CHAIN);
    EXPECT_EQ(h.property, "solver");
    EXPECT_NE(h.error.find("is OPW-class, but the " + name + " method"), std::string::npos) << h.error;
    EXPECT_NE(h.error.find("b = 0"), std::string::npos) << h.error;
  }
}

// ---- free joints ----

// Every exact wrist singularity (A5 = 0) with random seeds: the solver's A4/A6 split is the brute-force
// optimum, for every metric and method, and exact.
TEST(IkFreeJoints, TheAlignedWristSplitIsTheNearestInsideTheLimits) {
  SCOPED_TRACE(test::seedTrace());
  // The KR 16 KS (A5 within ±130°: only A5 = 0), and two KUKA-like arms whose limits of ±3.3 rad allow
  // A5 = ±π (where the line is A4 − A6, not A4 + A6), one with the A6 axis reversed.
  struct Case {
    std::string what;
    Arm arm;
    std::vector<double> a5;
  };
  const Case cases[] = {{"kr16ks", Arm("kr16ks"), {0.0}},
                        {"synthetic", Arm(opwChain(0.26, 0.035), 3.3), {0.0, M_PI, -M_PI}},
                        {"synthetic, A6 reversed", Arm(opwChain(0.26, 0.035, true), 3.3), {0.0, M_PI, -M_PI}}};
  std::mt19937_64 rng(test::testSeed() + 71);
  for (const Case& c : cases) {
    const Arm& arm = c.arm;
    const ChainIkSolverPos_OPW kernel_source(arm.chain);
    ASSERT_TRUE(kernel_source.extraction().ok) << c.what;
    const ik::OpwModel& model = kernel_source.model();
    int checked = 0;
    for (const auto metric : {ik::DistanceMetric::l2, ik::DistanceMetric::max_abs, ik::DistanceMetric::time})
      for (const std::string name : {"opw", "paul", "quadratic"})
        for (const double a5 : c.a5) {
          SCOPED_TRACE(c.what + ", " + name + ", A5 " + std::to_string(a5));
          IkSolverHandle h = arm.make(name, metric);
          ASSERT_TRUE(h) << h.error;
          for (int s = 0; s < test::testSamples(12); ++s) {
            double q[6], seed[6];
            for (unsigned i = 0; i < 6; ++i) {
              q[i] = std::uniform_real_distribution<double>(arm.lo(i), arm.hi(i))(rng);
              seed[i] = std::uniform_real_distribution<double>(arm.lo(i), arm.hi(i))(rng);
            }
            q[4] = a5;
            const KDL::Frame target = arm.fk(q);
            KDL::JntArray js(6), out(6);
            for (unsigned i = 0; i < 6; ++i) js(i) = seed[i];
            const int code = h.solver->CartToJnt(js, target, out);
            ik::Branches br;
            ik::opwSolve(ik::KernelModel(model), core::toEigen(target), seed, br);
            bool free = false;
            const double brute = bruteCost(arm, br, seed, metric, &free);
            ASSERT_TRUE(free);
            if (!std::isfinite(brute)) {
              EXPECT_EQ(code, Analytic::E_NO_SOLUTION_IN_LIMITS);
              continue;
            }
            ASSERT_GE(code, 0);  // (the nearest may be another arm position, whose wrist is not aligned)
            expectExactAndNearest(arm, out, target, metric, seed, brute, 1e-9);
            // Every branch of CartToJntAll reaches the target, the chosen splits included.
            ik::IkSolutionSet all;
            EXPECT_GE(h.analytic()->CartToJntAll(target, all, &js), 0);
            for (const auto& sol : all.solutions)
              if (sol.valid) {
                EXPECT_LT(test::translationError(arm.fk(sol.q.data()), target), 1e-10);
                EXPECT_LT(test::rotationError(arm.fk(sol.q.data()), target), 1e-10);
              }
            ++checked;
          }
        }
    EXPECT_GT(checked, 0) << c.what;
  }
}

// The best cost over every A1 (a 0.02° grid over a full turn around the seed, then refined), each A1
// solved exactly by the kernel.
double bruteOverA1(const Arm& arm, const ik::OpwModel& model, const KDL::Frame& target, const double* seed,
                   int n = 18000) {
  const auto costAt = [&](double a1) {
    double sd[6];
    for (int i = 0; i < 6; ++i) sd[i] = seed[i];
    sd[0] = a1;
    ik::Branches b;
    ik::opwSolve(ik::KernelModel(model), core::toEigen(target), sd, b);
    return bruteCost(arm, b, seed, ik::DistanceMetric::l2);
  };
  double best = kInf, best_x = 0;
  for (int j = 0; j < n; ++j) {
    const double x = seed[0] - M_PI + 2 * M_PI * j / n;
    const double c = costAt(x);
    if (c < best) best = c, best_x = x;
  }
  if (!std::isfinite(best)) return best;
  double a = best_x - 2 * M_PI / n, b = best_x + 2 * M_PI / n;
  for (int it = 0; it < 80; ++it) {
    const double t1 = a + (b - a) / 3, t2 = b - (b - a) / 3;
    const double c1 = costAt(t1), c2 = costAt(t2);
    best = std::min({best, c1, c2});
    (c1 <= c2 ? b : a) = c1 <= c2 ? t2 : t1;
  }
  return best;
}

// Targets with the wrist centre exactly on the A1 axis (W = (0, 0, z), random orientations), seeded
// at zero and at random: the solver's A1 is the brute-force optimum over a full turn, and E_NO_SOLUTION_
// IN_LIMITS comes only when no A1 works. With A5 limited to ±40°, some cases are ones where the seed's
// A1 has no solution inside the limits (the old rule's false E_NO_SOLUTION_IN_LIMITS).
void checkFreeShoulder(const Arm& arm, const std::string& what, const std::string& solver_name, int samples,
                       bool expect_seed_failures) {
  SCOPED_TRACE(what + " " + solver_name + " " + test::seedTrace());
  IkSolverHandle h = arm.make(solver_name);
  ASSERT_TRUE(h) << h.error;
  const ik::OpwModel& model = h.analytic()->model();
  std::mt19937_64 rng(test::testSeed() + 73);
  int seed_a1_fails = 0, solved = 0, reachable = 0;
  for (int s = 0; s < samples; ++s) {
    const double z = std::uniform_real_distribution<double>(0.9, 1.9)(rng);
    const KDL::Rotation r = KDL::Rotation::RPY(std::uniform_real_distribution<double>(-M_PI, M_PI)(rng),
                                               std::uniform_real_distribution<double>(-M_PI / 2, M_PI / 2)(rng),
                                               std::uniform_real_distribution<double>(-M_PI, M_PI)(rng));
    // The flange's x axis is the A6 axis at c4 from the wrist centre (the KUKA flange convention).
    const KDL::Frame target(r, KDL::Vector(0, 0, z) + model.g.c4 * r.UnitX());
    double seed[6] = {0, 0, 0, 0, 0, 0};
    if (s % 2)
      for (unsigned i = 0; i < 6; ++i) seed[i] = std::uniform_real_distribution<double>(arm.lo(i), arm.hi(i))(rng);
    ik::Branches br;
    ik::opwSolve(ik::KernelModel(model), core::toEigen(target), seed, br);
    if (!br[0].valid && !br[2].valid && !br[4].valid && !br[6].valid) continue;  // out of reach at this z
    ++reachable;
    ASSERT_TRUE(br[0].free & ik::kShoulderSingular);
    const bool seed_works = std::isfinite(bruteCost(arm, br, seed, ik::DistanceMetric::l2));
    const double best = bruteOverA1(arm, model, target, seed);
    KDL::JntArray js(6), out(6);
    for (unsigned i = 0; i < 6; ++i) js(i) = seed[i];
    const int code = h.solver->CartToJnt(js, target, out);
    if (!std::isfinite(best)) {
      EXPECT_EQ(code, Analytic::E_NO_SOLUTION_IN_LIMITS);
      continue;
    }
    if (!seed_works) ++seed_a1_fails;
    ASSERT_GE(code, 0) << "a false E_NO_SOLUTION_IN_LIMITS: an A1 inside the limits works (z " << z << ")";
    EXPECT_TRUE((code - Analytic::W_SINGULAR) & ik::kShoulderSingular);
    expectExactAndNearest(arm, out, target, ik::DistanceMetric::l2, seed, best, 1e-8);
    // CartToJntAll takes the same A1 for its branches, and some of them are in limits.
    ik::IkSolutionSet all;
    EXPECT_GE(h.analytic()->CartToJntAll(target, all, &js), 0);
    EXPECT_GT(all.in_limits_count, 0);
    for (const auto& sol : all.solutions)
      if (sol.valid) {
        EXPECT_TRUE(sol.free & ik::kShoulderSingular);
        EXPECT_LT(std::abs(std::remainder(sol.q[0] - out(0), M_PI)), 1e-9);  // CartToJnt's A1 (or + π)
        EXPECT_LT(test::translationError(arm.fk(sol.q.data()), target), 1e-10);
        EXPECT_LT(test::rotationError(arm.fk(sol.q.data()), target), 1e-10);
      }
    ++solved;
  }
  EXPECT_GT(reachable, samples / 2);
  EXPECT_GT(solved, 0);
  if (expect_seed_failures)
    EXPECT_GT(seed_a1_fails, 0) << "no case where the seed's A1 fails: the regression is not exercised";
}

TEST(IkFreeJoints, ShoulderOnTheA1AxisOpw) {
  checkFreeShoulder(Arm("kr16ks", "flange"), "kr16ks", "opw", test::testSamples(30), false);
  checkFreeShoulder(Arm("kr16ks", "flange").limitA5(40 * M_PI / 180), "kr16ks, A5 within 40 deg", "opw",
                    test::testSamples(40), true);
}
// An A1 range that does not hold the seed's half turns (100° to 350°, seeds at 0 or inside): the search
// must still reach every angle the range allows (e.g. 200°, 200° away from a zero seed).
TEST(IkFreeJoints, ShoulderOnTheA1AxisWithAnOffsetA1Range) {
  const double deg = M_PI / 180;
  checkFreeShoulder(Arm("kr16ks", "flange").limitA5(40 * deg).limitA1(100 * deg, 350 * deg),
                    "kr16ks, A1 in [100, 350] deg, A5 within 40 deg", "opw", test::testSamples(30), true);
}
TEST(IkFreeJoints, ShoulderOnTheA1AxisKr6) {
  checkFreeShoulder(Arm("kr6", "flange").limitA5(40 * M_PI / 180), "kr6, A5 within 40 deg", "opw",
                    test::testSamples(30), true);
}
TEST(IkFreeJoints, ShoulderOnTheA1AxisPaulAndQuadratic) {
  const Arm arm = Arm("kr16ks", "flange").limitA5(40 * M_PI / 180);
  checkFreeShoulder(arm, "kr16ks, A5 within 40 deg", "paul", test::testSamples(20), true);
  checkFreeShoulder(arm, "kr16ks, A5 within 40 deg", "quadratic", test::testSamples(20), true);
}

// In the warning band (|sin A5| = 1e-9) nothing is free: the solution is the exact one, A4 the
// generating value (or its other wrist), not the seed's.
TEST(IkFreeJoints, TheNearSingularBandIsExactAndNotFree) {
  const Arm arm("kr16ks");
  IkSolverHandle h = arm.make("opw");
  const double q[6] = {0.3, -1.2, 1.1, 0.7, 1e-9, -0.4};
  const KDL::Frame target = arm.fk(q);
  KDL::JntArray seed(6), out(6);
  for (unsigned i = 0; i < 6; ++i) seed(i) = q[i];
  seed(3) = q[3] + 1.0;
  seed(5) = q[5] - 1.0;
  const int code = h.solver->CartToJnt(seed, target, out);
  EXPECT_EQ(code, Analytic::W_SINGULAR + ik::kWristSingular);
  EXPECT_LT(test::rotationError(arm.fk(out), target), 1e-12);
  EXPECT_LT(test::translationError(arm.fk(out), target), 1e-12);
  const double d4 = std::abs(std::remainder(out(3) - q[3], M_PI));  // A4 or A4 + π
  EXPECT_LT(d4, 1e-6);
  ik::IkSolutionSet all;
  h.analytic()->CartToJntAll(target, all, &seed);
  for (const auto& s : all.solutions) EXPECT_EQ(s.free, 0u);
}

// An arm with a1 = a2 = 0, stretched upright, tool up: the wrist centre on the A1 axis, A5 = 0 and the
// elbow stretched (code 107), with A1, A4 and A6 all on one line, so only A1 ± A4 ± A6 is defined. The
// solver's choice is the brute-force optimum over A1 with the wrist split at every A1, and exact.
TEST(IkFreeJoints, TripleSingularity) {
  SCOPED_TRACE(test::seedTrace());
  const Arm arm(opwChain(0, 0), 3.0);
  IkSolverHandle h = arm.make("opw");
  ASSERT_TRUE(h) << h.error;
  const ik::OpwModel& m = h.analytic()->model();
  std::mt19937_64 rng(test::testSeed() + 79);
  for (int s = 0; s < test::testSamples(4); ++s) {
    const double q[6] = {std::uniform_real_distribution<double>(-2, 2)(rng),
                         -M_PI / 2,
                         0,
                         std::uniform_real_distribution<double>(-2, 2)(rng),
                         0,
                         std::uniform_real_distribution<double>(-2, 2)(rng)};
    const KDL::Frame target = arm.fk(q);
    double seed[6];
    for (unsigned i = 0; i < 6; ++i) seed[i] = std::uniform_real_distribution<double>(-2.5, 2.5)(rng);
    KDL::JntArray js(6), out(6);
    for (unsigned i = 0; i < 6; ++i) js(i) = seed[i];
    const int code = h.solver->CartToJnt(js, target, out);
    ASSERT_EQ(code, Analytic::W_SINGULAR + 7) << h.solver->strError(code);
    expectExactAndNearest(arm, out, target, ik::DistanceMetric::l2, seed, bruteOverA1(arm, m, target, seed, 720), 1e-8);
    // Neither A1 nor A4 is simply the seed's: the motion is shared by the three coaxial joints.
    EXPECT_GT(std::abs(out(0) - seed[0]), 1e-6);
    EXPECT_GT(std::abs(out(3) - seed[3]), 1e-6);
  }
}

// The smallest metric (long double) over every in-limit candidate of \p all: each branch with each joint
// at any of its 2π variants inside the limits.
long double smallestCost(const ik::IkSolutionSet& all, const double* seed, const Arm& arm, ik::DistanceMetric m) {
  long double best = kInf;
  for (const ik::IkSolution& s : all.solutions) {
    if (!s.valid || !s.in_limits) continue;
    double q[6];
    for (int i = 0; i < 6; ++i) {  // per joint, the variant of smallest distance (every metric is monotone in each)
      const unsigned u = static_cast<unsigned>(i);
      q[i] = s.q[u];
      for (int k = -3; k <= 3; ++k) {
        const double c = s.q[u] + k * core::kTwoPi;
        if (c >= arm.lo(u) && c <= arm.hi(u) &&
            std::abs(static_cast<long double>(c) - seed[i]) < std::abs(static_cast<long double>(q[i]) - seed[i]))
          q[i] = c;
      }
    }
    best = std::min(best, metricCost<long double>(m, q, seed, arm.v));
  }
  return best;
}

TEST(IkSeeds, HugeFiniteSeedsGiveTheNearestSolutionInEveryMetric) {
  // Issue 23: with seeds of 1e154 and more, the squared distances overflowed (l2: Σd² = inf, as did
  // d / v of the time metric for a speed limit below 1 rad/s), no branch was cheaper than infinity, and
  // CartToJnt said E_NO_SOLUTION_IN_LIMITS. The answer must be the candidate of least metric, measured
  // here in long double; the batch (every SIMD level) gives the same answer.
  Arm arm("kr16ks", "flange");
  for (unsigned i = 0; i < 6; ++i) arm.v(i) = 0.25 + 0.1 * i;  // below 1 rad/s: d / v overflows near 1.8e308
  const double q0[6] = {0.3, -1.2, 1.1, 0.7, 0.9, -0.4};
  const KDL::Frame target = arm.fk(q0);
  const double big = std::numeric_limits<double>::max();
  const std::vector<std::array<double, 6>> seeds = {
      {1e154, 1e154, 1e154, 1e154, 1e154, 1e154}, {1e200, 1e200, 1e200, 1e200, 1e200, 1e200},
      {1e300, 1e300, 1e300, 1e300, 1e300, 1e300}, {-1e300, -1e300, -1e300, -1e300, -1e300, -1e300},
      {1e300, 0.3, -1e300, 0.7, 1e154, -0.4},     {0.3, -1.2, 1.1, 0.7, 0.9, 1e200},
      {big, -big, big, -big, big, -big}};
  for (const ik::DistanceMetric m : {ik::DistanceMetric::l2, ik::DistanceMetric::max_abs, ik::DistanceMetric::time}) {
    IkSolverHandle h = arm.make("opw", m);
    for (const auto& seed : seeds) {
      SCOPED_TRACE("metric " + std::to_string(static_cast<int>(m)) + ", seed " + std::to_string(seed[0]) + " ...");
      KDL::JntArray js(6), out(6);
      for (unsigned i = 0; i < 6; ++i) js(i) = seed[i];
      ASSERT_GE(h.solver->CartToJnt(js, target, out), 0);
      EXPECT_LT(test::translationError(arm.fk(out), target), 1e-9);
      ik::IkSolutionSet all;
      ASSERT_GE(h.analytic()->CartToJntAll(target, all), 0);
      const long double best = smallestCost(all, seed.data(), arm, m);
      EXPECT_LE(metricCost<long double>(m, out.data.data(), seed.data(), arm.v), best * (1 + 1e-12L));
      for (const ik::SimdLevel level :
           {ik::SimdLevel::scalar, ik::SimdLevel::sse2, ik::SimdLevel::avx2, ik::SimdLevel::avx512}) {
        ik::BatchOptions o;
        o.simd = level;
        double q[6];
        int code = -1;
        ik::solveNearestBatch(*h.analytic(), &target, 1, {seed.data(), 1}, q, &code, o);
        ASSERT_GE(code, 0) << ik::simdLevelName(level);
        for (unsigned i = 0; i < 6; ++i) EXPECT_EQ(q[i], out(i)) << ik::simdLevelName(level) << " joint " << i;
      }
    }
  }
}

TEST(IkSeeds, HugeSeedsOnTheAlignedWristSplitIt) {
  // A5 = 0: A4 and A6 are chosen together on their line (splitWrist), whose distances overflowed too.
  Arm arm(opwChain(0.26, 0.035), 6.0);
  const double q0[6] = {0.2, -1.0, 0.8, 0.5, 0.0, -0.3};
  const KDL::Frame target = arm.fk(q0);
  IkSolverHandle h = arm.make("opw");
  for (const double big : {1e154, 1e200, -1e300, std::numeric_limits<double>::max()}) {
    SCOPED_TRACE(big);
    KDL::JntArray js(6), out(6);
    for (unsigned i = 0; i < 6; ++i) js(i) = i == 3 || i == 5 ? big : q0[i];
    ASSERT_GE(h.solver->CartToJnt(js, target, out), 0);
    EXPECT_LT(test::translationError(arm.fk(out), target), 1e-9);
    EXPECT_LT(test::rotationError(arm.fk(out), target), 1e-9);
    for (unsigned i = 0; i < 6; ++i) EXPECT_TRUE(out(i) >= arm.lo(i) && out(i) <= arm.hi(i)) << i;
    ik::IkSolutionSet all;
    EXPECT_GE(h.analytic()->CartToJntAll(target, all, &js), 0);
  }
}

}  // namespace
}  // namespace kuka_kdl
