// The public batch API (kuka_kdl/ik/batch.hpp) against the solver's own one-target calls: for every
// target of a mixed, seeded set (in-limit poses, exact and near wrist and shoulder singularities, poses
// out of reach or outside the limits, non-finite and improper frames) solveAllBatch equals CartToJntAll
// and solveNearestBatch equals CartToJnt, at every SIMD level and thread count, with no seed, one seed
// and a seed per target. The SIMD kernel itself is tested against opwSolve in test_batch_kernel.cpp.
#include <kuka_kdl/conventions/status_turn.hpp>
#include <kuka_kdl/ik/batch.hpp>
#include <kuka_kdl/ik/factory.hpp>
#include <kuka_kdl/model/robot_model.hpp>

#include "src/ik/kernels/opw_kernel.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>
#include <kdl/chainfksolverpos_recursive.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <limits>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace kuka_kdl {
namespace {

using ik::BatchOptions;
using ik::BatchSeeds;
using ik::IkSolutionSet;
using ik::SimdLevel;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Targets {
  std::vector<KDL::Frame> frames;
  std::vector<double> seeds;  // 6 per target
};

// The targets as row-major 4x4 matrices (ik::FrameRows with stride 16).
std::vector<double> rowsOf(const std::vector<KDL::Frame>& frames) {
  std::vector<double> rows(16 * frames.size());
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const KDL::Frame& f = frames[k];
    const double m[16] = {f.M(0, 0), f.M(0, 1), f.M(0, 2), f.p(0), f.M(1, 0), f.M(1, 1), f.M(1, 2), f.p(1),
                          f.M(2, 0), f.M(2, 1), f.M(2, 2), f.p(2), 0,         0,         0,         1};
    std::copy(m, m + 16, rows.data() + 16 * k);
  }
  return rows;
}

KDL::JntArray randomInLimits(const KinematicChain& kc, std::mt19937_64& rng) {
  KDL::JntArray q(6);
  for (unsigned j = 0; j < 6; ++j) {
    std::uniform_real_distribution<double> d(kc.joints[j].limits.lower, kc.joints[j].limits.upper);
    q(j) = d(rng);
  }
  return q;
}

// A configuration whose wrist centre is on the A1 axis (the KUKA arms have b = 0): A2 found by bisection
// on the canonical wrist centre's x at A1 = 0, for the given A3.
KDL::JntArray onA1Axis(const ChainIkSolverPos_Analytic& solver, KDL::ChainFkSolverPos_recursive& fk, double q3) {
  const ik::KernelModel km(solver.model());
  KDL::JntArray q(6);
  q(2) = q3;
  q(4) = 0.7;
  const auto wx = [&](double q2) {
    q(1) = q2;
    KDL::Frame f;
    fk.JntToCart(q, f);
    ik::CanonicalTarget ct;
    ik::canonicalTarget(km, core::toEigen(f), nullptr, ct);
    return ct.w.x();
  };
  double lo = -2.5, hi = 0.5;  // A2 from far back to forward: the wrist centre crosses the axis
  const double f_lo = wx(lo);
  for (int it = 0; it < 200 && hi - lo > 1e-15; ++it) {
    const double mid = 0.5 * (lo + hi);
    ((wx(mid) > 0) == (f_lo > 0) ? lo : hi) = mid;
  }
  q(1) = 0.5 * (lo + hi);
  return q;
}

// The mixed target set: mostly in-limit poses, with every kind of edge at scattered positions.
Targets mixedTargets(const KinematicChain& kc, const ChainIkSolverPos_Analytic& solver, int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  KDL::ChainFkSolverPos_recursive fk(kc.chain);
  Targets t;
  for (int k = 0; k < n; ++k) {
    KDL::JntArray q = randomInLimits(kc, rng);
    const KDL::JntArray s = randomInLimits(kc, rng);
    KDL::Frame f;
    // The first 40 targets take every kind once, so that a scaled-down run (KUKA_KDL_TEST_SCALE) has each.
    const int drawn = static_cast<int>(rng() % 40), kind = k < 40 ? k : drawn;
    if (kind == 0) q(4) = 0;                                                  // exact wrist singularity
    if (kind == 1) q(4) = std::ldexp(1.0, -static_cast<int>(rng() % 40));     // near it
    if (kind == 2) q(2) = solver.model().q3Stretched();                       // elbow stretched
    if (kind == 3 && (k % 7 == 0 || k == 3)) q = onA1Axis(solver, fk, q(2));  // shoulder (slow: A1 searched)
    fk.JntToCart(q, f);
    if (kind == 4) f.p = f.p * 3.0;                                  // out of reach
    if (kind == 5) f.p.x(kNaN);                                      // non-finite
    if (kind == 6) f.M = KDL::Rotation(1, 0, 0, 0, 1, 0, 0, 0, -1);  // a mirror
    if (kind == 7) f.M = KDL::Rotation::RPY(0.1, 0.2, 0.3) * f.M;    // often outside the limits
    t.frames.push_back(f);
    for (unsigned j = 0; j < 6; ++j) t.seeds.push_back(s(j));
  }
  return t;
}

void expectSameSet(const IkSolutionSet& a, const IkSolutionSet& b, const std::string& where) {
  ASSERT_EQ(a.valid_count, b.valid_count) << where;
  ASSERT_EQ(a.in_limits_count, b.in_limits_count) << where;
  for (std::size_t k = 0; k < 8; ++k) {
    const ik::IkSolution &x = a.solutions[k], &y = b.solutions[k];
    ASSERT_EQ(x.valid, y.valid) << where << " branch " << k;
    ASSERT_EQ(x.in_limits, y.in_limits) << where << " branch " << k;
    ASSERT_EQ(x.branch, y.branch) << where << " branch " << k;
    ASSERT_EQ(x.status, y.status) << where << " branch " << k;
    ASSERT_EQ(x.turn, y.turn) << where << " branch " << k;
    ASSERT_EQ(x.singular, y.singular) << where << " branch " << k;
    ASSERT_EQ(x.free, y.free) << where << " branch " << k;
    for (std::size_t i = 0; i < 6; ++i)
      ASSERT_NEAR(x.q[i], y.q[i], 1e-12) << where << " branch " << k << " joint " << i;
  }
}

struct Fixture {
  RobotModel model;
  KinematicChain kc;
  ChainIkSolverPos_OPW solver;
  explicit Fixture(const std::string& urdf)
      : model(RobotModel::fromFile(test::urdfPath(urdf))),
        kc(model.chain("base_link", "tool0")),
        solver(kc.chain, kc.lowerLimits(), kc.upperLimits()) {}
};

class BatchApi : public ::testing::TestWithParam<const char*> {};

