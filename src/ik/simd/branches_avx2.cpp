// describeBranchesAvx2 and nearestBranchAvx2 (branches_avx2.hpp): the eight branches of a target as two
// registers of four lanes per joint. Built with -mavx2 -mno-fma (CMakeLists.txt) and called only on CPUs with AVX2.
// Nothing here may be an inline function that other files also use (the linker could pick this copy for them: SIGILL on
// a CPU without AVX2): no library, Eigen or KDL header (the records are read and written as bytes, in the layouts of
// branches_avx2.hpp), intrinsics and builtins only, and everything but the entry points in an anonymous namespace
// (tools/scripts/check_avx2_object.sh checks the object).
#include "branches_avx2.hpp"

#if defined(KUKA_KDL_HAVE_AVX2_KERNEL)
#include <immintrin.h>

#include <cstdint>

namespace kuka_kdl::ik::detail {
namespace {

constexpr double kLimitTol = 1e-12;            // as chainiksolverpos_analytic.cpp
constexpr double kTwoPi = 6.283185307179586;   // core::kTwoPi
constexpr double kRound = 6755399441055744.0;  // 1.5·2⁵²: (x + kRound) − kRound rounds x

// std::max(a, b) = a < b ? b : a and std::min(a, b) = b < a ? b : a, lane by lane.
inline __m256d maxStd(__m256d a, __m256d b) noexcept {
  return _mm256_blendv_pd(a, b, _mm256_cmp_pd(a, b, _CMP_LT_OQ));
}
inline __m256d minStd(__m256d a, __m256d b) noexcept {
  return _mm256_blendv_pd(a, b, _mm256_cmp_pd(b, a, _CMP_LT_OQ));
}
inline __m256d roundNearest(__m256d x) noexcept {
  const __m256d k = _mm256_set1_pd(kRound);
  return _mm256_sub_pd(_mm256_add_pd(x, k), k);
}

// Rows (one branch each) to columns (one joint each) and back: a 4×4 transpose is its own inverse.
inline void transpose4(__m256d& a, __m256d& b, __m256d& c, __m256d& d) noexcept {
  const __m256d t0 = _mm256_unpacklo_pd(a, b), t1 = _mm256_unpackhi_pd(a, b);
  const __m256d t2 = _mm256_unpacklo_pd(c, d), t3 = _mm256_unpackhi_pd(c, d);
  a = _mm256_permute2f128_pd(t0, t2, 0x20);
  b = _mm256_permute2f128_pd(t1, t3, 0x20);
  c = _mm256_permute2f128_pd(t0, t2, 0x31);
  d = _mm256_permute2f128_pd(t1, t3, 0x31);
}

// nearestVariant's search from the turn counts \p k (per lane): k moved into the limits' range of turns
// (ceilFast, floorFast), the variant v + 2πk clamped onto the limits; \p w_ok = it is inside (up to kLimitTol).
inline __m256d variantInLimits(__m256d v, __m256d k, double q_min, double q_max, __m256d& w_ok) noexcept {
  const __m256d lo = _mm256_set1_pd(q_min), hi = _mm256_set1_pd(q_max);
  const __m256d lo_t = _mm256_set1_pd(q_min - kLimitTol), hi_t = _mm256_set1_pd(q_max + kLimitTol);
  const __m256d inv = _mm256_set1_pd(1.0 / kTwoPi), one = _mm256_set1_pd(1.0);
  if (q_min - q_min == 0) {                                                             // finite
    const __m256d x = _mm256_mul_pd(_mm256_sub_pd(lo_t, v), inv), r = roundNearest(x);  // ceilFast
    k = maxStd(k, _mm256_blendv_pd(r, _mm256_add_pd(r, one), _mm256_cmp_pd(r, x, _CMP_LT_OQ)));
  }
  if (q_max - q_max == 0) {
    const __m256d x = _mm256_mul_pd(_mm256_sub_pd(hi_t, v), inv), r = roundNearest(x);  // floorFast
    k = minStd(k, _mm256_blendv_pd(r, _mm256_sub_pd(r, one), _mm256_cmp_pd(r, x, _CMP_GT_OQ)));
  }
  const __m256d w = _mm256_add_pd(v, _mm256_mul_pd(_mm256_set1_pd(kTwoPi), k));
  const __m256d w_out = _mm256_or_pd(_mm256_cmp_pd(w, lo_t, _CMP_LT_OQ), _mm256_cmp_pd(w, hi_t, _CMP_GT_OQ));
  w_ok = _mm256_andnot_pd(w_out, _mm256_castsi256_pd(_mm256_set1_epi64x(-1)));
  return minStd(hi, maxStd(lo, w));
}

// describe()'s rule for one joint of four branches \p v: the value stored (clamped inside the limits up to
// kLimitTol, or nearestVariant(v, v, lo, hi) where the joint wraps), \p ok = inside.
inline __m256d describeJoint(__m256d v, double q_min, double q_max, bool wraps, __m256d& ok) noexcept {
  const __m256d lo = _mm256_set1_pd(q_min), hi = _mm256_set1_pd(q_max);
  const __m256d lo_t = _mm256_set1_pd(q_min - kLimitTol), hi_t = _mm256_set1_pd(q_max + kLimitTol);
  const __m256d in = _mm256_and_pd(_mm256_cmp_pd(v, lo_t, _CMP_GE_OQ), _mm256_cmp_pd(v, hi_t, _CMP_LE_OQ));
  __m256d c = _mm256_blendv_pd(v, minStd(hi, maxStd(lo, v)), in);
  ok = in;
  if (wraps) {  // nearestVariant(v, v, lo, hi) for the lanes outside: k = round(0) = 0
    __m256d w_ok;
    const __m256d w = variantInLimits(v, _mm256_setzero_pd(), q_min, q_max, w_ok);
    c = _mm256_blendv_pd(_mm256_blendv_pd(c, w, w_ok), c, in);
    ok = _mm256_or_pd(in, w_ok);
  }
  const __m256d mag = _mm256_andnot_pd(_mm256_set1_pd(-0.0), c);
  return _mm256_blendv_pd(c, _mm256_setzero_pd(), _mm256_cmp_pd(mag, _mm256_set1_pd(1e-12), _CMP_LT_OQ));
}

inline unsigned readUnsigned(const unsigned char* p) noexcept {
  unsigned v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}
inline void writeUnsigned(unsigned char* p, unsigned v) noexcept {
  __builtin_memcpy(p, &v, sizeof v);
}

// The joint values of branches \p b … b+3 (layout::kBranch*) as six columns, lane k = branch k.
inline void loadJoints(const unsigned char* b, __m256d* j) noexcept {
  const double* q[4];
  for (int k = 0; k < 4; ++k) q[k] = reinterpret_cast<const double*>(b + k * layout::kBranchSize + layout::kBranchQ);
  j[0] = _mm256_loadu_pd(q[0]), j[1] = _mm256_loadu_pd(q[1]), j[2] = _mm256_loadu_pd(q[2]);
  j[3] = _mm256_loadu_pd(q[3]);
  transpose4(j[0], j[1], j[2], j[3]);
  const __m128d e0 = _mm_loadu_pd(q[0] + 4), e1 = _mm_loadu_pd(q[1] + 4), e2 = _mm_loadu_pd(q[2] + 4),
                e3 = _mm_loadu_pd(q[3] + 4);
  j[4] = _mm256_set_m128d(_mm_unpacklo_pd(e2, e3), _mm_unpacklo_pd(e0, e1));
  j[5] = _mm256_set_m128d(_mm_unpackhi_pd(e2, e3), _mm_unpackhi_pd(e0, e1));
}

// Branches \p b … b+3: their joint values into the solutions \p s … s+3, and per branch the bits of the
// joints outside the limits and the Turn bits (negative joints).
inline void describeFour(const BranchLimits& lim, const unsigned char* b, unsigned char* s, std::int64_t* outside,
                         std::int64_t* turn) noexcept {
  __m256d j[6];
  loadJoints(b, j);
  __m256i out_bits = _mm256_setzero_si256(), turn_bits = _mm256_setzero_si256();
  const __m256i all = _mm256_set1_epi64x(-1);
  for (int i = 0; i < 6; ++i) {
    __m256d ok;
    j[i] = describeJoint(j[i], lim.q_min[i], lim.q_max[i], lim.wraps[i], ok);
    const __m256i bit = _mm256_set1_epi64x(std::int64_t{1} << i);
    out_bits = _mm256_or_si256(out_bits, _mm256_and_si256(_mm256_xor_si256(_mm256_castpd_si256(ok), all), bit));
    const __m256d negative = _mm256_cmp_pd(j[i], _mm256_setzero_pd(), _CMP_LT_OQ);
    turn_bits = _mm256_or_si256(turn_bits, _mm256_and_si256(_mm256_castpd_si256(negative), bit));
  }
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(outside), out_bits);
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(turn), turn_bits);
  transpose4(j[0], j[1], j[2], j[3]);
  const __m128d l01 = _mm256_castpd256_pd128(j[4]), l23 = _mm256_extractf128_pd(j[4], 1);
  const __m128d h01 = _mm256_castpd256_pd128(j[5]), h23 = _mm256_extractf128_pd(j[5], 1);
  const __m128d tails[4] = {_mm_unpacklo_pd(l01, h01), _mm_unpackhi_pd(l01, h01), _mm_unpacklo_pd(l23, h23),
                            _mm_unpackhi_pd(l23, h23)};
  for (int k = 0; k < 4; ++k) {
    double* out = reinterpret_cast<double*>(s + k * layout::kSolutionSize + layout::kSolutionQ);
    _mm256_storeu_pd(out, j[k]);
    _mm_storeu_pd(out + 4, tails[k]);
  }
}

