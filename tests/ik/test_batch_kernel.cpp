// The SIMD batch kernel (src/ik/simd/opw_batch_*.cpp) against the one-pose kernel opwSolve: every branch,
// flag and singularity bit equal, the joint values bit-identical on x86-64 (the same operations in the
// same order; at most 1e-12 rad elsewhere), on more than a million seeded targets of five arms (KR 16 KS,
// KR 6, a Stäubli TX2-60 with b != 0, a FANUC M-10iA with negative signs and offsets, and a synthetic arm
// with a tilted base whose folded elbow puts the wrist centre on the A2 axis), including exact and near
// singularities, unreachable and non-finite targets, the rare poses at every lane position, at every
// SIMD level this CPU runs.
#include <kuka_kdl/core/conversions.hpp>
#include <kuka_kdl/ik/batch.hpp>
#include <kuka_kdl/ik/factory.hpp>
#include <kuka_kdl/model/robot_model.hpp>

#include "src/ik/simd/opw_batch.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>
#include <kdl/chainfksolverpos_recursive.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace kuka_kdl {
namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr int kSanitized = 1;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
constexpr int kSanitized = 1;
#else
constexpr int kSanitized = 0;
#endif
#else
constexpr int kSanitized = 0;
#endif

using ik::SimdLevel;

// The levels this CPU runs (the environment's KUKA_KDL_SIMD lowers them).
std::vector<SimdLevel> levels() {
  std::vector<SimdLevel> l{SimdLevel::scalar};
  for (SimdLevel s : {SimdLevel::sse2, SimdLevel::avx2})  // (the branch kernel has no 8-lane form)
    if (ik::effectiveSimdLevel(s) == s) l.push_back(s);
  return l;
}

struct Arm {
  std::string name;
  ik::OpwModel model;
};

ik::OpwModel extracted(const std::string& path) {
  const KinematicChain kc = RobotModel::fromFile(path).chain("base_link", "tool0");
  const ik::OpwExtraction e = ik::extractOpwModel(kc.chain);
  EXPECT_TRUE(e.ok) << path << ": " << e.property << " " << e.message;
  return e.model;
}

// A KR 16-like arm with c2 = √(c3² + a2²) (the folded elbow reaches the A2 axis), a tilted and moved
// base and a general tool, and signs and offsets of every kind.
ik::OpwModel synthetic() {
  ik::OpwModel m;
  m.g = {0.26, 0.0, 0.0, 0.675, 0.67, 0.67, 0.158};
  m.sign = {1, -1, -1, 1, -1, 1};
  m.offset = {0.3, -M_PI / 2, M_PI, 0.0, -0.2, M_PI};
  m.base = Eigen::Translation3d(0.1, -0.2, 0.05) * Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized());
  m.tool = Eigen::Translation3d(0.01, 0.02, 0.15) * Eigen::AngleAxisd(-1.1, Eigen::Vector3d(0.2, 1, -0.4).normalized());
  return m;
}

const std::vector<Arm>& arms() {
  static const std::vector<Arm> a = {
      {"kr16ks", extracted(test::urdfPath("kr16ks.urdf"))},
      {"kr6", extracted(test::urdfPath("kr6.urdf"))},
      {"staubli_tx2_60", extracted(test::dataPath("third_party/staubli_tx2_60.urdf"))},
      {"fanuc_m10ia", extracted(test::dataPath("third_party/fanuc_m10ia.urdf"))},
      {"synthetic", synthetic()},
  };
  return a;
}

KDL::Frame toFrame(const Eigen::Isometry3d& t) {
  return KDL::Frame(core::toKdl(Eigen::Matrix3d(t.linear())), core::toKdl(Eigen::Vector3d(t.translation())));
}

// The chain joint value with canonical angle \p theta.
double jointFor(const ik::OpwModel& m, int i, double theta) {
  return (theta - m.offset[static_cast<std::size_t>(i)]) / m.sign[static_cast<std::size_t>(i)];
}

Eigen::Matrix3d randomRotation(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0, 1);
  return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
}