// Every level the CPU has, every thread count, every seed layout: CartToJntAll's answer, target by target.
TEST_P(BatchApi, AllSolutionsEqualCartToJntAll) {
  SCOPED_TRACE(test::seedTrace());
  Fixture fx(GetParam());
  const int n = test::testSamples(3000);
  const Targets t = mixedTargets(fx.kc, fx.solver, n, test::testSeed());
  for (const std::size_t seed_count : {std::size_t{0}, std::size_t{1}, static_cast<std::size_t>(n)}) {
    std::vector<IkSolutionSet> expected(static_cast<std::size_t>(n));
    std::vector<int> expected_codes(static_cast<std::size_t>(n));
    for (std::size_t k = 0; k < expected.size(); ++k) {
      KDL::JntArray s(6);
      const std::size_t at = seed_count == 1 ? 0 : k;
      for (unsigned j = 0; j < 6; ++j) s(j) = t.seeds[6 * at + j];
      expected_codes[k] = fx.solver.CartToJntAll(t.frames[k], expected[k], seed_count ? &s : nullptr);
    }
    // The mix reaches every kind of answer (else the comparison below would not cover it).
    unsigned free_bits = 0;
    std::set<int> kinds;
    for (std::size_t k = 0; k < expected.size(); ++k) {
      kinds.insert(expected_codes[k] > 100 ? 100 + (expected_codes[k] & 3) : expected_codes[k]);
      for (const auto& sol : expected[k].solutions) free_bits |= sol.free;
    }
    for (const int code : {0, 101, 102, ChainIkSolverPos_Analytic::E_OUT_OF_REACH,
                           ChainIkSolverPos_Analytic::E_NON_FINITE_INPUT, ChainIkSolverPos_Analytic::E_INVALID_TARGET})
      EXPECT_EQ(kinds.count(code), 1u) << "no target with code " << code;
    EXPECT_EQ(free_bits, unsigned{ik::kWristSingular | ik::kShoulderSingular});
    for (const SimdLevel level :
         {SimdLevel::scalar, SimdLevel::sse2, SimdLevel::avx2, SimdLevel::avx512, SimdLevel::automatic})
      for (const unsigned threads : {1u, 2u, 0u}) {
        const std::string where = std::string(ik::simdLevelName(level)) + ", " + std::to_string(threads) +
                                  " threads, " + std::to_string(seed_count) + " seeds";
        std::vector<IkSolutionSet> out(expected.size());
        std::vector<int> codes(expected.size(), 12345);
        BatchOptions o;
        o.threads = threads;
        o.simd = level;
        KDL::Frame nan_frame;
        nan_frame.p.x(kNaN);
        IkSolutionSet scratch;
        fx.solver.CartToJntAll(nan_frame, scratch);  // the solver's last error is now E_NON_FINITE_INPUT
        const ik::BatchSummary sum = ik::solveAllBatch(fx.solver, t.frames.data(), out.size(), out.data(), codes.data(),
                                                       {t.seeds.data(), seed_count}, o);
        EXPECT_EQ(fx.solver.getError(), ChainIkSolverPos_Analytic::E_NON_FINITE_INPUT)
            << "the batch only reads the solver";
        EXPECT_EQ(sum.simd, ik::effectiveSimdLevel(level));
        EXPECT_GE(sum.threads, 1u);
        std::size_t failed = 0;
        for (std::size_t k = 0; k < out.size(); ++k) {
          ASSERT_EQ(codes[k], expected_codes[k]) << where << ", target " << k;
          expectSameSet(out[k], expected[k], where + ", target " + std::to_string(k));
          failed += codes[k] < 0;
        }
        EXPECT_EQ(sum.failed, failed);
        EXPECT_EQ(sum.solved + sum.failed, out.size());
      }
  }
}

TEST_P(BatchApi, NearestEqualsCartToJnt) {
  SCOPED_TRACE(test::seedTrace());
  Fixture fx(GetParam());
  const int n = test::testSamples(3000);
  const Targets t = mixedTargets(fx.kc, fx.solver, n, test::testSeed() + 1);
  for (const std::size_t seed_count : {std::size_t{1}, static_cast<std::size_t>(n)}) {
    std::vector<double> expected(6 * static_cast<std::size_t>(n), -99.0);
    std::vector<int> expected_codes(static_cast<std::size_t>(n));
    for (std::size_t k = 0; k < expected_codes.size(); ++k) {
      KDL::JntArray s(6), q(6);
      const std::size_t at = seed_count == 1 ? 0 : k;
      for (unsigned j = 0; j < 6; ++j) s(j) = t.seeds[6 * at + j], q(j) = -99.0;
      expected_codes[k] = fx.solver.CartToJnt(s, t.frames[k], q);
      for (unsigned j = 0; j < 6; ++j) expected[6 * k + j] = q(j);  // -99 where CartToJnt left q unchanged
    }
    for (const SimdLevel level : {SimdLevel::scalar, SimdLevel::sse2, SimdLevel::avx2, SimdLevel::avx512})
      for (const unsigned threads : {1u, 2u}) {
        std::vector<double> q(expected.size(), -99.0);
        std::vector<int> codes(expected_codes.size());
        BatchOptions o;
        o.threads = threads;
        o.simd = level;
        ik::solveNearestBatch(fx.solver, t.frames.data(), codes.size(), {t.seeds.data(), seed_count}, q.data(),
                              codes.data(), o);
        for (std::size_t k = 0; k < codes.size(); ++k) {
          ASSERT_EQ(codes[k], expected_codes[k]) << ik::simdLevelName(level) << ", target " << k;
          for (std::size_t j = 0; j < 6; ++j) ASSERT_NEAR(q[6 * k + j], expected[6 * k + j], 1e-12) << "target " << k;
        }
      }
  }
}

INSTANTIATE_TEST_SUITE_P(Arms, BatchApi, ::testing::Values("kr16ks.urdf", "kr6.urdf"));

// The targets as 4x4 row-major matrices, \p stride doubles apart (the padding NaN: never read).
std::vector<double> matrixRows(const std::vector<KDL::Frame>& frames, std::size_t stride) {
  std::vector<double> rows(stride * frames.size(), kNaN);
  for (std::size_t k = 0; k < frames.size(); ++k) {
    double* m = rows.data() + stride * k;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) m[4 * r + c] = frames[k].M(r, c);
      m[4 * r + 3] = frames[k].p(r);
    }
  }
  return rows;
}