// ik::nearestVariant(v, reference, q_min, q_max) lane by lane: the value stored, \p ok = a variant is inside.
inline __m256d nearestJoint(__m256d v, double reference, double q_min, double q_max, __m256d& ok) noexcept {
  const __m256d lo = _mm256_set1_pd(q_min), hi = _mm256_set1_pd(q_max), ref = _mm256_set1_pd(reference);
  const __m256d dist = _mm256_andnot_pd(_mm256_set1_pd(-0.0), _mm256_sub_pd(v, ref));
  const __m256d as_is = _mm256_and_pd(_mm256_and_pd(_mm256_cmp_pd(v, lo, _CMP_GE_OQ), _mm256_cmp_pd(v, hi, _CMP_LE_OQ)),
                                      _mm256_cmp_pd(dist, _mm256_set1_pd(0.5 * kTwoPi), _CMP_LE_OQ));
  const __m256d k = roundNearest(_mm256_mul_pd(_mm256_sub_pd(ref, v), _mm256_set1_pd(1.0 / kTwoPi)));
  __m256d w_ok;
  const __m256d w = variantInLimits(v, k, q_min, q_max, w_ok);
  ok = _mm256_or_pd(as_is, w_ok);
  return _mm256_blendv_pd(w, v, as_is);
}