// A tip frame whose canonical flange is (R, wrist centre w) (inverting what canonicalTarget does).
KDL::Frame fromCanonical(const ik::OpwModel& m, const Eigen::Matrix3d& r, const Eigen::Vector3d& w) {
  Eigen::Isometry3d f = Eigen::Isometry3d::Identity();
  f.linear() = r;
  f.translation() = w + m.g.c4 * r.col(0);
  return toFrame(m.base * f * m.tool);
}

// The targets of one arm: category c = index mod 16 (see the cases; 11 and 13–15 are regular).
class Targets {
 public:
  Targets(const ik::OpwModel& m, std::uint64_t seed) : m_(m), rng_(seed) {}

  KDL::Frame next(int c) {
    std::uniform_real_distribution<double> ang(-M_PI, M_PI), u(0, 1);
    double th[6];
    for (double& t : th) t = ang(rng_);
    const double near = std::pow(10.0, -5 - 8 * u(rng_)) * (u(rng_) < 0.5 ? -1 : 1);  // 1e-13 .. 1e-5
    const double psi = std::atan2(m_.g.a2, m_.g.c3);
    const double reach = m_.g.c2 + std::hypot(m_.g.c3, m_.g.a2) + std::abs(m_.g.a1);
    switch (c) {
      case 0:
        th[4] = 0;
        break;  // wrist exactly aligned (θ5 = 0)
      case 1:
        th[4] = near;
        break;  // nearly aligned
      case 2:
        th[4] = M_PI;
        break;  // aligned the other way
      case 3:
        th[2] = -psi;
        break;  // stretched elbow
      case 4:
        th[2] = M_PI - psi;
        break;  // folded elbow (the synthetic arm: at the A2 axis)
      case 5:
        th[2] = -psi + near;
        break;  // nearly stretched
      case 6:
        th[2] = M_PI - psi + near;
        break;   // nearly folded
      case 7: {  // wrist centre on the A1 axis (or at |b| from it)
        const double z = m_.g.c1 + (u(rng_) - 0.5) * reach;
        const double rad = std::abs(m_.g.b) + (u(rng_) < 0.5 ? 0.0 : near * reach);
        const double a = ang(rng_);
        return fromCanonical(m_, randomRotation(rng_), {rad * std::cos(a), rad * std::sin(a), z});
      }
      case 8: {  // near the A1 axis, and inside the cylinder of radius |b|
        const double z = m_.g.c1 + (u(rng_) - 0.5) * reach;
        const double rad = u(rng_) < 0.5 ? std::abs(near) * reach : std::abs(m_.g.b) * u(rng_);
        const double a = ang(rng_);
        return fromCanonical(m_, randomRotation(rng_), {rad * std::cos(a), rad * std::sin(a), z});
      }
      case 9: {  // out of reach, or at its border
        const double s = u(rng_) < 0.5 ? 1 + std::abs(near) : 1.2 + 2 * u(rng_);
        Eigen::Vector3d w(ang(rng_), ang(rng_), ang(rng_));
        w = w.normalized() * reach * s + Eigen::Vector3d(0, 0, m_.g.c1);
        return fromCanonical(m_, randomRotation(rng_), w);
      }
      case 10:  // several at once: aligned wrist and stretched elbow
        th[4] = 0, th[2] = -psi;
        break;
      case 12: {  // not a rotation (the kernel takes any matrix: the solver checks targets before)
        KDL::Frame f;
        for (double& x : f.M.data) x = 2 * u(rng_) - 1;
        for (double& x : f.p.data) x = (2 * u(rng_) - 1) * reach;
        return f;
      }
      default:
        break;  // regular
    }
    double q[6];
    for (int i = 0; i < 6; ++i) q[i] = jointFor(m_, i, th[i]);
    return toFrame(ik::opwForward(m_, q));
  }

  void seed(double* s) {
    std::uniform_real_distribution<double> ang(-4, 4);
    for (int i = 0; i < 6; ++i) s[i] = ang(rng_);
  }

 private:
  ik::OpwModel m_;
  std::mt19937_64 rng_;
};

