// The batch kernel's run-time choice of instruction set, and the rare poses it leaves to opwSolve.
//
// The level: the best this CPU runs (AVX2 if this build has the 4-lane file and the CPU and OS support it,
// else SSE2 = the 2-lane kernel), lowered by the environment variable KUKA_KDL_SIMD=scalar|sse2|avx2 (read
// once), so that a CPU without AVX2 can be simulated for a whole test suite.
#include "opw_batch.hpp"
#include "opw_batch_lanes.hpp"

#include <kuka_kdl/core/constants.hpp>
#include <kuka_kdl/core/conversions.hpp>
#include <kuka_kdl/ik/chainiksolverpos_analytic.hpp>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <type_traits>

namespace kuka_kdl::ik {

namespace detail {
namespace {

// The layouts opw_batch_lanes.hpp writes and reads without including their headers.
static_assert(sizeof(Branch) == kLaneBranchBytes && std::is_standard_layout_v<Branch>, "Branch layout");
static_assert(offsetof(Branch, q) == kLaneQ && offsetof(Branch, valid) == kLaneValid &&
                  offsetof(Branch, overhead) == kLaneOverhead && offsetof(Branch, singular) == kLaneSingular &&
                  offsetof(Branch, free) == kLaneFree,
              "Branch layout");
static_assert(sizeof(Branches) == 8 * sizeof(Branch), "Branches layout");
static_assert(sizeof(bool) == 1 && sizeof(unsigned) == 4, "Branch field sizes");
static_assert(sizeof(KDL::Frame) == kLaneFrameDoubles * sizeof(double) && std::is_standard_layout_v<KDL::Frame>,
              "KDL::Frame layout");
static_assert(offsetof(KDL::Frame, p) == kLaneFrameP * sizeof(double) &&
                  offsetof(KDL::Frame, M) == kLaneFrameM * sizeof(double),
              "KDL::Frame layout");
static_assert(sizeof(IkSolution) == kLaneSolutionBytes && std::is_standard_layout_v<IkSolution> &&
                  offsetof(IkSolution, q) == kLaneSolQ && offsetof(IkSolution, valid) == kLaneSolValid &&
                  offsetof(IkSolution, in_limits) == kLaneSolInLimits &&
                  offsetof(IkSolution, branch) == kLaneSolBranch && offsetof(IkSolution, status) == kLaneSolStatus &&
                  offsetof(IkSolution, turn) == kLaneSolTurn && offsetof(IkSolution, singular) == kLaneSolSingular &&
                  offsetof(IkSolution, free) == kLaneSolFree,
              "IkSolution layout");
static_assert(sizeof(IkSolutionSet) == kLaneSetBytes && std::is_standard_layout_v<IkSolutionSet> &&
                  offsetof(IkSolutionSet, solutions) == 0 &&
                  offsetof(IkSolutionSet, valid_count) == kLaneSetValidCount &&
                  offsetof(IkSolutionSet, in_limits_count) == kLaneSetInLimitsCount,
              "IkSolutionSet layout");
static_assert(kLaneWrist == kWristSingular && kLaneShoulder == kShoulderSingular && kLaneElbow == kElbowSingular,
              "singularity bits");

// What this build and CPU run, ignoring the environment.
SimdLevel hardwareLevel() noexcept {
  return cpuHasAvx512() ? SimdLevel::avx512 : cpuHasAvx2() ? SimdLevel::avx2 : SimdLevel::sse2;
}

int rank(SimdLevel l) noexcept {
  return l == SimdLevel::avx512 ? 4 : l == SimdLevel::avx2 ? 3 : l == SimdLevel::sse2 ? 2 : 1;
}

// The cap: the hardware's level, lowered by KUKA_KDL_SIMD (an unknown value is ignored).
SimdLevel capLevel() noexcept {
  static const SimdLevel cap = [] {
    const SimdLevel hw = hardwareLevel();
    const char* env = std::getenv("KUKA_KDL_SIMD");
    if (!env) return hw;
    SimdLevel want = hw;
    if (std::strcmp(env, "scalar") == 0) want = SimdLevel::scalar;
    if (std::strcmp(env, "sse2") == 0) want = SimdLevel::sse2;
    if (std::strcmp(env, "avx2") == 0) want = SimdLevel::avx2;
    if (std::strcmp(env, "avx512") == 0) want = SimdLevel::avx512;
    return rank(want) < rank(hw) ? want : hw;
  }();
  return cap;
}

LaneModel laneModel(const KernelModel& m, const Tolerances& tol) noexcept {
  LaneModel l{};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      l.tool_r[3 * i + j] = m.tool_inv.linear()(i, j);
      l.base_r[3 * i + j] = m.base_inv.linear()(i, j);
    }
    l.tool_t[i] = m.tool_inv.translation()(i);
    l.base_t[i] = m.base_inv.translation()(i);
  }
  l.base_is_identity = m.base_is_identity;
  l.a1 = m.g.a1, l.a2 = m.g.a2, l.b = m.g.b, l.c1 = m.g.c1, l.c2 = m.g.c2, l.c3 = m.g.c3, l.c4 = m.g.c4;
  l.len3 = m.len3, l.psi = m.psi;
  l.atan_joints = true;
  for (int i = 0; i < 6; ++i) {
    l.sign[i] = m.sign[static_cast<std::size_t>(i)], l.offset[i] = m.offset[static_cast<std::size_t>(i)];
    l.atan_joints = l.atan_joints && l.offset[i] == 0.0 && (l.sign[i] == 1.0 || l.sign[i] == -1.0);
  }
  l.tol_singular = tol.singular, l.tol_reach = tol.reach;
  return l;
}

void solveOne(const KernelModel& m, const KDL::Frame& tip, const double* seed, Branches& out, int& count,
              const Tolerances& tol) noexcept {
  count = opwSolve(m, core::toEigen(tip), seed, out, tol);
}

}  // namespace