// nearest()'s values and costs of branches \p b … b+3: q[i] (joint i, lane = branch), cost, ok.
inline void nearestFour(const BranchLimits& lim, const unsigned char* b, const double* seed, __m256d* q, __m256d& cost,
                        __m256d& ok) noexcept {
  loadJoints(b, q);
  cost = _mm256_setzero_pd();
  ok = _mm256_castsi256_pd(_mm256_set1_epi64x(-1));
  for (int i = 0; i < 6; ++i) {
    __m256d joint_ok;
    q[i] = nearestJoint(q[i], seed[i], lim.q_min[i], lim.q_max[i], joint_ok);
    ok = _mm256_and_pd(ok, joint_ok);
    const __m256d d = _mm256_andnot_pd(_mm256_set1_pd(-0.0), _mm256_sub_pd(q[i], _mm256_set1_pd(seed[i])));
    if (lim.metric == 0) {  // l2: cost + d·d
      cost = _mm256_add_pd(cost, _mm256_mul_pd(d, d));
    } else {  // max_abs: std::max(cost, d); time: std::max(cost, d / v)
      cost = maxStd(cost, lim.metric == 1 ? d : _mm256_div_pd(d, _mm256_set1_pd(lim.v_max[i])));
    }
  }
}

}  // namespace