std::uint64_t bits(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

// Compares the batch's result with opwSolve's; \return the number of joint values not bit-identical.
int compare(const ik::Branches& ref, int ref_count, const ik::Branches& got, int got_count, const std::string& where) {
  EXPECT_EQ(got_count, ref_count) << where;
  int differ = 0;
  for (std::size_t b = 0; b < 8; ++b) {
    const ik::Branch &r = ref[b], &g = got[b];
    EXPECT_EQ(g.valid, r.valid) << where << " branch " << b;
    EXPECT_EQ(g.overhead, r.overhead) << where << " branch " << b;
    EXPECT_EQ(g.singular, r.singular) << where << " branch " << b;
    EXPECT_EQ(g.free, r.free) << where << " branch " << b;
    for (std::size_t i = 0; i < 6; ++i) {
      EXPECT_FALSE(std::isnan(g.q[i])) << where;
      EXPECT_NEAR(g.q[i], r.q[i], 1e-12) << where << " branch " << b << " joint " << i;
      differ += bits(g.q[i]) != bits(r.q[i]);
    }
  }
  return differ;
}

bool bitIdenticalExpected() {
#if defined(__x86_64__)
  return true;  // the operation order of Eigen's products (SSE2) is the one the lanes follow
#else
  return false;
#endif
}

TEST(BatchKernel, LevelsAndLanes) {
  EXPECT_EQ(ik::detail::simdLanes(SimdLevel::scalar), 1);
  EXPECT_EQ(ik::detail::simdLanes(SimdLevel::sse2), 2);
  EXPECT_EQ(ik::detail::simdLanes(SimdLevel::avx2), 4);
  EXPECT_EQ(ik::detail::simdLanes(SimdLevel::avx512), 8);
  const SimdLevel d = ik::detectedSimdLevel();
  EXPECT_NE(d, SimdLevel::automatic);
  EXPECT_EQ(ik::effectiveSimdLevel(SimdLevel::automatic), d);
  EXPECT_EQ(ik::effectiveSimdLevel(SimdLevel::scalar), SimdLevel::scalar);
  if (!ik::detail::cpuHasAvx2()) {
    EXPECT_NE(ik::effectiveSimdLevel(SimdLevel::avx2), SimdLevel::avx2);
  }
  if (!ik::detail::cpuHasAvx512()) {
    EXPECT_NE(ik::effectiveSimdLevel(SimdLevel::avx512), SimdLevel::avx512);
  }
  if (ik::detail::cpuHasAvx512()) {
    EXPECT_TRUE(ik::detail::cpuHasAvx2());
  }
  // Every level is lowered to the detected one at most, and the detected one runs.
  for (SimdLevel s : {SimdLevel::scalar, SimdLevel::sse2, SimdLevel::avx2, SimdLevel::avx512})
    EXPECT_LE(ik::detail::simdLanes(ik::effectiveSimdLevel(s)), ik::detail::simdLanes(d));
  const char* env = std::getenv("KUKA_KDL_SIMD");
  if (env && std::string(env) == "scalar") {
    EXPECT_EQ(d, SimdLevel::scalar);
  }
  if (env && std::string(env) == "sse2") {
    EXPECT_EQ(d, SimdLevel::sse2);
  }
  if (env && std::string(env) == "avx2") {
    EXPECT_EQ(d, ik::detail::cpuHasAvx2() ? SimdLevel::avx2 : SimdLevel::sse2);
  }
  if (!env) {
    EXPECT_EQ(d, ik::detail::cpuHasAvx512() ? SimdLevel::avx512
                 : ik::detail::cpuHasAvx2() ? SimdLevel::avx2
                                            : SimdLevel::sse2);
  }
  EXPECT_STREQ(ik::simdLevelName(SimdLevel::avx2), "avx2");
  EXPECT_STREQ(ik::simdLevelName(SimdLevel::avx512), "avx512");
}

// More than a million targets against opwSolve, at every level.
TEST(BatchKernel, MillionTargetsEqualTheScalarKernel) {
  SCOPED_TRACE(test::seedTrace());
  const int per_arm = test::testSamples(kSanitized ? 20000 : 210000);
  const std::vector<SimdLevel> lv = levels();
  long total = 0, differ = 0, rare = 0;
  constexpr std::size_t kBatch = 1000;  // several blocks of the kernel, and a tail
  std::vector<KDL::Frame> tips(kBatch);
  std::vector<double> seeds(6 * kBatch);
  std::vector<ik::Branches> ref(kBatch), got(kBatch);
  std::vector<int> ref_n(kBatch), got_n(kBatch);
  for (std::size_t a = 0; a < arms().size(); ++a) {
    const Arm& arm = arms()[a];
    const ik::KernelModel km(arm.model);
    Targets gen(arm.model, test::testSeed() + 1000 * a);
    for (int done = 0; done < per_arm; done += static_cast<int>(kBatch)) {
      const std::size_t n = std::min<std::size_t>(kBatch, static_cast<std::size_t>(per_arm - done));
      for (std::size_t i = 0; i < n; ++i) {
        tips[i] = gen.next(static_cast<int>((i * 7 + static_cast<std::size_t>(done)) % 16));
        gen.seed(&seeds[6 * i]);
        ref_n[i] = ik::opwSolve(km, core::toEigen(tips[i]), &seeds[6 * i], ref[i]);
        rare += ref[i][0].free || ref[i][2].free || ref[i][4].free || ref[i][6].free;
      }
      for (SimdLevel level : lv) {
        ik::detail::opwSolveBatch(level, km, tips.data(), n, seeds.data(), 6, got.data(), got_n.data(), {});
        for (std::size_t i = 0; i < n; ++i) {
          const int d = compare(ref[i], ref_n[i], got[i], got_n[i],
                                arm.name + " " + ik::simdLevelName(level) + " target " + std::to_string(done + i));
          differ += d;
          if (d && bitIdenticalExpected())
            ADD_FAILURE() << "not bit-identical: " << arm.name << " " << ik::simdLevelName(level) << " target "
                          << done + i;
          if (::testing::Test::HasFailure()) return;
        }
      }
      total += static_cast<long>(n);
    }
  }
  if (!kSanitized && test::testSamples(-1) < 0) {
    EXPECT_GE(total, 1000000);
  }
  EXPECT_GT(rare, total / 20);  // the free-joint cases are well represented
  if (bitIdenticalExpected()) {
    EXPECT_EQ(differ, 0);
  }
  std::printf("[          ] %ld targets x %zu levels, %ld with a free joint, %ld values not bit-identical\n", total,
              lv.size(), rare, differ);
}

// A rare pose (free A1, aligned wrist, A2 axis, NaN, inside the cylinder) at every lane position of
// batches of 1 … 11 targets, the others regular: each pose as opwSolve gives it.
TEST(BatchKernel, RarePosesAtEveryLanePosition) {
  const Arm& arm = arms()[4];  // the synthetic arm has every rare case
  const ik::KernelModel km(arm.model);
  Targets gen(arm.model, test::testSeed());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int kind = 0; kind < 6; ++kind) {
    for (std::size_t n = 1; n <= 11; ++n) {
      for (std::size_t pos = 0; pos < n; ++pos) {
        std::vector<KDL::Frame> tips(n);
        std::vector<double> seeds(6 * n);
        for (std::size_t i = 0; i < n; ++i) {
          tips[i] = gen.next(11);  // regular
          gen.seed(&seeds[6 * i]);
        }
        switch (kind) {
          case 0:
            tips[pos] = gen.next(7);
            break;  // A1 axis
          case 1:
            tips[pos] = gen.next(0);
            break;  // aligned wrist
          case 2:
            tips[pos] = gen.next(4);
            break;  // folded to the A2 axis
          case 3:
            tips[pos].p.data[1] = nan;
            break;
          case 4:
            tips[pos].M.data[4] = std::numeric_limits<double>::infinity();
            break;
          default:
            tips[pos].p.data[0] = 1e300;
            break;  // overflows to infinity in the products
        }
        std::vector<ik::Branches> got(n);
        std::vector<int> got_n(n);
        for (SimdLevel level : levels()) {
          ik::detail::opwSolveBatch(level, km, tips.data(), n, seeds.data(), 6, got.data(), got_n.data(), {});
          for (std::size_t i = 0; i < n; ++i) {
            ik::Branches ref;
            const int ref_n = ik::opwSolve(km, core::toEigen(tips[i]), &seeds[6 * i], ref);
            compare(ref, ref_n, got[i], got_n[i],
                    std::string(ik::simdLevelName(level)) + " kind " + std::to_string(kind) + " n " +
                        std::to_string(n) + " pos " + std::to_string(pos) + " i " + std::to_string(i));
          }
          if (::testing::Test::HasFailure()) return;
        }
      }
    }
  }
}