// The plain-data solveAllBatch: bit for bit the solution sets of the frame call (and CartToJntAll's codes).
TEST_P(BatchApi, PlainArraysEqualTheSolutionSets) {
  SCOPED_TRACE(test::seedTrace());
  Fixture fx(GetParam());
  const std::size_t n = static_cast<std::size_t>(test::testSamples(2000));
  const Targets t = mixedTargets(fx.kc, fx.solver, static_cast<int>(n), test::testSeed() + 2);
  for (const std::size_t seed_count : {std::size_t{0}, std::size_t{1}, n}) {
    std::vector<IkSolutionSet> sets(n);
    std::vector<int> set_codes(n);
    ik::solveAllBatch(fx.solver, t.frames.data(), n, sets.data(), set_codes.data(), {t.seeds.data(), seed_count});
    for (std::size_t k = 0; k < n; k += 97) {  // and the scalar solver's own call, on a sample
      IkSolutionSet one;
      KDL::JntArray s(6);
      for (unsigned j = 0; j < 6; ++j) s(j) = t.seeds[6 * (seed_count == 1 ? 0 : k) + j];
      ASSERT_EQ(fx.solver.CartToJntAll(t.frames[k], one, seed_count ? &s : nullptr), set_codes[k]) << k;
      expectSameSet(sets[k], one, "target " + std::to_string(k));
    }
    for (const SimdLevel level : {SimdLevel::scalar, SimdLevel::sse2, SimdLevel::avx2, SimdLevel::avx512})
      for (const unsigned threads : {1u, 3u}) {
        const std::size_t stride = threads == 1 ? 16 : 19;
        const std::vector<double> rows = matrixRows(t.frames, stride);
        std::vector<double> q(48 * n, -7.0);
        std::vector<std::uint8_t> valid(8 * n, 2), in_limits(8 * n, 2), status(8 * n, 99), turn(8 * n, 99),
            singular(8 * n, 99);
        std::vector<int> codes(n, 12345);
        ik::BranchArrays out;
        out.q = q.data(), out.codes = codes.data(), out.status = status.data(), out.turn = turn.data();
        out.valid = reinterpret_cast<bool*>(valid.data()), out.in_limits = reinterpret_cast<bool*>(in_limits.data());
        out.singular = singular.data(), out.invalid_q = kNaN;
        BatchOptions o;
        o.threads = threads;
        o.simd = level;
        std::vector<IkSolutionSet> level_sets(n);  // the frame call at this level: the reference, bit for bit
        ik::solveAllBatch(fx.solver, t.frames.data(), n, level_sets.data(), set_codes.data(),
                          {t.seeds.data(), seed_count}, o);
        ik::solveAllBatch(fx.solver, ik::FrameRows{rows.data(), stride}, n, out, {t.seeds.data(), seed_count}, o);
        for (std::size_t k = 0; k < n; ++k) {
          ASSERT_EQ(codes[k], set_codes[k]) << "target " << k;
          for (std::size_t b = 0; b < 8; ++b) {
            const ik::IkSolution& x = level_sets[k].solutions[b];
            const std::size_t e = 8 * k + b;
            ASSERT_EQ(valid[e], x.valid) << k << " " << b;
            ASSERT_EQ(in_limits[e], x.in_limits) << k << " " << b;
            ASSERT_EQ(status[e], x.status) << k << " " << b;
            ASSERT_EQ(turn[e], x.turn) << k << " " << b;
            ASSERT_EQ(singular[e], x.singular) << k << " " << b;
            for (std::size_t j = 0; j < 6; ++j)
              if (x.valid)
                ASSERT_EQ(q[6 * e + j], x.q[j]) << k << " " << b << " " << j;  // bit for bit
              else
                ASSERT_TRUE(std::isnan(q[6 * e + j])) << k << " " << b << " " << j;
          }
        }
      }
  }
}

// The plain-data solveNearestBatch: bit for bit the frame call's q and codes, CartToJnt's on a sample, and
// the Status and branch of CartToJntAll seeded with the answer (what `ik --batch` used a second solve for).
TEST_P(BatchApi, PlainNearestEqualsTheFrameCallAndClassifiesIt) {
  SCOPED_TRACE(test::seedTrace());
  Fixture fx(GetParam());
  const std::size_t n = static_cast<std::size_t>(test::testSamples(2000));
  const Targets t = mixedTargets(fx.kc, fx.solver, static_cast<int>(n), test::testSeed() + 3);
  const KDL::JntArray lo = fx.kc.lowerLimits(), hi = fx.kc.upperLimits();
  for (const std::size_t seed_count : {std::size_t{1}, n}) {
    std::vector<double> expected(6 * n, -99.0);
    std::vector<int> expected_codes(n);
    ik::solveNearestBatch(fx.solver, t.frames.data(), n, {t.seeds.data(), seed_count}, expected.data(),
                          expected_codes.data());
    const std::vector<double> rows = matrixRows(t.frames, 16);
    std::vector<double> q(6 * n, -99.0);
    std::vector<int> codes(n);
    std::vector<std::int8_t> status(n, 55), branch(n, 55);
    std::vector<std::uint8_t> turn(n, 99), in_limits(n, 2);
    const ik::NearestArrays out{q.data(),      codes.data(), status.data(),
                                branch.data(), turn.data(),  reinterpret_cast<bool*>(in_limits.data())};
    BatchOptions o;
    o.threads = 2;
    ik::solveNearestBatch(fx.solver, ik::FrameRows{rows.data(), 16}, n, {t.seeds.data(), seed_count}, out, o);
    std::size_t classified = 0;
    for (std::size_t k = 0; k < n; ++k) {
      ASSERT_EQ(codes[k], expected_codes[k]) << "target " << k;
      for (std::size_t j = 0; j < 6; ++j) ASSERT_EQ(q[6 * k + j], expected[6 * k + j]) << "target " << k;
      KDL::JntArray seed(6), qk(6);
      for (unsigned j = 0; j < 6; ++j) seed(j) = t.seeds[6 * (seed_count == 1 ? 0 : k) + j];
      if (k % 97 == 0) {
        ASSERT_EQ(fx.solver.CartToJnt(seed, t.frames[k], qk), codes[k]) << k;
        if (codes[k] >= 0)
          for (unsigned j = 0; j < 6; ++j) ASSERT_NEAR(qk(j), q[6 * k + j], 1e-12) << k;
      }
      if (codes[k] < 0) {
        EXPECT_EQ(status[k], -1);
        EXPECT_EQ(branch[k], -1);
        EXPECT_EQ(in_limits[k], 0);
        continue;
      }
      for (unsigned j = 0; j < 6; ++j) qk(j) = q[6 * k + j];
      IkSolutionSet set;
      fx.solver.CartToJntAll(t.frames[k], set, &qk);
      int want_status = -1, want_branch = -1;
      for (const auto& sol : set.solutions) {
        bool same = sol.valid;
        for (unsigned j = 0; j < 6 && same; ++j) same = std::abs(std::remainder(sol.q[j] - qk(j), 2 * M_PI)) < 1e-6;
        if (same) want_status = sol.status, want_branch = sol.branch;
      }
      ASSERT_EQ(status[k], want_status) << "target " << k;
      ASSERT_EQ(branch[k], want_branch) << "target " << k;
      ASSERT_EQ(ik::branchOf(set, &q[6 * k]), want_branch) << "target " << k;
      classified += want_status >= 0;
      ASSERT_EQ(turn[k], conventions::kukaTurn(&q[6 * k])) << "target " << k;
      bool in = true;
      for (unsigned j = 0; j < 6; ++j) in = in && !(q[6 * k + j] < lo(j) || q[6 * k + j] > hi(j));
      ASSERT_EQ(in_limits[k] != 0, in) << "target " << k;
    }
    EXPECT_GT(classified, n / 2);
  }
}

TEST(BatchApiErrors, PlainDataPreconditionsThrow) {
  Fixture fx("kr16ks.urdf");
  std::vector<double> rows(32, 0.0), q(12);
  std::vector<int> codes(2);
  const double seed[6] = {};
  ik::BranchArrays all;
  EXPECT_THROW(ik::solveAllBatch(fx.solver, ik::FrameRows{rows.data(), 16}, 2, all), std::invalid_argument);
  all.codes = codes.data();
  EXPECT_THROW(ik::solveAllBatch(fx.solver, ik::FrameRows{rows.data(), 12}, 2, all), std::invalid_argument);
  EXPECT_THROW(ik::solveAllBatch(fx.solver, ik::FrameRows{nullptr, 16}, 2, all), std::invalid_argument);
  const ik::NearestArrays near{q.data(), codes.data()};
  EXPECT_THROW(ik::solveNearestBatch(fx.solver, ik::FrameRows{rows.data(), 16}, 2, {}, near), std::invalid_argument);
  EXPECT_THROW(ik::solveNearestBatch(fx.solver, ik::FrameRows{rows.data(), 16}, 2, {seed, 1}, ik::NearestArrays{}),
               std::invalid_argument);
  EXPECT_NO_THROW(ik::solveAllBatch(fx.solver, ik::FrameRows{nullptr, 0}, 0, ik::BranchArrays{}));
}