int simdLanes(SimdLevel level) noexcept {
  return level == SimdLevel::avx512 ? 8 : level == SimdLevel::avx2 ? 4 : level == SimdLevel::sse2 ? 2 : 1;
}

bool cpuHasAvx512() noexcept {
#if defined(KUKA_KDL_HAVE_AVX512_KERNEL) && (defined(__GNUC__) || defined(__clang__))
  static const bool has = [] {
    __builtin_cpu_init();  // (libgcc also checks that the OS saves the ZMM state)
    return cpuHasAvx2() && __builtin_cpu_supports("avx512f") != 0 && __builtin_cpu_supports("avx512dq") != 0;
  }();
  return has;
#else
  return false;
#endif
}

bool cpuHasAvx2() noexcept {
#if defined(KUKA_KDL_HAVE_AVX2_KERNEL) && (defined(__GNUC__) || defined(__clang__))
  static const bool has = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") != 0;  // (libgcc also checks that the OS saves the YMM state)
  }();
  return has;
#else
  return false;
#endif
}

void opwSolveBatch(SimdLevel level, const KernelModel& m, const KDL::Frame* tips, std::size_t n, const double* seeds,
                   std::size_t seed_stride, Branches* out, int* counts, const Tolerances& tol) noexcept {
  level = effectiveSimdLevel(level);
  const auto seed = [&](std::size_t i) { return seeds ? seeds + i * seed_stride : nullptr; };
  if (level == SimdLevel::scalar) {
    for (std::size_t i = 0; i < n; ++i) solveOne(m, tips[i], seed(i), out[i], counts[i], tol);
    return;
  }
  const LaneModel lanes = laneModel(m, tol);
  std::uint32_t rare[kLaneBlock];
  for (std::size_t b = 0; b < n; b += kLaneBlock) {
    const std::size_t k = n - b < kLaneBlock ? n - b : kLaneBlock;
    const double* frames = reinterpret_cast<const double*>(tips + b);
    unsigned char* o = reinterpret_cast<unsigned char*>(out + b);
#if defined(KUKA_KDL_HAVE_AVX2_KERNEL)
    const bool four = level == SimdLevel::avx2 || level == SimdLevel::avx512;  // (no 8-lane branch records)
    const std::size_t n_rare =
        four ? opwLanes4(lanes, frames, k, o, counts + b, rare) : opwLanes2(lanes, frames, k, o, counts + b, rare);
#else
    const std::size_t n_rare = opwLanes2(lanes, frames, k, o, counts + b, rare);
#endif
    for (std::size_t r = 0; r < n_rare; ++r) {
      const std::size_t i = b + rare[r];
      solveOne(m, tips[i], seed(i), out[i], counts[i], tol);
    }
  }
}