// One seed for all (stride 0), none (nullptr), and non-default tolerances.
TEST(BatchKernel, SeedStridesAndTolerances) {
  const Arm& arm = arms()[0];
  const ik::KernelModel km(arm.model);
  Targets gen(arm.model, test::testSeed() + 1);
  constexpr std::size_t n = 203;
  std::vector<KDL::Frame> tips(n);
  for (std::size_t i = 0; i < n; ++i) tips[i] = gen.next(static_cast<int>(i % 16));
  double seed[6];
  gen.seed(seed);
  ik::Tolerances tol;
  tol.singular = 1e-3;
  tol.reach = 1e-6;
  std::vector<ik::Branches> got(n);
  std::vector<int> got_n(n);
  for (SimdLevel level : levels()) {
    for (int mode = 0; mode < 2; ++mode) {
      const double* s = mode == 0 ? seed : nullptr;
      ik::detail::opwSolveBatch(level, km, tips.data(), n, s, 0, got.data(), got_n.data(), tol);
      for (std::size_t i = 0; i < n; ++i) {
        ik::Branches ref;
        const int ref_n = ik::opwSolve(km, core::toEigen(tips[i]), s, ref, tol);
        compare(ref, ref_n, got[i], got_n[i], std::string(ik::simdLevelName(level)) + " mode " + std::to_string(mode));
      }
    }
  }
}