// Ranges that reach beyond ±π on one side only (the 2π-variant search of the describe step, also with an
// infinite side): the batch's describe at every level equals CartToJntAll's.
TEST(BatchApiLimits, OneSidedWideRangesGiveTheSameVariants) {
  SCOPED_TRACE(test::seedTrace());
  const RobotModel model = RobotModel::fromFile(test::urdfPath("kr16ks.urdf"));
  const KinematicChain kc = model.chain("base_link", "tool0");
  KDL::JntArray lo = kc.lowerLimits(), hi = kc.upperLimits();
  lo(0) = -2.5, hi(0) = 4.5;                                      // A1 beyond +π
  lo(3) = -1.0, hi(3) = 6.0;                                      // A4 beyond +π
  lo(5) = -std::numeric_limits<double>::infinity(), hi(5) = 1.0;  // A6 down to −∞
  ChainIkSolverPos_OPW solver(kc.chain, lo, hi);
  const Targets t = mixedTargets(kc, solver, 4000, test::testSeed() + 4);
  std::vector<IkSolutionSet> expected(t.frames.size());
  std::vector<int> expected_codes(t.frames.size());
  int variants = 0;  // solutions whose stored value is a 2π variant (outside (−π, π])
  for (std::size_t k = 0; k < t.frames.size(); ++k) {
    expected_codes[k] = solver.CartToJntAll(t.frames[k], expected[k]);
    for (const auto& sol : expected[k].solutions)
      for (double v : sol.q) variants += sol.valid && std::abs(v) > 3.1416;
  }
  EXPECT_GT(variants, 1000);
  for (const SimdLevel level : {SimdLevel::scalar, SimdLevel::sse2, SimdLevel::avx2, SimdLevel::avx512}) {
    std::vector<IkSolutionSet> out(t.frames.size());
    std::vector<int> codes(t.frames.size());
    BatchOptions o;
    o.simd = level;
    ik::solveAllBatch(solver, t.frames.data(), out.size(), out.data(), codes.data(), {}, o);
    for (std::size_t k = 0; k < out.size(); ++k) {
      ASSERT_EQ(codes[k], expected_codes[k]) << ik::simdLevelName(level) << ", target " << k;
      expectSameSet(out[k], expected[k], std::string(ik::simdLevelName(level)) + ", target " + std::to_string(k));
    }
  }
}

// Limits no joint value can meet: a lower limit of +∞ (and upper +∞), an upper limit of −∞, NaN on one side.
// nearestVariant skips a bound that is not finite and then finds no variant inside; the batch's describe and
// nearest step at every level give the same sets, codes and joint values as the scalar solver.
TEST(BatchApiLimits, DegenerateLimitsGiveTheScalarSolversAnswers) {
  SCOPED_TRACE(test::seedTrace());
  const RobotModel model = RobotModel::fromFile(test::urdfPath("kr16ks.urdf"));
  const KinematicChain kc = model.chain("base_link", "tool0");
  constexpr double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  const struct {
    unsigned joint;
    double lo, hi;
  } cases[] = {{1, inf, inf}, {2, -inf, -inf}, {4, nan, 1.0}, {0, -1.0, nan}, {3, inf, nan}, {5, nan, -inf}};
  for (const auto& c : cases) {
    SCOPED_TRACE("A" + std::to_string(c.joint + 1) + " in [" + std::to_string(c.lo) + ", " + std::to_string(c.hi) +
                 "]");
    KDL::JntArray lo = kc.lowerLimits(), hi = kc.upperLimits();
    lo(c.joint) = c.lo, hi(c.joint) = c.hi;
    ChainIkSolverPos_OPW solver(kc.chain, lo, hi);
    const Targets t = mixedTargets(kc, solver, 1000, test::testSeed() + 9);
    const std::size_t n = t.frames.size();
    std::vector<IkSolutionSet> expected(n);
    std::vector<int> expected_all(n), expected_near(n);
    std::vector<double> expected_q(6 * n, -99.0);
    for (std::size_t k = 0; k < n; ++k) {
      expected_all[k] = solver.CartToJntAll(t.frames[k], expected[k]);
      KDL::JntArray s(6), q(6);
      for (unsigned j = 0; j < 6; ++j) s(j) = t.seeds[6 * k + j], q(j) = -99.0;
      expected_near[k] = solver.CartToJnt(s, t.frames[k], q);
      for (unsigned j = 0; j < 6; ++j) expected_q[6 * k + j] = q(j);
    }
    for (const SimdLevel level : {SimdLevel::sse2, SimdLevel::avx2, SimdLevel::avx512}) {
      SCOPED_TRACE(ik::simdLevelName(level));
      BatchOptions o;
      o.simd = level;
      std::vector<IkSolutionSet> out(n);
      std::vector<int> codes(n);
      ik::solveAllBatch(solver, t.frames.data(), n, out.data(), codes.data(), {}, o);
      EXPECT_EQ(codes, expected_all);
      std::size_t mismatches = 0;
      for (std::size_t k = 0; k < n; ++k) mismatches += std::memcmp(&out[k], &expected[k], sizeof(IkSolutionSet)) != 0;
      EXPECT_EQ(mismatches, 0u);
      std::vector<double> q(6 * n, -99.0);
      ik::solveNearestBatch(solver, t.frames.data(), n, {t.seeds.data(), n}, q.data(), codes.data(), o);
      EXPECT_EQ(codes, expected_near);
      EXPECT_EQ(std::memcmp(q.data(), expected_q.data(), sizeof(double) * q.size()), 0);
    }
  }
}