void describeBranchesAvx2(const BranchLimits& lim, const unsigned char* br, unsigned char* s) noexcept {
  std::int64_t outside[8], turn[8];
  describeFour(lim, br, s, outside, turn);
  describeFour(lim, br + 4 * layout::kBranchSize, s + 4 * layout::kSolutionSize, outside + 4, turn + 4);
  for (int k = 0; k < 8; ++k) {
    const unsigned char* b = br + k * layout::kBranchSize;
    unsigned char* x = s + k * layout::kSolutionSize;
    double* q = reinterpret_cast<double*>(x + layout::kSolutionQ);
    x[layout::kSolutionBranch] = static_cast<unsigned char>(k);
    if (!b[layout::kBranchValid]) {  // as IkSolution{} with its index
      for (int i = 0; i < 6; ++i) q[i] = 0;
      x[layout::kSolutionValid] = x[layout::kSolutionInLimits] = 0;
      x[layout::kSolutionStatus] = x[layout::kSolutionTurn] = 0;
      writeUnsigned(x + layout::kSolutionSingular, 0);
      writeUnsigned(x + layout::kSolutionFree, 0);
      continue;
    }
    x[layout::kSolutionValid] = 1;
    writeUnsigned(x + layout::kSolutionSingular, readUnsigned(b + layout::kBranchSingular));
    writeUnsigned(x + layout::kSolutionFree, readUnsigned(b + layout::kBranchFree));
    x[layout::kSolutionInLimits] = outside[k] == 0;
    x[layout::kSolutionTurn] = static_cast<unsigned char>(turn[k]);
    // conventions::kukaStatus(overhead, A3 at or above stretched, A5 negative), written out (see the file note)
    x[layout::kSolutionStatus] = static_cast<unsigned char>(static_cast<unsigned>(b[layout::kBranchOverhead] != 0) |
                                                            static_cast<unsigned>(q[2] >= lim.q3_stretched) << 1 |
                                                            static_cast<unsigned>(q[4] < 0) << 2);
  }
}

int nearestBranchAvx2(const BranchLimits& lim, const unsigned char* br, const double* seed, double* q_out,
                      double* cost_out) noexcept {
  alignas(32) double q[2][6][4], cost[2][4];
  alignas(32) std::int64_t ok[2][4];
  for (int h = 0; h < 2; ++h) {
    __m256d qv[6], c, o;
    nearestFour(lim, br + 4 * h * layout::kBranchSize, seed, qv, c, o);
    for (int i = 0; i < 6; ++i) _mm256_store_pd(q[h][i], qv[i]);
    _mm256_store_pd(cost[h], c);
    _mm256_store_si256(reinterpret_cast<__m256i*>(ok[h]), _mm256_castpd_si256(o));
  }
  // The lowest index among the smallest costs, as nearest() keeps a branch only when strictly cheaper.
  int best = -1;
  double best_cost = __builtin_inf();
  for (int k = 0; k < 8; ++k) {
    const int h = k / 4, l = k % 4;
    if (!br[k * layout::kBranchSize + layout::kBranchValid] || !ok[h][l] || !(cost[h][l] < best_cost)) continue;
    best = k;
    best_cost = cost[h][l];
  }
  if (best < 0) return -1;
  for (int i = 0; i < 6; ++i) q_out[i] = q[best / 4][i][best % 4];
  *cost_out = best_cost;
  return best;
}

}  // namespace kuka_kdl::ik::detail
#endif