// The public batch API at every level gives what CartToJntAll gives (the kernel inside the solver's
// steps), singular and unreachable targets included.
TEST(BatchKernel, SolveAllBatchEqualsCartToJntAllAtEveryLevel) {
  const KinematicChain kc = RobotModel::fromFile(test::urdfPath("kr16ks.urdf")).chain("base_link", "tool0");
  IkSolverHandle h = makeIkSolver("opw", kc);
  ASSERT_TRUE(h) << h.error;
  ChainIkSolverPos_Analytic& s = *h.analytic();
  Targets gen(extracted(test::urdfPath("kr16ks.urdf")), test::testSeed() + 2);
  const std::size_t n = kSanitized ? 300 : 2000;  // (a free A1 costs the solver a search: ~1/16 of them)
  std::vector<KDL::Frame> tips(n);
  std::vector<double> seeds(6 * n);
  std::vector<ik::IkSolutionSet> ref(n);
  std::vector<int> ref_codes(n);
  for (std::size_t i = 0; i < n; ++i) {
    tips[i] = gen.next(static_cast<int>(i % 16));
    gen.seed(&seeds[6 * i]);
    KDL::JntArray seed(6);
    for (unsigned j = 0; j < 6; ++j) seed(j) = seeds[6 * i + j];
    ref_codes[i] = s.CartToJntAll(tips[i], ref[i], &seed);
  }
  std::vector<ik::IkSolutionSet> out(n);
  std::vector<int> codes(n);
  for (SimdLevel level : levels()) {
    ik::BatchOptions o;
    o.simd = level;
    const ik::BatchSummary sum = ik::solveAllBatch(s, tips.data(), n, out.data(), codes.data(), {seeds.data(), n}, o);
    EXPECT_EQ(sum.simd, level);
    for (std::size_t i = 0; i < n; ++i) {
      ASSERT_EQ(codes[i], ref_codes[i]) << simdLevelName(level) << " target " << i;
      ASSERT_EQ(out[i].valid_count, ref[i].valid_count);
      ASSERT_EQ(out[i].in_limits_count, ref[i].in_limits_count);
      for (std::size_t b = 0; b < 8; ++b) {
        const ik::IkSolution &g = out[i].solutions[b], &r = ref[i].solutions[b];
        ASSERT_EQ(g.valid, r.valid);
        ASSERT_EQ(g.in_limits, r.in_limits);
        ASSERT_EQ(g.status, r.status);
        ASSERT_EQ(g.turn, r.turn);
        ASSERT_EQ(g.singular, r.singular);
        ASSERT_EQ(g.free, r.free);
        for (std::size_t j = 0; j < 6; ++j) ASSERT_NEAR(g.q[j], r.q[j], 1e-12) << "target " << i;
      }
    }
  }
}