// Joint values far beyond ±π (A1 without limits, seeds up to 1e13 rad): the nearest solution's Status and branch
// in the batch at every level are branchOf's in CartToJntAll seeded with the answer, whose remainder is exact
// where a cheap reduction of such a difference is not.
TEST(BatchApiLimits, HugeJointValuesClassifyAsTheScalarSolver) {
  SCOPED_TRACE(test::seedTrace());
  const RobotModel model = RobotModel::fromFile(test::urdfPath("kr16ks.urdf"));
  const KinematicChain kc = model.chain("base_link", "tool0");
  KDL::JntArray lo = kc.lowerLimits(), hi = kc.upperLimits();
  lo(0) = -std::numeric_limits<double>::infinity(), hi(0) = std::numeric_limits<double>::infinity();
  ChainIkSolverPos_OPW solver(kc.chain, lo, hi);
  const Targets t = mixedTargets(kc, solver, 2000, test::testSeed() + 10);
  const std::size_t n = t.frames.size();
  std::vector<double> seeds = t.seeds;
  for (std::size_t k = 0; k < n; ++k) seeds[6 * k] += (k % 2 ? 1.0 : -1.0) * std::pow(10.0, 6.0 + 7.0 * (k % 8) / 7.0);
  std::vector<int> expected_codes(n);
  std::vector<std::int8_t> expected_status(n, -1), expected_branch(n, -1);
  IkSolutionSet seeded;
  for (std::size_t k = 0; k < n; ++k) {
    KDL::JntArray s(6), q(6);
    for (unsigned j = 0; j < 6; ++j) s(j) = seeds[6 * k + j];
    expected_codes[k] = solver.CartToJnt(s, t.frames[k], q);
    if (expected_codes[k] < 0) continue;
    solver.CartToJntAll(t.frames[k], seeded, &q);
    expected_branch[k] = static_cast<std::int8_t>(ik::branchOf(seeded, q.data.data()));
    if (expected_branch[k] >= 0)
      expected_status[k] =
          static_cast<std::int8_t>(seeded.solutions[static_cast<std::size_t>(expected_branch[k])].status);
  }
  EXPECT_GT(std::count(expected_branch.begin(), expected_branch.end(), -1), 0) << "no answer beyond the exact range";
  const std::vector<double> rows = rowsOf(t.frames);
  for (const SimdLevel level : {SimdLevel::sse2, SimdLevel::avx2, SimdLevel::avx512}) {
    SCOPED_TRACE(ik::simdLevelName(level));
    BatchOptions o;
    o.simd = level;
    std::vector<double> q(6 * n);
    std::vector<int> codes(n);
    std::vector<std::int8_t> status(n, 99), branch(n, 99);
    const ik::NearestArrays a{q.data(), codes.data(), status.data(), branch.data()};
    ik::solveNearestBatch(solver, ik::FrameRows{rows.data(), 16}, n, {seeds.data(), n}, a, o);
    EXPECT_EQ(codes, expected_codes);
    EXPECT_EQ(status, expected_status);
    EXPECT_EQ(branch, expected_branch);
  }
}

// Every metric (with the arm's axis speeds for the time metric), on plain and on one-sided wide ranges:
// the batch's nearest step at every level equals CartToJnt's choice.
TEST(BatchApiMetrics, NearestEqualsCartToJntForEveryMetric) {
  SCOPED_TRACE(test::seedTrace());
  const RobotModel model = RobotModel::fromFile(test::urdfPath("kr16ks.urdf"));
  const KinematicChain kc = model.chain("base_link", "tool0");
  KDL::JntArray wide_lo = kc.lowerLimits(), wide_hi = kc.upperLimits();
  wide_lo(3) = -1.0, wide_hi(3) = 6.0;
  wide_lo(5) = -std::numeric_limits<double>::infinity(), wide_hi(5) = 1.0;
  for (const bool wide : {false, true})
    for (const ik::DistanceMetric metric :
         {ik::DistanceMetric::l2, ik::DistanceMetric::max_abs, ik::DistanceMetric::time}) {
      ik::SolverOptions options;
      options.metric = metric;
      ChainIkSolverPos_OPW solver(kc.chain, wide ? wide_lo : kc.lowerLimits(), wide ? wide_hi : kc.upperLimits(),
                                  kc.velocityLimits(), options);
      const Targets t = mixedTargets(kc, solver, 2000, test::testSeed() + 5);
      std::vector<double> expected(6 * t.frames.size(), -99.0);
      std::vector<int> expected_codes(t.frames.size());
      for (std::size_t k = 0; k < t.frames.size(); ++k) {
        KDL::JntArray s(6), q(6);
        for (unsigned j = 0; j < 6; ++j) s(j) = t.seeds[6 * k + j], q(j) = -99.0;
        expected_codes[k] = solver.CartToJnt(s, t.frames[k], q);
        for (unsigned j = 0; j < 6; ++j) expected[6 * k + j] = q(j);
      }
      for (const SimdLevel level : {SimdLevel::sse2, SimdLevel::avx2, SimdLevel::avx512}) {
        std::vector<double> q(expected.size(), -99.0);
        std::vector<int> codes(t.frames.size());
        BatchOptions o;
        o.simd = level;
        ik::solveNearestBatch(solver, t.frames.data(), codes.size(), {t.seeds.data(), codes.size()}, q.data(),
                              codes.data(), o);
        for (std::size_t k = 0; k < codes.size(); ++k) {
          ASSERT_EQ(codes[k], expected_codes[k]) << "metric " << static_cast<int>(metric) << ", target " << k;
          for (std::size_t j = 0; j < 6; ++j)
            ASSERT_EQ(q[6 * k + j], expected[6 * k + j]) << "metric " << static_cast<int>(metric) << ", target " << k;
        }
      }
    }
}

// The two papers' methods have no SIMD kernel: their batch runs their one-pose kernel, with the same answers.
TEST(BatchApiMethods, PaulAndQuadraticEqualTheirOwnCalls) {
  Fixture fx("kr16ks.urdf");
  const Targets t = mixedTargets(fx.kc, fx.solver, 400, test::testSeed() + 2);
  for (const char* name : {"paul", "quadratic"}) {
    IkSolverHandle h = makeIkSolver(name, fx.kc);
    ASSERT_TRUE(h) << name;
    ChainIkSolverPos_Analytic& s = *h.analytic();
    std::vector<IkSolutionSet> out(t.frames.size());
    std::vector<int> codes(t.frames.size());
    BatchOptions o;
    o.threads = 2;
    ik::solveAllBatch(s, t.frames.data(), out.size(), out.data(), codes.data(), {}, o);
    for (std::size_t k = 0; k < out.size(); ++k) {
      IkSolutionSet e;
      ASSERT_EQ(codes[k], s.CartToJntAll(t.frames[k], e)) << name << " target " << k;
      expectSameSet(out[k], e, std::string(name) + " target " + std::to_string(k));
    }
  }
}

TEST(BatchApiErrors, ASolverThatCannotSolveGivesItsCodeForEveryTarget) {
  Fixture fx("kr16ks.urdf");
  KDL::Chain chain = fx.kc.chain;
  ChainIkSolverPos_OPW solver(chain, fx.kc.lowerLimits(), fx.kc.upperLimits());
  chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ)));  // changed after construction
  std::vector<KDL::Frame> targets(300);
  std::vector<IkSolutionSet> out(targets.size());
  std::vector<int> codes(targets.size());
  const ik::BatchSummary sum = ik::solveAllBatch(solver, targets.data(), targets.size(), out.data(), codes.data());
  EXPECT_EQ(sum.failed, targets.size());
  for (int c : codes) ASSERT_EQ(c, KDL::SolverI::E_NOT_UP_TO_DATE);
  solver.updateInternalDataStructures();  // now 7 joints: not OPW-class
  std::vector<double> q(6 * targets.size());
  const double seed[6] = {0, 0, 0, 0, 0, 0};
  ik::solveNearestBatch(solver, targets.data(), targets.size(), {seed, 1}, q.data(), codes.data());
  for (int c : codes) ASSERT_EQ(c, ChainIkSolverPos_Analytic::E_NOT_OPW_CHAIN);
}