bool makeFusedPlan(const KernelModel& m, const Tolerances& tol, const BranchLimits& limits, SimdLevel level,
                   FusedPlan& plan) noexcept {
  plan.level = effectiveSimdLevel(level);
  if (plan.level == SimdLevel::scalar) return false;
  plan.model = laneModel(m, tol);
  LaneLimits& l = plan.limits;
  // distanceScale is 1 when every seed value and every finite limit is below 2^498 (its exponent rule).
  const double bound = 0x1p498;
  l.seed_bound = bound;
  l.wide_angles = false;
  for (int i = 0; i < 6; ++i) {
    l.q_min[i] = limits.q_min[i], l.q_max[i] = limits.q_max[i], l.wraps[i] = limits.wraps[i];
    l.lo_t[i] = limits.q_min[i] - 1e-12, l.hi_t[i] = limits.q_max[i] + 1e-12;  // (kLimitTol)
    l.k_lo[i] = std::isfinite(limits.q_min[i]) ? l.lo_t[i] : -std::numeric_limits<double>::infinity();
    l.k_hi[i] = std::isfinite(limits.q_max[i]) ? l.hi_t[i] : std::numeric_limits<double>::infinity();
    // (wrapAngle's values may pass ±π by a few ulps: the margin keeps them inside, as the clamp would)
    l.covers[i] = limits.q_min[i] <= -core::kPi - 1e-9 && limits.q_max[i] >= core::kPi + 1e-9;
    l.v_max[i] = limits.v_max[i];
    for (const double x : {limits.q_min[i], limits.q_max[i]}) {
      if (std::isfinite(x) && !(std::abs(x) < bound)) l.seed_bound = 0;
      if (!(std::abs(x) < 0x1p19)) l.wide_angles = true;  // (also NaN and the infinities)
    }
  }
  l.q3_stretched = limits.q3_stretched;
  l.metric = limits.metric;
  l.tol_target = tol.target;
  l.code_ok = KDL::SolverI::E_NOERROR;
  l.code_singular = ChainIkSolverPos_Analytic::W_SINGULAR;
  l.code_out_of_reach = ChainIkSolverPos_Analytic::E_OUT_OF_REACH;
  l.code_no_solution_in_limits = ChainIkSolverPos_Analytic::E_NO_SOLUTION_IN_LIMITS;
  l.free_split = false;  // (planFreeWrist)
  return true;
}

void planFreeWrist(FusedPlan& plan, const double* seed, bool lane_seeds, double wrist_sigma) noexcept {
  LaneLimits& l = plan.limits;
  const LaneModel& m = plan.model;
  static constexpr double kNoSeed[6] = {0, 0, 0, 0, 0, 0};
  if (lane_seeds) seed = nullptr;
  const double* ref = seed ? seed : kNoSeed;  // (chooseFreeJoints' reference)
  bool ok = l.seed_bound > 0;                 // distanceScale(ref) is 1
  for (int j = 0; j < 6; ++j) ok = ok && std::abs(ref[j]) < l.seed_bound;
  for (const int j : {3, 5})  // the lanes' ceil and floor of the lines' range are exact below 2^51
    ok = ok && std::abs(l.q_min[j]) < 1e6 && std::abs(l.q_max[j]) < 1e6;
  // The time metric's weighted mean of A4 and A6 stays finite (|s|·v < 2^998 + 2^999), so splitWrist never
  // takes its overflow fallback, which the lanes do not have.
  if (l.metric == 2) ok = ok && l.v_max[3] < 0x1p500 && l.v_max[5] < 0x1p500;
  const double seed4 = seed ? m.sign[3] * seed[3] + m.offset[3] : m.offset[3];  // (canonicalTarget)
  l.free_split = ok;
  l.free_c4 = std::cos(seed4), l.free_s4 = std::sin(seed4);
  l.wrist_sigma = wrist_sigma;
  l.a5_sign = m.sign[4], l.a5_offset = m.offset[4];
}

std::size_t opwFusedBatch(const FusedPlan& plan, const LaneInput& in, const LaneOutput& out, std::size_t begin,
                          std::size_t end, std::uint32_t* rare) noexcept {
#if defined(KUKA_KDL_HAVE_AVX512_KERNEL)
  if (plan.level == SimdLevel::avx512) return opwFused8(plan.model, plan.limits, in, out, begin, end, rare);
#endif
#if defined(KUKA_KDL_HAVE_AVX2_KERNEL)
  if (plan.level == SimdLevel::avx2) return opwFused4(plan.model, plan.limits, in, out, begin, end, rare);
#endif
  return opwFused2(plan.model, plan.limits, in, out, begin, end, rare);
}

}  // namespace detail

SimdLevel detectedSimdLevel() noexcept {
  return detail::capLevel();
}

SimdLevel effectiveSimdLevel(SimdLevel level) noexcept {
  const SimdLevel cap = detail::capLevel();
  if (level == SimdLevel::automatic) return cap;
  return detail::rank(level) < detail::rank(cap) ? level : cap;
}

const char* simdLevelName(SimdLevel level) noexcept {
  switch (level) {
    case SimdLevel::automatic:
      return "automatic";
    case SimdLevel::scalar:
      return "scalar";
    case SimdLevel::sse2:
      return "sse2";
    case SimdLevel::avx2:
      return "avx2";
    case SimdLevel::avx512:
      return "avx512";
  }
  return "scalar";
}

}  // namespace kuka_kdl::ik