// Where the fused lanes solve an aligned wrist (A5 = 0: A4 free) themselves: the list of targets they leave to
// the scalar solver (opwFusedBatch's return) is empty once planFreeWrist allows the split, for the nearest
// solution (also with Status and branch) and for all solutions with one seed per target, at every fused level; without
// it every target is listed. (The AlignedWrists* tests of test_batch.cpp check the answers bit for bit; this checks who
// gives them.)
TEST(BatchFusedRouting, AlignedWristsAreSolvedInTheLanes) {
  SCOPED_TRACE(test::seedTrace());
  const RobotModel model = RobotModel::fromFile(test::urdfPath("kr16ks.urdf"));
  const KinematicChain kc = model.chain("base_link", "tool0");
  const ik::IkSolverHandle h = ik::makeIkSolver("opw", kc);
  ASSERT_TRUE(h) << h.error;
  const ik::KernelModel km(h.analytic()->model());
  const std::size_t n = 1000;
  std::mt19937_64 rng(test::testSeed() + 11);
  KDL::ChainFkSolverPos_recursive fk(kc.chain);
  std::vector<KDL::Frame> frames(n);
  std::vector<double> seeds(6 * n);
  double q_min[6], q_max[6], v_max[6];
  const bool wraps[6] = {false, false, false, false, false, false};
  for (unsigned j = 0; j < 6; ++j)
    q_min[j] = kc.joints[j].limits.lower, q_max[j] = kc.joints[j].limits.upper, v_max[j] = 1.0;
  for (std::size_t k = 0; k < n; ++k) {
    KDL::JntArray q(6);
    for (unsigned j = 0; j < 6; ++j) {
      std::uniform_real_distribution<double> d(0.9 * q_min[j], 0.9 * q_max[j]);
      q(j) = d(rng), seeds[6 * k + j] = d(rng);
    }
    q(4) = 0.0;
    fk.JntToCart(q, frames[k]);
  }
  const ik::detail::BranchLimits limits{q_min, q_max, wraps, 2.0, v_max, 0};
  std::vector<double> q_out(48 * n);
  std::vector<int> codes(n);
  std::vector<ik::IkSolutionSet> sets(n);
  std::vector<std::uint32_t> rare(n);
  std::vector<std::int8_t> status(n), branch(n);
  int fused_levels = 0;
  for (const SimdLevel level : {SimdLevel::sse2, SimdLevel::avx2, SimdLevel::avx512}) {
    if (ik::effectiveSimdLevel(level) != level) continue;
    ++fused_levels;
    for (const int kind : {0, 1, 2}) {  // nearest, nearest with Status and branch, all solutions
      const auto mode = kind < 2 ? ik::detail::LaneOutput::nearest : ik::detail::LaneOutput::all_sets;
      SCOPED_TRACE(std::string(ik::simdLevelName(level)) + ", case " + std::to_string(kind));
      ik::detail::FusedPlan plan;
      ASSERT_TRUE(ik::detail::makeFusedPlan(km, ik::Tolerances{}, limits, level, plan));
      const ik::detail::LaneInput in{reinterpret_cast<const double*>(frames.data()),
                                     sizeof(KDL::Frame) / sizeof(double), false, seeds.data(), 6};
      ik::detail::LaneOutput out{};
      out.mode = mode, out.codes = codes.data(), out.q = q_out.data();
      out.sets = reinterpret_cast<unsigned char*>(sets.data());
      if (kind == 1) out.near_status = status.data(), out.near_branch = branch.data();
      EXPECT_EQ(ik::detail::opwFusedBatch(plan, in, out, 0, n, rare.data()), n) << "without planFreeWrist";
      ik::detail::planFreeWrist(plan, nullptr, true, 1.0);
      EXPECT_EQ(ik::detail::opwFusedBatch(plan, in, out, 0, n, rare.data()), 0u);
    }
  }
  EXPECT_GT(fused_levels, 0);
}

}  // namespace
}  // namespace kuka_kdl