TEST(BatchApiErrors, BrokenPreconditionsThrowAndNothingIsWritten) {
  Fixture fx("kr6.urdf");
  std::vector<KDL::Frame> targets(5);
  std::vector<IkSolutionSet> out(5);
  std::vector<int> codes(5, 42);
  std::vector<double> seeds(6 * 5, 0.0), q(6 * 5);
  EXPECT_THROW(ik::solveAllBatch(fx.solver, targets.data(), 5, out.data(), codes.data(), {seeds.data(), 2}),
               std::invalid_argument);
  EXPECT_THROW(ik::solveAllBatch(fx.solver, nullptr, 5, out.data(), codes.data()), std::invalid_argument);
  EXPECT_THROW(ik::solveAllBatch(fx.solver, targets.data(), 5, out.data(), codes.data(), {nullptr, 1}),
               std::invalid_argument);
  EXPECT_THROW(ik::solveNearestBatch(fx.solver, targets.data(), 5, {}, q.data(), codes.data()), std::invalid_argument);
  for (int c : codes) EXPECT_EQ(c, 42);
  // No targets: nothing to check, nothing written, and the progress callback told the end.
  std::size_t calls = 0;
  BatchOptions o;
  o.progress = [&](std::size_t done, std::size_t total) { calls += done == 0 && total == 0; };
  const ik::BatchSummary sum = ik::solveAllBatch(fx.solver, nullptr, 0, nullptr, nullptr, {}, o);
  EXPECT_EQ(sum.solved + sum.failed, 0u);
  EXPECT_EQ(calls, 1u);
}

TEST(BatchApiProgress, ReportsOnTheCallingThreadInOrderAndAnExceptionCancels) {
  Fixture fx("kr16ks.urdf");
  const Targets t = mixedTargets(fx.kc, fx.solver, 20000, test::testSeed() + 3);
  std::vector<IkSolutionSet> out(t.frames.size());
  std::vector<int> codes(t.frames.size());
  std::vector<std::size_t> seen;
  const std::thread::id caller = std::this_thread::get_id();
  bool other_thread = false;
  BatchOptions o;
  o.threads = 2;
  o.progress = [&](std::size_t done, std::size_t total) {
    EXPECT_EQ(total, t.frames.size());
    other_thread = other_thread || std::this_thread::get_id() != caller;
    seen.push_back(done);
  };
  ik::solveAllBatch(fx.solver, t.frames.data(), out.size(), out.data(), codes.data(), {}, o);
  EXPECT_FALSE(other_thread);
  ASSERT_FALSE(seen.empty());
  EXPECT_EQ(seen.back(), t.frames.size());
  for (std::size_t k = 1; k < seen.size(); ++k) EXPECT_LT(seen[k - 1], seen[k]);
  EXPECT_GE(seen.size(), 2u);  // at least one report before the end for 20,000 targets
  // A callback that throws stops the batch; the exception reaches the caller.
  o.progress = [](std::size_t done, std::size_t) {
    if (done > 0) throw std::runtime_error("cancelled");
  };
  EXPECT_THROW(ik::solveAllBatch(fx.solver, t.frames.data(), out.size(), out.data(), codes.data(), {}, o),
               std::runtime_error);
}

// What the solver's one-target calls give for a target: all branches, and the nearest solution to seed i with
// its Status and branch (branchOf the set seeded with it), Turn and limit check.
struct Reference {
  std::vector<double> q_all, q_near;  // 48 and 6 per target
  std::vector<std::uint8_t> flags;    // per branch: valid, in_limits, status, turn, singular
  std::vector<int> code_all, code_near;
  std::vector<std::int8_t> status, branch;
  std::vector<std::uint8_t> turn, inside;
};

Reference referenceOf(ChainIkSolverPos_Analytic& solver, const KinematicChain& kc, const Targets& t, double invalid_q) {
  const KDL::JntArray lo = kc.lowerLimits(), hi = kc.upperLimits();
  const std::size_t n = t.frames.size();
  Reference r;
  r.q_all.assign(48 * n, 0), r.q_near.assign(6 * n, 0), r.flags.assign(40 * n, 0);
  r.code_all.assign(n, 0), r.code_near.assign(n, 0), r.status.assign(n, -1), r.branch.assign(n, -1);
  r.turn.assign(n, 0), r.inside.assign(n, 0);
  IkSolutionSet set, seeded;
  KDL::JntArray seed(6), q(6);
  for (std::size_t i = 0; i < n; ++i) {
    r.code_all[i] = solver.CartToJntAll(t.frames[i], set);
    for (std::size_t b = 0; b < 8; ++b) {
      const ik::IkSolution& x = set.solutions[b];
      for (std::size_t j = 0; j < 6; ++j) r.q_all[48 * i + 6 * b + j] = x.valid ? x.q[j] : invalid_q;
      const std::uint8_t f[5] = {x.valid, x.in_limits, x.status, x.turn, static_cast<std::uint8_t>(x.singular)};
      for (std::size_t k = 0; k < 5; ++k) r.flags[40 * i + 5 * b + k] = f[k];
    }
    for (unsigned j = 0; j < 6; ++j) seed(j) = q(j) = t.seeds[6 * i + j];
    r.code_near[i] = solver.CartToJnt(seed, t.frames[i], q);
    for (unsigned j = 0; j < 6; ++j) r.q_near[6 * i + j] = q(j);
    if (r.code_near[i] < 0) continue;
    r.turn[i] = conventions::kukaTurn(q.data.data());
    bool in = true;
    for (unsigned j = 0; j < 6; ++j) in = in && !(q(j) < lo(j) || q(j) > hi(j));
    r.inside[i] = in;
    solver.CartToJntAll(t.frames[i], seeded, &q);
    r.branch[i] = static_cast<std::int8_t>(ik::branchOf(seeded, q.data.data()));
    r.status[i] =
        r.branch[i] < 0 ? -1 : static_cast<std::int8_t>(seeded.solutions[static_cast<std::size_t>(r.branch[i])].status);
  }
  return r;
}

// The fused SIMD kernel against the scalar solver on a million seeded targets (half on each KUKA arm, every
// edge kind of mixedTargets), at every level this CPU runs: every output of both plain-data calls bit for bit.
TEST(BatchFused, AMillionTargetsEqualTheScalarSolverBitForBit) {
  SCOPED_TRACE(test::seedTrace());
  const double invalid_q = std::numeric_limits<double>::quiet_NaN();
  for (const char* urdf : {"kr16ks.urdf", "kr6.urdf"}) {
    Fixture fx(urdf);
    const std::size_t n = static_cast<std::size_t>(test::testSamples(500000));
    const Targets t = mixedTargets(fx.kc, fx.solver, static_cast<int>(n), test::testSeed() + 6);
    const std::vector<double> rows = rowsOf(t.frames);
    const Reference ref = referenceOf(fx.solver, fx.kc, t, invalid_q);
    for (const SimdLevel level : {SimdLevel::scalar, SimdLevel::sse2, SimdLevel::avx2, SimdLevel::avx512}) {
      if (ik::effectiveSimdLevel(level) != level) continue;
      SCOPED_TRACE(std::string(urdf) + " at " + ik::simdLevelName(level));
      BatchOptions o;
      o.simd = level;
      o.threads = 2;
      std::vector<double> q_all(48 * n);
      std::vector<std::uint8_t> fl(5 * 8 * n);
      std::vector<int> codes(n);
      bool* valid = reinterpret_cast<bool*>(fl.data());
      const ik::BranchArrays a{q_all.data(),       valid,        valid + 8 * n, fl.data() + 16 * n, fl.data() + 24 * n,
                               fl.data() + 32 * n, codes.data(), invalid_q};
      ik::solveAllBatch(fx.solver, ik::FrameRows{rows.data(), 16}, n, a, {}, o);
      EXPECT_EQ(codes, ref.code_all);
      EXPECT_EQ(std::memcmp(q_all.data(), ref.q_all.data(), sizeof(double) * q_all.size()), 0);
      std::size_t flag_mismatches = 0;
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t b = 0; b < 8; ++b)
          for (std::size_t k = 0; k < 5; ++k)
            flag_mismatches += fl[k * 8 * n + 8 * i + b] != ref.flags[40 * i + 5 * b + k];
      EXPECT_EQ(flag_mismatches, 0u);
      std::vector<double> q_near(t.seeds);  // solved in place: the seeds are the output array
      std::vector<std::int8_t> status(n), branch(n);
      std::vector<std::uint8_t> turn(n);
      std::unique_ptr<bool[]> inside(new bool[n]);
      const ik::NearestArrays na{q_near.data(), codes.data(), status.data(), branch.data(), turn.data(), inside.get()};
      ik::solveNearestBatch(fx.solver, ik::FrameRows{rows.data(), 16}, n, {q_near.data(), n}, na, o);
      EXPECT_EQ(codes, ref.code_near);
      EXPECT_EQ(std::memcmp(q_near.data(), ref.q_near.data(), sizeof(double) * q_near.size()), 0);
      EXPECT_EQ(status, ref.status);
      EXPECT_EQ(branch, ref.branch);
      EXPECT_EQ(turn, ref.turn);
      std::size_t inside_mismatches = 0;
      for (std::size_t i = 0; i < n; ++i) inside_mismatches += inside[i] != (ref.inside[i] != 0);
      EXPECT_EQ(inside_mismatches, 0u);
    }
  }
}

// A solver of \p urdf with \p metric (an A4 speed of 1e308 rad/s where \p huge_speed: splitWrist's weighted mean
// overflows there), and \p n targets whose wrist is aligned (A4 free: A5 = 0 exactly, 1e-13, −3e-14, π or
// π − 1e-13), among them in the same blocks a few that are not, and a few out of reach. The KR 6's A5 range is
// widened to ±3.3 rad, so that its nearest solutions include A5 near π.
struct AlignedCase {
  KinematicChain kc;
  ik::IkSolverHandle h;
  std::vector<KDL::Frame> frames;
  AlignedCase(const char* urdf, ik::DistanceMetric metric, bool huge_speed, std::size_t n, std::mt19937_64& rng)
      : kc(RobotModel::fromFile(test::urdfPath(urdf)).chain("base_link", "tool0")), frames(n) {
    if (huge_speed) kc.joints[3].limits.velocity = 1e308;
    if (std::string(urdf) == "kr6.urdf") kc.joints[4].limits.lower = -3.3, kc.joints[4].limits.upper = 3.3;
    ik::SolverOptions options;
    options.metric = metric;
    h = ik::makeIkSolver("opw", kc, options);
    KDL::ChainFkSolverPos_recursive fk(kc.chain);
    for (std::size_t k = 0; k < n; ++k) {
      KDL::JntArray q = randomInLimits(kc, rng);
      const double a5[5] = {0.0, 1e-13, -3e-14, M_PI, M_PI - 1e-13};  // (near π: the split's line turns the other way)
      q(4) = k % 11 == 4 ? 0.5 : a5[k % 5];  // (and some wrists not aligned, in the same blocks)
      fk.JntToCart(q, frames[k]);
      if (k % 13 == 6) frames[k].p += KDL::Vector(5.0, 0.0, 0.0);  // (and some out of reach)
    }
  }
  std::string trace(SimdLevel level, ik::DistanceMetric metric, bool huge_speed, std::size_t seeds) const {
    return std::string(ik::simdLevelName(level)) + ", metric " + std::to_string(static_cast<int>(metric)) + ", " +
           std::to_string(seeds) + " seeds" + (huge_speed ? ", A4 at 1e308 rad/s" : "");
  }
};

// The cases of the aligned-wrist tests, each an AlignedCase of 4,000 targets drawn from \p rng handed to \p body
// with its solver: both arms, every distance metric, the time metric also with the huge A4 speed.
template <class Body>
void forAlignedCases(std::mt19937_64& rng, Body&& body) {
  const std::size_t n = static_cast<std::size_t>(test::testSamples(4000));
  for (const char* urdf : {"kr16ks.urdf", "kr6.urdf"})
    for (const ik::DistanceMetric metric :
         {ik::DistanceMetric::l2, ik::DistanceMetric::max_abs, ik::DistanceMetric::time})
      for (const bool huge_speed : {false, true})
        if (!huge_speed || metric == ik::DistanceMetric::time) {
          SCOPED_TRACE(urdf);
          AlignedCase c(urdf, metric, huge_speed, n, rng);
          ASSERT_TRUE(c.h) << c.h.error;
          body(c, *c.h.analytic(), metric, huge_speed);
        }
}

// Aligned wrists are split in the lanes for all solutions (splitWrist on vectors) with no seed, one seed, or one
// per target: every field of every set bit for bit CartToJntAll's, in every case of forAlignedCases, at every
// level; the free bit shows that the targets have aligned wrists.
TEST(BatchFused, AlignedWristsSplitInTheLanesEqualTheScalarSolverBitForBit) {
  SCOPED_TRACE(test::seedTrace());
  std::mt19937_64 rng(test::testSeed() + 7);
  forAlignedCases(
      rng, [&](const AlignedCase& c, ChainIkSolverPos_Analytic& solver, ik::DistanceMetric metric, bool huge_speed) {
        const std::size_t n = c.frames.size();
        std::vector<double> seeds(6 * n);  // the first is also the one seed; some beyond the distance scale 1
        for (std::size_t k = 0; k < n; ++k) {
          const KDL::JntArray s = randomInLimits(c.kc, rng);
          std::copy(s.data.data(), s.data.data() + 6, seeds.data() + 6 * k);
          if (k % 101 == 5) seeds[6 * k + 3] = 0x1p1000;
        }
        for (const std::size_t seed_count : {std::size_t{0}, std::size_t{1}, n}) {
          std::vector<IkSolutionSet> expected(n);
          std::vector<int> expected_codes(n);
          unsigned free_bits = 0;
          KDL::JntArray seed(6);
          for (std::size_t k = 0; k < n; ++k) {
            for (unsigned j = 0; j < 6; ++j) seed(j) = seeds[(seed_count == n ? 6 * k : 0) + j];
            expected_codes[k] = solver.CartToJntAll(c.frames[k], expected[k], seed_count ? &seed : nullptr);
            for (const ik::IkSolution& sol : expected[k].solutions) free_bits |= sol.free;
          }
          ASSERT_EQ(free_bits & ik::kWristSingular, unsigned{ik::kWristSingular}) << "no aligned wrist was split";
          for (const SimdLevel level : {SimdLevel::sse2, SimdLevel::avx2, SimdLevel::avx512}) {
            if (ik::effectiveSimdLevel(level) != level) continue;
            SCOPED_TRACE(c.trace(level, metric, huge_speed, seed_count));
            std::vector<IkSolutionSet> out(n);
            std::vector<int> codes(n);
            BatchOptions o;
            o.simd = level;
            ik::solveAllBatch(solver, c.frames.data(), n, out.data(), codes.data(), {seeds.data(), seed_count}, o);
            EXPECT_EQ(codes, expected_codes);
            std::size_t mismatches = 0;
            for (std::size_t k = 0; k < n; ++k)
              mismatches += std::memcmp(&out[k], &expected[k], sizeof(IkSolutionSet)) != 0;
            EXPECT_EQ(mismatches, 0u);
          }
        }
      });
}

// What CartToJnt gives each target of \p c from its seed (\p seed_count 1: the first for all), with the Turn,
// the limit flag and branchOf's branch and Status in CartToJntAll seeded with the answer, as NearestArrays holds.
struct NearestExpected {
  std::vector<double> q;
  std::vector<int> codes;
  std::vector<std::uint8_t> turn, inside;
  std::vector<std::int8_t> status, branch;
};
NearestExpected nearestExpected(ChainIkSolverPos_Analytic& solver, const AlignedCase& c,
                                const std::vector<double>& seeds, std::size_t seed_count) {
  const std::size_t n = c.frames.size();
  NearestExpected e{std::vector<double>(6 * n, -77.0), std::vector<int>(n),
                    std::vector<std::uint8_t>(n),      std::vector<std::uint8_t>(n),
                    std::vector<std::int8_t>(n, -1),   std::vector<std::int8_t>(n, -1)};
  KDL::JntArray seed(6), q(6);
  IkSolutionSet seeded;
  for (std::size_t k = 0; k < n; ++k) {
    const double* s = seeds.data() + (seed_count == 1 ? 0 : 6 * k);
    for (unsigned j = 0; j < 6; ++j) seed(j) = s[j];
    e.codes[k] = solver.CartToJnt(seed, c.frames[k], q);
    if (e.codes[k] < 0) continue;
    for (unsigned j = 0; j < 6; ++j) e.q[6 * k + j] = q(j);
    e.turn[k] = conventions::kukaTurn(q.data.data());
    bool in = true;
    for (unsigned j = 0; j < 6; ++j)
      in = in && !(q(j) < c.kc.joints[j].limits.lower || q(j) > c.kc.joints[j].limits.upper);
    e.inside[k] = in;
    solver.CartToJntAll(c.frames[k], seeded, &q);
    e.branch[k] = static_cast<std::int8_t>(ik::branchOf(seeded, q.data.data()));
    if (e.branch[k] >= 0)
      e.status[k] = static_cast<std::int8_t>(seeded.solutions[static_cast<std::size_t>(e.branch[k])].status);
  }
  return e;
}

// The nearest solution of aligned wrists is split in the lanes from each target's own seed (nearestSplit on
// vectors), and with Status and branch asked for, the block solved again seeded with its answers
// (classifyNearest): joint values, codes, Turn, the limit flag, Status and branch bit for bit the scalar
// solver's, for one seed per target (a third of them with A4 and A6 moved by ±2π, some beyond the limits, a few
// near the largest doubles) and one seed for all, in every case of forAlignedCases, at every level.
TEST(BatchFused, AlignedWristsNearestInTheLanesEqualTheScalarSolverBitForBit) {
  SCOPED_TRACE(test::seedTrace());
  std::mt19937_64 rng(test::testSeed() + 8);
  forAlignedCases(
      rng, [&](const AlignedCase& c, ChainIkSolverPos_Analytic& solver, ik::DistanceMetric metric, bool huge_speed) {
        const std::size_t n = c.frames.size();
        const std::vector<double> rows = rowsOf(c.frames);
        std::vector<double> seeds(6 * n);
        for (std::size_t k = 0; k < n; ++k) {
          const KDL::JntArray s = randomInLimits(c.kc, rng);
          const double turn = k % 3 == 0 ? 0.0 : (k % 3 == 1 ? 2 * M_PI : -2 * M_PI);
          for (unsigned j = 0; j < 6; ++j) seeds[6 * k + j] = s(j) + (j == 3 || j == 5 ? turn : 0.0);
          if (k % 101 == 5) seeds[6 * k + 5] = -0x1p1000;  // a scaled distance (2^498 and more): the scalar solver
        }
        for (const std::size_t seed_count : {n, std::size_t{1}}) {
          const NearestExpected e = nearestExpected(solver, c, seeds, seed_count);
          for (const SimdLevel level : {SimdLevel::sse2, SimdLevel::avx2, SimdLevel::avx512})
            for (const bool classify : {false, true}) {
              if (ik::effectiveSimdLevel(level) != level) continue;
              SCOPED_TRACE(c.trace(level, metric, huge_speed, seed_count) + (classify ? ", with Status" : ""));
              std::vector<double> out(6 * n, -77.0);  // (left as it is on an error code)
              std::vector<int> codes(n);
              std::vector<std::uint8_t> turn(n, 99);
              std::vector<std::int8_t> status(n, 99), branch(n, 99);
              std::unique_ptr<bool[]> inside(new bool[n]);
              std::fill(inside.get(), inside.get() + n, true);  // (an error code's is false)
              BatchOptions o;
              o.simd = level;
              const ik::NearestArrays a{
                  out.data(),  codes.data(), classify ? status.data() : nullptr, classify ? branch.data() : nullptr,
                  turn.data(), inside.get()};
              ik::solveNearestBatch(solver, ik::FrameRows{rows.data(), 16}, n, {seeds.data(), seed_count}, a, o);
              EXPECT_EQ(codes, e.codes);
              std::size_t mismatches = 0;
              for (std::size_t k = 0; k < n; ++k)  // (every target: an error code's outputs too)
                mismatches += std::memcmp(&out[6 * k], &e.q[6 * k], 6 * sizeof(double)) != 0 || turn[k] != e.turn[k] ||
                              inside[k] != (e.inside[k] != 0) ||
                              (classify && (status[k] != e.status[k] || branch[k] != e.branch[k]));
              EXPECT_EQ(mismatches, 0u);
            }
        }
      });
}

TEST(BatchApiLevels, NamesAndLowering) {
  EXPECT_STREQ(ik::simdLevelName(SimdLevel::scalar), "scalar");
  EXPECT_STREQ(ik::simdLevelName(SimdLevel::sse2), "sse2");
  EXPECT_STREQ(ik::simdLevelName(SimdLevel::avx2), "avx2");
  EXPECT_STREQ(ik::simdLevelName(SimdLevel::automatic), "automatic");
  EXPECT_EQ(ik::effectiveSimdLevel(SimdLevel::automatic), ik::detectedSimdLevel());
  EXPECT_EQ(ik::effectiveSimdLevel(SimdLevel::scalar), SimdLevel::scalar);
  EXPECT_NE(ik::detectedSimdLevel(), SimdLevel::automatic);
  // Never above what the CPU runs: asking for AVX2 gives at most the detected level's lanes.
  EXPECT_LE(static_cast<int>(ik::effectiveSimdLevel(SimdLevel::avx2)), static_cast<int>(SimdLevel::avx2));
}

}  // namespace
}  // namespace kuka_kdl
