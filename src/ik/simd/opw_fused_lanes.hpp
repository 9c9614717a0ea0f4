/// \file
/// \brief Private (src/ik only): the fused batch kernel. The OPW kernel of opw_batch_lanes.hpp, and after it,
///        while the eight branches of each pose are still in vectors (one pose per lane), everything the
///        solver does with them: the input check (checkInputs), the limits with their 2π variants, KUKA
///        Turn and Status, the code (allFromBranches), or the branch nearest to the seed with its Turn,
///        limit check and Status (nearestFromBranches, branchOf), written straight into the caller's
///        arrays. The same operations as the scalar solver, lane by lane: the same bits.
///
/// Compiled with the lanes (opw_batch_sse2.cpp, opw_batch_avx2.cpp) under the same rules: no library header,
/// plain data in, plain data out. The poses it leaves (a failed input check, the rare poses of the kernel,
/// seeds beyond 2^498) are listed for the caller, which solves them with the scalar solver.
#pragma once

#include "opw_batch_lanes.hpp"

#include <cstddef>
#include <cstdint>

namespace kuka_kdl::ik::detail {

/// \brief What the fused kernel needs of the solver besides the LaneModel: the checks and the codes.
struct LaneLimits {
  double q_min[6], q_max[6];  ///< ±infinity for none
  double lo_t[6], hi_t[6];    ///< the limits widened by the solvers' 1e-12 rad (kLimitTol)
  /// The bounds of nearestVariant's turn count: lo_t and hi_t where the limit is finite, else −inf and +inf
  /// (the bound nearestVariant skips; also for a degenerate +inf lower or −inf upper limit, and NaN).
  double k_lo[6], k_hi[6];
  /// Some limit is not finite below 2^19 rad: a described value and a nearest answer may differ by more than
  /// 2^20 rad, where classifyFused needs the exact remainder (sameAngles).
  bool wide_angles;
  bool covers[6];       ///< [q_min, q_max] contains [−π, π]: every kernel value (−π, π] is inside
  bool wraps[6];        ///< describe's 2π-variant search (a range beyond ±π on one side only)
  double q3_stretched;  ///< Status bit 1
  double v_max[6];      ///< the time metric's axis speeds
  int metric;           ///< DistanceMetric: 0 l2, 1 max_abs, 2 time
  double tol_target;    ///< checkInputs: the orthonormality tolerance
  /// |seed| below it for the distance scale 1 (distanceScale); 0: no lane qualifies (limits that large).
  double seed_bound;
  int code_ok, code_singular, code_out_of_reach, code_no_solution_in_limits;
  /// The aligned wrist (|sin A5| < 1e-12, A4 free) solved in the lanes, as the solver's chooseFreeJoints and
  /// splitWrist do (all solutions), or its nearestSplit (the nearest solution; its Status and branch from the
  /// block solved again, seeded with the answers): only of distance scale 1, A4's and A6's limits finite
  /// below 1e6 rad and, under the time metric, their speeds below 2^500 rad/s (planFreeWrist); else such lanes
  /// are left to the scalar solver.
  bool free_split;
  /// cos and sin of the kernel's A4 from the one seed or none (canonicalTarget's seed4); unused where each lane
  /// has its own seed.
  double free_c4, free_s4;
  double wrist_sigma;         ///< dA6/dA4 along the aligned wrist at A5 = 0 (the solver's wrist_sigma_)
  double a5_sign, a5_offset;  ///< A5's sign and offset of the kernel model (wristSigma)
};

/// \brief Where the targets and seeds are: target i's 12 values (a KDL::Frame: p then M row-major; or the
///        first three rows of a row-major 4x4 matrix) at \p frames + \p stride·i; seed i (6 values) at \p seeds +
///        \p seed_stride·i (stride 0: one seed for all; \p seeds nullptr: none).
struct LaneInput {
  const double* frames;
  std::size_t stride;
  bool rows;
  const double* seeds;
  std::size_t seed_stride;
};

/// \brief What the fused kernel writes, at the targets' own indices. \c codes is always written.
///        all_arrays: BranchArrays' fields (8 entries per target; a null array is not written);
///        all_sets: IkSolutionSets (kLaneSetBytes each, the layout of ik_solution.hpp);
///        nearest: NearestArrays' fields (q, codes required; the others may be null).
struct LaneOutput {
  enum Mode { all_arrays, all_sets, nearest } mode;
  int* codes;
  double* q;  ///< all_arrays: n·8·6; nearest: n·6 (left unchanged on an error code)
  double invalid_q;
  bool *valid, *in_limits;
  std::uint8_t *status, *turn, *singular;
  unsigned char* sets;
  std::int8_t *near_status, *near_branch;
  std::uint8_t* near_turn;
  bool* near_in_limits;
};

/// The layout of IkSolution and IkSolutionSet (checked against the real types in opw_batch_dispatch.cpp).
inline constexpr std::size_t kLaneSolutionBytes = 64, kLaneSolQ = 0, kLaneSolValid = 48, kLaneSolInLimits = 49,
                             kLaneSolBranch = 50, kLaneSolStatus = 51, kLaneSolTurn = 52, kLaneSolSingular = 56,
                             kLaneSolFree = 60, kLaneSetValidCount = 512, kLaneSetInLimitsCount = 516,
                             kLaneSetBytes = 520;

/// \brief Targets [begin, end) through the fused kernel into \p out; the indices it leaves to the scalar
///        solver into \p rare (room for end − begin). \return their number.
std::size_t opwFused2(const LaneModel& m, const LaneLimits& lim, const LaneInput& in, const LaneOutput& out,
                      std::size_t begin, std::size_t end, std::uint32_t* rare) noexcept;
std::size_t opwFused4(const LaneModel& m, const LaneLimits& lim, const LaneInput& in, const LaneOutput& out,
                      std::size_t begin, std::size_t end, std::uint32_t* rare) noexcept;
std::size_t opwFused8(const LaneModel& m, const LaneLimits& lim, const LaneInput& in, const LaneOutput& out,
                      std::size_t begin, std::size_t end, std::uint32_t* rare) noexcept;

}  // namespace kuka_kdl::ik::detail

#ifdef KUKA_KDL_LANES_IMPLEMENTATION
namespace kuka_kdl::ik::detail {
namespace {

// Vector helpers beyond Lanes: loads, stores, transposes, masks.
template <class V>
struct FusedOps : Lanes<V> {
  using L = Lanes<V>;
  using M = typename L::M;
  static V load(const double* p) noexcept {
    V v;
    __builtin_memcpy(&v, p, sizeof v);
    return v;
  }
  static void store(double* p, V v) noexcept { __builtin_memcpy(p, &v, sizeof v); }
  static M selM(M mask, M a, M b) noexcept { return (a & mask) | (b & ~mask); }
  static bool all(M m) noexcept { return L::bits(m) == (1u << L::n) - 1; }
  // The lanes' 64-bit values as ints (the codes), lanes [0, live) to dst.
  static void storeInts(int* dst, M v, int live) noexcept {
    typedef int I4 __attribute__((vector_size(16)));
    typedef int I8 __attribute__((vector_size(32)));
    if constexpr (L::n == 4) {
      if (live == L::n) {
        const I4 x = __builtin_convertvector(v, I4);
        __builtin_memcpy(dst, &x, sizeof x);
        return;
      }
    } else if constexpr (L::n == 8) {
      if (live == L::n) {
        const I8 x = __builtin_convertvector(v, I8);
        __builtin_memcpy(dst, &x, sizeof x);
        return;
      }
    }
    for (int l = 0; l < live; ++l) dst[l] = static_cast<int>(v[l]);
  }
  // Rows (one per lane) to columns: a[k] = value k of every lane, for n values per row.
  static void transpose(V* a) noexcept {
    if constexpr (L::n == 8) {
      V t[8], w[8];
      for (int p = 0; p < 4; ++p) {  // pairs of rows: even and odd values interleaved
        t[2 * p] = __builtin_shufflevector(a[2 * p], a[2 * p + 1], 0, 8, 2, 10, 4, 12, 6, 14);
        t[2 * p + 1] = __builtin_shufflevector(a[2 * p], a[2 * p + 1], 1, 9, 3, 11, 5, 13, 7, 15);
      }
      for (int q = 0; q < 2; ++q)  // quads of rows: values c and c + 4 of four rows (w[4q + c])
        for (int odd = 0; odd < 2; ++odd) {
          const V x = t[4 * q + odd], y = t[4 * q + 2 + odd];
          w[4 * q + odd] = __builtin_shufflevector(x, y, 0, 1, 8, 9, 4, 5, 12, 13);
          w[4 * q + 2 + odd] = __builtin_shufflevector(x, y, 2, 3, 10, 11, 6, 7, 14, 15);
        }
      for (int c = 0; c < 4; ++c) {
        a[c] = __builtin_shufflevector(w[c], w[4 + c], 0, 1, 2, 3, 8, 9, 10, 11);
        a[c + 4] = __builtin_shufflevector(w[c], w[4 + c], 4, 5, 6, 7, 12, 13, 14, 15);
      }
    } else if constexpr (L::n == 4) {
      const V t0 = __builtin_shufflevector(a[0], a[1], 0, 4, 2, 6),
              t1 = __builtin_shufflevector(a[0], a[1], 1, 5, 3, 7);
      const V t2 = __builtin_shufflevector(a[2], a[3], 0, 4, 2, 6),
              t3 = __builtin_shufflevector(a[2], a[3], 1, 5, 3, 7);
      a[0] = __builtin_shufflevector(t0, t2, 0, 1, 4, 5);
      a[1] = __builtin_shufflevector(t1, t3, 0, 1, 4, 5);
      a[2] = __builtin_shufflevector(t0, t2, 2, 3, 6, 7);
      a[3] = __builtin_shufflevector(t1, t3, 2, 3, 6, 7);
    } else {
      static_assert(L::n == 2, "2, 4 or 8 lanes");
      const V t0 = __builtin_shufflevector(a[0], a[1], 0, 2), t1 = __builtin_shufflevector(a[0], a[1], 1, 3);
      a[0] = t0, a[1] = t1;
    }
  }
  // \p count values from \p offset of each lane's row \p rows[l], as count vectors (whole-vector loads, the
  // last group partial, transposed in registers).
  static void loadColumns(const double* const* rows, std::size_t offset, int count, V* out) noexcept {
    for (int g = 0; g < count; g += L::n) {
      const int m = count - g < L::n ? count - g : L::n;
      V a[L::n];
      for (int l = 0; l < L::n; ++l) {
        const double* p = rows[l] + offset + static_cast<std::size_t>(g);
        if (m == L::n) {
          a[l] = load(p);
        } else {
          a[l] = V{};
          __builtin_memcpy(&a[l], p, sizeof(double) * static_cast<std::size_t>(m));
        }
      }
      transpose(a);
      for (int k = 0; k < m; ++k) out[g + k] = a[k];
    }
  }
};

// One block's inputs, its kernel results and what the solver derives from them.
template <class V>
struct Fused {
  using M = typename Lanes<V>::M;
  Block<V> b;
  V seed[6];
  M lane_rare;     // left to the scalar solver (any reason)
  V q[4][12];      // the kernel's joint values: arm position k, wrist w at 6w
  M valid[4];      // arm position k reaches (both wrists)
  V c[8][6];       // the described joint values, for the nearest solution's branch (classifyFused)
  M status[8];     // and their KUKA Status
  M code;          // the code per lane (all solutions)
  bool any_split;  // an aligned wrist in the block, split in the lanes:
  M split[8];      // branch b's free bit, by splitAligned
};

// The lanes' rows of [i, i + n), the last live one repeated past \p end.
template <class V>
inline void lanePointers(const double* base, std::size_t stride, std::size_t i, std::size_t end,
                         const double** rows) noexcept {
  for (int l = 0; l < Lanes<V>::n; ++l) {
    const std::size_t j = i + static_cast<std::size_t>(l) < end ? i + static_cast<std::size_t>(l) : end - 1;
    rows[l] = base + stride * j;
  }
}

// checkInputs on the lanes (the same sums and products, as ik::checkRotation): all-ones where the target and
// the seed pass.
template <class V>
inline typename Lanes<V>::M inputsPass(const LaneLimits& lim, const V (&R)[9], const V (&p)[3],
                                       const V* seed) noexcept {
  using L = Lanes<V>;
  V zero = (p[0] - p[0]) + (p[1] - p[1]) + (p[2] - p[2]);
  if (seed)
    for (int i = 0; i < 6; ++i) zero = zero + (seed[i] - seed[i]);
  auto ok = zero == 0.0;
  for (int i = 0; i < 3; ++i)
    for (int k = i; k < 3; ++k) {
      const V dot = R[i] * R[k] + R[3 + i] * R[3 + k] + R[6 + i] * R[6 + k];
      ok = ok & (L::abs(i == k ? dot - 1.0 : dot - 0.0) <= lim.tol_target);
    }
  const V det =
      R[0] * (R[4] * R[8] - R[5] * R[7]) - R[1] * (R[3] * R[8] - R[5] * R[6]) + R[2] * (R[3] * R[7] - R[4] * R[6]);
  return ok & (det > 0.0);
}

// The block's targets and seeds loaded as whole vectors (transposed in registers), checked, and made canonical.
template <class V>
inline void loadFused(const LaneModel& m, const LaneLimits& lim, const LaneInput& in, std::size_t i, std::size_t end,
                      Fused<V>& f) noexcept {
  using O = FusedOps<V>;
  const double* rows[O::n];
  lanePointers<V>(in.frames, in.stride, i, end, rows);
  V v[12];
  O::loadColumns(rows, 0, 12, v);
  V R[9], p[3];
  if (in.rows) {
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) R[3 * r + c] = v[4 * r + c];
      p[r] = v[4 * r + 3];
    }
  } else {
    for (int k = 0; k < 3; ++k) p[k] = v[k];
    for (int k = 0; k < 9; ++k) R[k] = v[3 + k];
  }
  const V* seed = nullptr;
  if (in.seeds && in.seed_stride == 0) {
    for (int j = 0; j < 6; ++j) f.seed[j] = O::splat(in.seeds[j]);
    seed = f.seed;
  } else if (in.seeds) {
    const double* s[O::n];
    lanePointers<V>(in.seeds, in.seed_stride, i, end, s);
    O::loadColumns(s, 0, 6, f.seed);
    seed = f.seed;
  }
  f.lane_rare = ~inputsPass(lim, R, p, seed);
  canonicalLanes(m, R, p, f.b);
}

// The kernel on the block (opw_batch_lanes.hpp's stages), with the arm positions that no lane reaches zeroed;
// an aligned wrist's A4 taken from the seed through \p free_a4 (null: such lanes left to the scalar solver).
template <class V>
[[gnu::always_inline]] inline void kernelFused(const LaneModel& m, FreeA4<V>* free_a4, Fused<V>& f) noexcept {
  using L = Lanes<V>;
  Block<V>& b = f.b;
  prepareLanes(m, b);
  b.rare = b.rare | f.lane_rare;
  for (int sh = 0; sh < 2; ++sh) shoulderLanes(m, sh, b, free_a4);
  angleLanes(b);
  jointLanes(m, b, f.q);
  for (int k = 0; k < 4; ++k) {
    const int sh = k / 2;
    if (!b.active[sh]) {  // no lane solved here reaches it: defined values, never valid
      for (V& x : f.q[k]) x = L::splat(0.0);
      b.sing[k] = b.free[k] = typename L::M{};
    }
    f.valid[k] = b.active[sh] ? b.pos_ok[sh] & ~b.reject : typename L::M{};
    b.free[k] = b.free[k] & f.valid[k];
  }
  f.any_split = free_a4 && L::any(b.free[0] | b.free[1] | b.free[2] | b.free[3]);
  f.lane_rare = b.rare;
}

// ik::nearestVariant's search from the turn counts \p k for joint \p j: the variant clamped onto the limits,
// \p ok = inside. nearestVariant skips the bound of a limit that is not finite; here that bound is −inf or +inf
// (k_lo, k_hi), whose ceilFast or floorFast leaves k as it is: the same k without a branch per call.
template <class V>
inline V variantFused(const LaneLimits& lim, int j, V v, V k, typename Lanes<V>::M& ok) noexcept {
  using O = FusedOps<V>;
  constexpr double inv = 1.0 / kLTwoPi;
  const V x_lo = (lim.k_lo[j] - v) * inv, r_lo = O::round(x_lo);  // ceilFast
  k = O::maxStd(k, O::sel(r_lo < x_lo, r_lo + 1.0, r_lo));
  const V x_hi = (lim.k_hi[j] - v) * inv, r_hi = O::round(x_hi);  // floorFast
  k = O::minStd(k, O::sel(r_hi > x_hi, r_hi - 1.0, r_hi));
  const V w = v + kLTwoPi * k;
  ok = ~((w < lim.lo_t[j]) | (w > lim.hi_t[j]));
  return O::minStd(O::splat(lim.q_max[j]), O::maxStd(O::splat(lim.q_min[j]), w));
}

// describe()'s rule for joint \p j of a branch: the value stored, \p ok = inside the limits. The kernel's values
// are in (−π, π]: for a joint whose limits cover that, the value is inside and unchanged (the same bits).
template <class V>
inline V describeFused(const LaneLimits& lim, int j, V v, typename Lanes<V>::M& ok) noexcept {
  using O = FusedOps<V>;
  if (lim.covers[j]) {
    ok = ~typename O::M{};
    return O::sel(O::abs(v) < 1e-12, O::splat(0.0), v);
  }
  const auto in = (v >= lim.lo_t[j]) & (v <= lim.hi_t[j]);
  V c = O::sel(in, O::minStd(O::splat(lim.q_max[j]), O::maxStd(O::splat(lim.q_min[j]), v)), v);
  ok = in;
  if (lim.wraps[j] && !O::all(in)) {  // nearestVariant(v, v, lo, hi) outside: k = round(0) = 0
    typename Lanes<V>::M w_ok;
    const V w = variantFused(lim, j, v, O::splat(0.0), w_ok);
    c = O::sel(in, c, O::sel(w_ok, w, c));
    ok = in | w_ok;
  }
  return O::sel(O::abs(c) < 1e-12, O::splat(0.0), c);
}

// KUKA Turn bit \p j of a described value: its sign bit (c < 0; never −0: describe makes a residue +0).
template <class V>
inline typename Lanes<V>::M turnBit(V c, int j) noexcept {
  typedef std::uint64_t U __attribute__((vector_size(sizeof(V))));
  return reinterpret_cast<typename Lanes<V>::M>((reinterpret_cast<U>(c) >> 63) << j);
}

// The code of a lane: out of reach (no valid branch), no solution in the limits (\p found false), a
// singularity warning (its bits), or none.
template <class V, class M = typename Lanes<V>::M>
inline M codeOf(const LaneLimits& lim, M valid_count, M found, M singular) noexcept {
  using O = FusedOps<V>;
  M code = M{} + lim.code_ok;
  code = O::selM(singular != 0, singular + lim.code_singular, code);
  code = O::selM(found, code, M{} + lim.code_no_solution_in_limits);
  return O::selM(valid_count == 0, M{} + lim.code_out_of_reach, code);
}

// One described branch, as describe() leaves it in an IkSolution (all zero where !valid, but the values).
template <class V>
struct Described {
  using M = typename Lanes<V>::M;
  int index;
  V c[6];                                            // the joint values (of a valid branch)
  M valid, in_limits, status, turn, singular, free;  // masks (−1/0) and values, zero where not valid
};

// One joint's distance added to the running cost (addDistance with the distance scale 1), for the metric
// \p kMetric (DistanceMetric; −1: lim.metric's).
template <int kMetric = -1, class V>
inline V addCost(const LaneLimits& lim, int j, V cost, V q, V seed) noexcept {
  using O = FusedOps<V>;
  const int metric = kMetric < 0 ? lim.metric : kMetric;
  const V d = O::abs(q - seed);
  if (metric == 0) return cost + d * d;
  return O::maxStd(cost, metric == 1 ? d : d / lim.v_max[j]);
}

// std::round, std::ceil and std::floor for |x| < 2^51 and ±inf (the sign of x kept, as theirs: −0 for (−0.5, 0]),
// which splitWrist calls. (variantFused's inline ceil and floor are nearestVariant's ceilFast and floorFast,
// whose zero is always +0: not these.)
template <class V>
inline V signOf(V r, V x) noexcept {
  using O = FusedOps<V>;
  return O::asV(O::asM(r) | (O::asM(x) & O::asM(O::splat(-0.0))));
}
template <class V>
inline V roundAway(V x) noexcept {  // ties away from zero (FusedOps::round: to even)
  using O = FusedOps<V>;
  const V r = O::round(x), d = x - r;
  return signOf(r + O::sel((d == 0.5) & (x > 0.0), O::splat(1.0), O::splat(0.0)) -
                    O::sel((d == -0.5) & (x < 0.0), O::splat(1.0), O::splat(0.0)),
                x);
}
template <class V>
inline V ceilV(V x) noexcept {
  using O = FusedOps<V>;
  const V r = O::round(x);
  return signOf(O::sel(r < x, r + 1.0, r), x);
}
template <class V>
inline V floorV(V x) noexcept {
  using O = FusedOps<V>;
  const V r = O::round(x);
  return signOf(O::sel(r > x, r - 1.0, r), x);
}

// The solver's splitWrist on the lanes (distance scale 1, the reference \p s4 and \p s6): an aligned wrist's
// A4 and A6 (kernel values \p q4, \p q6; A5 \p q5) chosen together, the nearest to the reference inside the
// limits, clamped onto them, into \p o4 and \p o6. \return where one exists. wristSigma's test cos(A5) >= 0
// is |A5 wrapped| <= π/2: an aligned wrist's A5 is within 1e-12 of 0 or π (mod 2π), far from the boundary.
template <class V>
inline typename Lanes<V>::M splitFused(const LaneLimits& lim, V q4, V q5, V q6, V s4, V s6, V& o4, V& o6) noexcept {
  using O = FusedOps<V>;
  using M = typename O::M;
  constexpr double inv = 1.0 / kLTwoPi;
  const V sg = O::sel(O::abs(O::wrap(lim.a5_sign * q5 + lim.a5_offset)) <= kLHalfPi, O::splat(lim.wrist_sigma),
                      O::splat(-lim.wrist_sigma));
  const V a0 = q6 - sg * q4;
  const double lo4 = lim.lo_t[3], hi4 = lim.hi_t[3], lo6 = lim.lo_t[5], hi6 = lim.hi_t[5];
  const double v4 = lim.v_max[3], v6 = lim.v_max[5];
  const V a_min = lo6 - O::maxStd(sg * lo4, sg * hi4), a_max = hi6 - O::minStd(sg * lo4, sg * hi4);
  const V m_lo = ceilV((a_min - a0) * inv), m_hi = floorV((a_max - a0) * inv);
  const M lines = m_lo <= m_hi;
  const M up = sg > 0.0;
  const auto solveLine = [&](V mm, V& x_out) {  // the best point of line mm (infinity: the line misses the box)
    const V a = a0 + kLTwoPi * mm;
    V x_lo = O::sel(up, lo6 - a, a - hi6), x_hi = O::sel(up, hi6 - a, a - lo6);
    x_lo = O::maxStd(x_lo, O::splat(lo4));
    x_hi = O::minStd(x_hi, O::splat(hi4));
    const V p = sg * (s6 - a);
    V x = lim.metric == 2 ? (s4 * v6 + p * v4) / (v4 + v6) : 0.5 * (s4 + p);
    x = O::minStd(x_hi, O::maxStd(x_lo, x));
    x_out = x;
    const V cost = addCost(lim, 5, addCost(lim, 3, O::splat(0.0), x, s4), a + sg * x, s6);
    return O::sel(x_lo <= x_hi, cost, O::splat(__builtin_inf()));
  };
  V mm = O::minStd(m_hi, O::maxStd(m_lo, roundAway((s6 - sg * s4 - a0) * inv)));
  V x = O::splat(0.0), best = solveLine(mm, x);
  // The descent of splitWrist (up, then down), each lane until its cost stops falling.
  for (int pass = 0; pass < 2; ++pass) {
    const double dir = pass == 0 ? 1.0 : -1.0;
    M going = lines;
    for (int step = 0; step < 64; ++step) {
      const V k = mm + dir;
      going = going & ~((k < m_lo) | (k > m_hi));
      if (!O::any(going)) break;
      V xk;
      const V c = solveLine(k, xk);
      going = going & (c < best);
      best = O::sel(going, c, best), mm = O::sel(going, k, mm), x = O::sel(going, xk, x);
    }
  }
  o4 = O::minStd(O::splat(lim.q_max[3]), O::maxStd(O::splat(lim.q_min[3]), x));
  o6 = O::minStd(O::splat(lim.q_max[5]), O::maxStd(O::splat(lim.q_min[5]), a0 + kLTwoPi * mm + sg * x));
  return lines & (best < __builtin_inf());
}

// chooseFreeJoints for the aligned wrists of the block: A4 and A6 of each such branch replaced by the split's
// (wrapped), f.split its free bit (kLaneWrist where a split exists). Before describeAll, for a block with an
// aligned wrist (f.any_split): out of line, so that the other blocks pay one branch.
template <class V>
[[gnu::noinline]] void splitAligned(const LaneLimits& lim, Fused<V>& f, bool seeded) noexcept {
  using L = Lanes<V>;
  const V s4 = seeded ? f.seed[3] : L::splat(0.0), s6 = seeded ? f.seed[5] : L::splat(0.0);
  for (auto& x : f.split) x = typename L::M{};
  for (int k = 0; k < 4; ++k) {
    if (!L::any(f.b.free[k])) continue;
    for (int w = 0; w < 2; ++w) {
      V* q = f.q[k] + 6 * w;
      V o4, o6;
      const auto done = f.b.free[k] & splitFused(lim, q[3], q[4], q[5], s4, s6, o4, o6);
      q[3] = L::sel(done, L::wrap(o4), q[3]);
      q[5] = L::sel(done, L::wrap(o6), q[5]);
      f.split[2 * k + w] = done & static_cast<std::int64_t>(kLaneWrist);
    }
  }
}

// describe() of the eight branches, each handed to \p sink (a Described) as soon as it is made; and the code
// of allFromBranches per lane into f.code (after splitAligned).
template <class V, class Sink>
inline void describeAll(const LaneLimits& lim, Fused<V>& f, Sink&& sink) noexcept {
  using L = Lanes<V>;
  using M = typename L::M;
  M valid_count{}, limits_count{}, singular{};
  for (int k = 0; k < 4; ++k) {
    Described<V> d;
    d.valid = f.valid[k];
    d.singular = f.b.sing[k] & d.valid;
    M ok[3], base_turn{};
    for (int j = 0; j < 3; ++j) {  // the same for both wrists
      d.c[j] = describeFused(lim, j, f.q[k][j], ok[j]);
      base_turn = base_turn | turnBit(d.c[j], j);
    }
    const M base_ok = ok[0] & ok[1] & ok[2] & d.valid;
    M base_status = (d.c[2] >= lim.q3_stretched) & 2;
    if (k >= 2) base_status = base_status | ((f.b.rad > 0.0) & 1);
    for (int w = 0; w < 2; ++w) {
      d.index = 2 * k + w;
      M all_ok = base_ok, turn = base_turn;
      d.free = f.any_split ? f.split[d.index] : M{};
      for (int j = 3; j < 6; ++j) {
        M j_ok;
        d.c[j] = describeFused(lim, j, f.q[k][6 * w + j], j_ok);
        all_ok = all_ok & j_ok;
        turn = turn | turnBit(d.c[j], j);
      }
      d.in_limits = all_ok;
      d.turn = turn & d.valid;
      d.status = (base_status | ((d.c[4] < 0.0) & 4)) & d.valid;
      limits_count = limits_count - all_ok;  // (a true lane is −1)
      sink(d);
    }
    valid_count = valid_count + (d.valid & 2);
    singular = singular | d.singular;
  }
  f.code = codeOf<V>(lim, valid_count, limits_count != 0, singular);
}

// ik::nearestVariant(v, reference, lo, hi) for joint \p j: the value stored, \p ok = a variant is inside.
template <class V>
inline V nearestFused(const LaneLimits& lim, int j, V v, V ref, typename Lanes<V>::M& ok) noexcept {
  using O = FusedOps<V>;
  const auto as_is = (v >= lim.q_min[j]) & (v <= lim.q_max[j]) & (O::abs(v - ref) <= 0.5 * kLTwoPi);
  const V k = O::round((ref - v) * (1.0 / kLTwoPi));
  typename Lanes<V>::M w_ok;
  const V w = variantFused(lim, j, v, k, w_ok);
  ok = as_is | w_ok;
  return O::sel(as_is, v, w);
}

// The nearest branch of each lane (nearest(): the valid branch whose joints all have a variant inside the
// limits with the smallest cost, the lowest index among equal costs): its values, index, singularity, code.
template <class V>
struct Nearest {
  using M = typename Lanes<V>::M;
  V q[6];
  M branch, singular, code;
};
// kSplit: the block has aligned wrists (f.any_split), whose A4 and A6 are split from the lane's seed as
// nearestSplit does (the other joints as usual, the cost in the same order). kMetric: lim.metric.
template <bool kSplit, int kMetric, class V>
inline void nearestAll(const LaneLimits& lim, const Fused<V>& f, Nearest<V>& best) noexcept {
  using O = FusedOps<V>;
  using M = typename O::M;
  V best_cost = O::splat(__builtin_inf());
  M valid_count{};
  best.branch = M{} - 1, best.singular = M{};
  for (V& x : best.q) x = O::splat(0.0);
  for (int k = 0; k < 4; ++k) {
    V qn[6], cost0 = O::splat(0.0);
    M ok = f.valid[k];
    for (int j = 0; j < 3; ++j) {  // the same for both wrists
      M j_ok;
      qn[j] = nearestFused(lim, j, f.q[k][j], f.seed[j], j_ok);
      ok = ok & j_ok;
      cost0 = addCost<kMetric>(lim, j, cost0, qn[j], f.seed[j]);
    }
    for (int w = 0; w < 2; ++w) {
      V cost = cost0;
      M all_ok = ok;
      for (int j = 3; j < 6; ++j) {
        M j_ok;
        qn[j] = nearestFused(lim, j, f.q[k][6 * w + j], f.seed[j], j_ok);
        all_ok = all_ok & j_ok;
        cost = addCost<kMetric>(lim, j, cost, qn[j], f.seed[j]);
      }
      if constexpr (kSplit)
        if (O::any(f.b.free[k])) {
          const V* q = f.q[k] + 6 * w;
          V o4, o6;
          M ok5;
          const M split = splitFused(lim, q[3], q[4], q[5], f.seed[3], f.seed[5], o4, o6);
          const V q5 = nearestFused(lim, 4, q[4], f.seed[4], ok5);
          const V c =
              addCost(lim, 5, addCost(lim, 4, addCost(lim, 3, cost0, o4, f.seed[3]), q5, f.seed[4]), o6, f.seed[5]);
          const M free = f.b.free[k];
          qn[3] = O::sel(free, o4, qn[3]), qn[4] = O::sel(free, q5, qn[4]), qn[5] = O::sel(free, o6, qn[5]);
          cost = O::sel(free, c, cost);
          all_ok = O::selM(free, ok & ok5 & split, all_ok);
        }
      const M better = all_ok & (cost < best_cost);
      best_cost = O::sel(better, cost, best_cost);
      for (int j = 0; j < 6; ++j) best.q[j] = O::sel(better, qn[j], best.q[j]);
      best.branch = O::selM(better, M{} + (2 * k + w), best.branch);
      best.singular = O::selM(better, f.b.sing[k], best.singular);
    }
    valid_count = valid_count + (f.valid[k] & 2);
  }
  best.code = codeOf<V>(lim, valid_count, best_cost < __builtin_inf(), best.singular);
}

// nearestAll with the metric a template argument (no test per joint).
template <bool kSplit, class V>
inline void nearestByMetric(const LaneLimits& lim, const Fused<V>& f, Nearest<V>& best) noexcept {
  if (lim.metric == 0) return nearestAll<kSplit, 0>(lim, f, best);
  if (lim.metric == 1) return nearestAll<kSplit, 1>(lim, f, best);
  nearestAll<kSplit, 2>(lim, f, best);
}

// nearestAll of a block with aligned wrists: out of line, so that the other blocks pay one branch.
template <class V>
[[gnu::noinline]] void nearestAllSplit(const LaneLimits& lim, const Fused<V>& f, Nearest<V>& best) noexcept {
  nearestByMetric<true>(lim, f, best);
}

// branchOf for the lanes: the highest valid branch whose described values equal \p q's mod 2π within 1e-6
// rad, −1 for none; \p status its Status. sameAngle's remainder is only called where the cheap reduction is
// within 1e-9 of the threshold, or a difference beyond 2^20 rad (limits that large) leaves it unsure.
template <bool kWide, class V>
inline typename Lanes<V>::M sameAngles(V d) noexcept {
  using O = FusedOps<V>;
  const V a = O::abs(d);
  const V r = O::abs(d - kLTwoPi * O::round(d * (1.0 / kLTwoPi)));
  auto same = O::sel(a <= kLPi, a, r) < 1e-6;
  // Up to 2^20 the cheap reduction is within 1.2e-10 of remainder's; beyond (kWide: some limit is not finite
  // below 2^19), only remainder is exact.
  auto unsure = (a > kLPi) & (O::abs(r - 1e-6) < 1e-9);
  if constexpr (kWide) unsure = unsure | (a > 0x1p20);
  if (O::any(unsure))
    for (int l = 0; l < O::n; ++l)
      if (unsure[l]) same[l] = __builtin_fabs(__builtin_remainder(d[l], kLTwoPi)) < 1e-6 ? -1 : 0;
  return same;
}
template <bool kWide, class V>
inline void classifyFused(const Fused<V>& f, const V (&q)[6], typename Lanes<V>::M& branch,
                          typename Lanes<V>::M& status) noexcept {
  using O = FusedOps<V>;
  using M = typename O::M;
  branch = M{} - 1, status = M{} - 1;
  for (int br = 0; br < 8; ++br) {
    M same = f.valid[br / 2];
    for (int j = 0; j < 6; ++j) same = same & sameAngles<kWide>(f.c[br][j] - q[j]);
    branch = O::selM(same, M{} + br, branch);
    status = O::selM(same, f.status[br], status);
  }
}

// Values \p v[0 … count) of lane l < live into rows[l] + offset (count 6 or 8; null rows skipped with
// kSkipNull), through transposes.
template <bool kSkipNull = false, class V>
inline void storeRows(double* const* rows, std::size_t offset, const V* v, int count, int live) noexcept {
  using O = FusedOps<V>;
  constexpr int kGroups = (8 + O::n - 1) / O::n;
  V a[kGroups * O::n];
  for (int j = 0; j < kGroups * O::n; ++j) a[j] = j < count ? v[j] : O::splat(0.0);
  for (int g = 0; g < count; g += O::n) O::transpose(a + g);
  for (int l = 0; l < live; ++l) {
    if (kSkipNull && !rows[l]) continue;
    double* row = rows[l] + offset;
    int g = 0;
    for (; g + O::n <= count; g += O::n) O::store(row + g, a[g + l]);
    if (g == count) continue;
    if constexpr (O::n == 4) {  // 6 values: the last two
      const auto pair = __builtin_shufflevector(a[g + l], a[g + l], 0, 1);
      __builtin_memcpy(row + g, &pair, sizeof pair);
    } else if constexpr (O::n == 8) {  // 6 values
      const auto four = __builtin_shufflevector(a[l], a[l], 0, 1, 2, 3);
      const auto pair = __builtin_shufflevector(a[l], a[l], 4, 5);
      __builtin_memcpy(row, &four, sizeof four);
      __builtin_memcpy(row + 4, &pair, sizeof pair);
    }
  }
}

// The eight flag bytes of each lane (byte b = branch b: a 64-bit lane per pose) to dst + 8·i.
template <class M>
inline void storeBytes(void* dst, std::size_t i, int live, M packed) noexcept {
  if (!dst) return;
  unsigned char* d = static_cast<unsigned char*>(dst) + 8 * i;
  if (live == static_cast<int>(sizeof(M) / 8)) {
    __builtin_memcpy(d, &packed, sizeof packed);
    return;
  }
  for (int l = 0; l < live; ++l) {
    const std::int64_t x = packed[l];
    __builtin_memcpy(d + 8 * l, &x, 8);
  }
}

// BranchArrays: each branch's joint values stored as it is described, its flags packed eight to a word.
template <class V>
inline void storeArrays(const LaneLimits& lim, const LaneOutput& out, Fused<V>& f, std::size_t i, int live) noexcept {
  using O = FusedOps<V>;
  using M = typename O::M;
  double* rows[O::n];
  for (int l = 0; l < O::n; ++l) rows[l] = l < live && out.q ? out.q + 48 * (i + static_cast<std::size_t>(l)) : nullptr;
  const V invalid = O::splat(out.invalid_q);
  M valid{}, in_limits{}, status{}, turn{}, singular{};
  describeAll(lim, f, [&](const Described<V>& d) {
    const int shift = 8 * d.index;
    valid = valid | (d.valid & (std::int64_t{1} << shift));
    in_limits = in_limits | (d.in_limits & (std::int64_t{1} << shift));
    status = status | (d.status << shift), turn = turn | (d.turn << shift);
    singular = singular | (d.singular << shift);
    if (!out.q) return;
    V q[6];
    for (int j = 0; j < 6; ++j) q[j] = O::sel(d.valid, d.c[j], invalid);
    storeRows(rows, 6 * static_cast<std::size_t>(d.index), q, 6, live);
  });
  storeBytes(out.valid, i, live, valid);
  storeBytes(out.in_limits, i, live, in_limits);
  storeBytes(out.status, i, live, status);
  storeBytes(out.turn, i, live, turn);
  storeBytes(out.singular, i, live, singular);
  O::storeInts(out.codes + i, f.code, live);
}

// IkSolutionSets: each IkSolution as eight doubles (six joint values, then its flag bytes as two 64-bit words).
template <class V>
inline void storeSets(const LaneLimits& lim, const LaneOutput& out, Fused<V>& f, std::size_t i, int live) noexcept {
  using O = FusedOps<V>;
  using M = typename O::M;
  static_assert(kLaneSolValid == 48 && kLaneSolInLimits == 49 && kLaneSolBranch == 50 && kLaneSolStatus == 51 &&
                    kLaneSolTurn == 52 && kLaneSolSingular == 56 && kLaneSolFree == 60,
                "the flag words below");
  unsigned char* set[O::n];
  double* rows[O::n];
  for (int l = 0; l < O::n; ++l) {
    set[l] = out.sets + kLaneSetBytes * (i + static_cast<std::size_t>(l));
    rows[l] = reinterpret_cast<double*>(set[l]);
  }
  M valid_count{}, limits_count{};
  describeAll(lim, f, [&](const Described<V>& d) {
    V s[8];
    for (int j = 0; j < 6; ++j) s[j] = O::sel(d.valid, d.c[j], O::splat(0.0));
    s[6] =
        O::asV((d.valid & 1) | ((d.in_limits & 1) << 8) | (M{} + (d.index << 16)) | (d.status << 24) | (d.turn << 32));
    s[7] = O::asV(d.singular | (d.free << 32));                          // singular, free
    storeRows(rows, 8 * static_cast<std::size_t>(d.index), s, 8, live);  // (an IkSolution is 8 doubles)
    valid_count = valid_count - d.valid;
    limits_count = limits_count - d.in_limits;
  });
  for (int l = 0; l < live; ++l) {
    const int counts[2] = {static_cast<int>(valid_count[l]), static_cast<int>(limits_count[l])};
    __builtin_memcpy(set[l] + kLaneSetValidCount, counts, sizeof counts);
    out.codes[i + static_cast<std::size_t>(l)] = static_cast<int>(f.code[l]);
  }
}

// The nearest solution's outputs for the lanes solved here: q only where the code is not an error.
template <class V>
inline void storeNearest(const LaneLimits& lim, const LaneOutput& out, const Fused<V>& f, const Nearest<V>& best,
                         std::size_t i, int live) noexcept {
  using O = FusedOps<V>;
  using M = typename O::M;
  const M solved = (best.code >= 0) & ~f.lane_rare;
  double* rows[O::n];
  for (int l = 0; l < O::n; ++l)
    rows[l] = l < live && solved[l] ? out.q + 6 * (i + static_cast<std::size_t>(l)) : nullptr;
  storeRows<true>(rows, 0, best.q, 6, live);
  M turn{}, inside = solved;
  for (int j = 0; j < 6; ++j) {
    turn = turn | ((best.q[j] < 0.0) & (std::int64_t{1} << j));
    inside = inside & ~((best.q[j] < lim.q_min[j]) | (best.q[j] > lim.q_max[j]));
  }
  M branch{}, status{};
  if (out.near_status || out.near_branch) {
    if (lim.wide_angles)
      classifyFused<true>(f, best.q, branch, status);
    else
      classifyFused<false>(f, best.q, branch, status);
  }
  for (int l = 0; l < live; ++l) {
    if (f.lane_rare[l]) continue;
    const std::size_t t = i + static_cast<std::size_t>(l);
    out.codes[t] = static_cast<int>(best.code[l]);
    const bool ok = solved[l] != 0;
    if (out.near_turn) out.near_turn[t] = ok ? static_cast<std::uint8_t>(turn[l]) : 0;
    if (out.near_in_limits) out.near_in_limits[t] = inside[l] != 0;
    if (out.near_status) out.near_status[t] = ok ? static_cast<std::int8_t>(status[l]) : -1;
    if (out.near_branch) out.near_branch[t] = ok ? static_cast<std::int8_t>(branch[l]) : -1;
  }
}

// A described branch kept for classifyFused.
template <class V>
inline void keepDescribed(const Described<V>& d, Fused<V>& f) noexcept {
  for (int j = 0; j < 6; ++j) f.c[d.index][j] = d.c[j];
  f.status[d.index] = d.status;
}

// classifyNearest's branches for a block with an aligned wrist: the block solved again seeded with its nearest
// solutions \p q (A4 from q, the split's reference q: CartToJntAll seeded with q), described into f.c and
// f.status. The other lanes' branches do not depend on the seed. Out of line: rare.
template <class V>
[[gnu::noinline]] void describeSeededBy(const LaneModel& m, const LaneLimits& lim, const LaneInput& in, std::size_t i,
                                        std::size_t end, const V (&q)[6], Fused<V>& f) noexcept {
  Fused<V> g;
  loadFused(m, lim, in, i, end, g);
  for (int j = 0; j < 6; ++j) g.seed[j] = q[j];
  const V seed4 = m.sign[3] * q[3] + m.offset[3];
  FreeA4<V> free_a4{{}, &seed4};
  kernelFused(m, &free_a4, g);
  if (g.any_split) splitAligned(lim, g, true);
  describeAll(lim, g, [&f](const Described<V>& d) { keepDescribed(d, f); });
}

template <class V, LaneOutput::Mode Mode>
std::size_t fusedLanes(const LaneModel& model, const LaneLimits& limits, const LaneInput& input,
                       const LaneOutput& output, std::size_t begin, std::size_t end, std::uint32_t* rare) noexcept {
  using O = FusedOps<V>;
  // Local copies: the stores into the caller's arrays cannot alias them, so their fields stay in registers
  // or are read once instead of after every store.
  const LaneModel m = model;
  const LaneLimits lim = limits;
  const LaneInput in = input;
  const LaneOutput out = output;
  const bool lane_seeds = Mode == LaneOutput::nearest || (in.seeds && in.seed_stride != 0);  // (else one or none)
  std::size_t n_rare = 0;
  for (std::size_t i = begin; i < end; i += static_cast<std::size_t>(O::n)) {
    const int live = end - i < static_cast<std::size_t>(O::n) ? static_cast<int>(end - i) : O::n;
    Fused<V> f;
    loadFused(m, lim, in, i, end, f);
    // Seeds beyond the plain distances (scaled, in the scalar solver): where the nearest solution or an aligned
    // wrist's split measures from the lane's own seed.
    if (Mode == LaneOutput::nearest || (lane_seeds && lim.free_split))
      for (int j = 0; j < 6; ++j) f.lane_rare = f.lane_rare | ~(O::abs(f.seed[j]) < lim.seed_bound);
    // An aligned wrist's A4: from the one seed or none (all solutions), or each lane's own.
    FreeA4<V> free_a4{{O::splat(lim.free_c4), O::splat(lim.free_s4)}, nullptr};
    V seed4;
    if (lane_seeds) seed4 = m.sign[3] * f.seed[3] + m.offset[3], free_a4.seed4 = &seed4;
    kernelFused(m, lim.free_split ? &free_a4 : nullptr, f);
    if constexpr (Mode != LaneOutput::nearest)  // (the nearest mode splits in nearestAll)
      if (f.any_split) splitAligned(lim, f, in.seeds != nullptr);
    if constexpr (Mode == LaneOutput::all_arrays) storeArrays(lim, out, f, i, live);
    if constexpr (Mode == LaneOutput::all_sets) storeSets(lim, out, f, i, live);
    if constexpr (Mode == LaneOutput::nearest) {
      Nearest<V> best;
      if (f.any_split)
        nearestAllSplit(lim, f, best);
      else
        nearestByMetric<false>(lim, f, best);
      if (out.near_status || out.near_branch) {  // the branches classifyFused compares the answer with
        if (f.any_split)
          describeSeededBy(m, lim, in, i, end, best.q, f);
        else
          describeAll(lim, f, [&f](const Described<V>& d) { keepDescribed(d, f); });
      }
      storeNearest(lim, out, f, best, i, live);
    }
    for (unsigned r = O::bits(f.lane_rare) & ((1u << live) - 1); r != 0; r &= r - 1)
      rare[n_rare++] = static_cast<std::uint32_t>(i + static_cast<std::size_t>(__builtin_ctz(r)));
  }
  return n_rare;
}

template <class V>
std::size_t fusedEntry(const LaneModel& m, const LaneLimits& lim, const LaneInput& in, const LaneOutput& out,
                       std::size_t begin, std::size_t end, std::uint32_t* rare) noexcept {
  switch (out.mode) {
    case LaneOutput::all_arrays:
      return fusedLanes<V, LaneOutput::all_arrays>(m, lim, in, out, begin, end, rare);
    case LaneOutput::all_sets:
      return fusedLanes<V, LaneOutput::all_sets>(m, lim, in, out, begin, end, rare);
    case LaneOutput::nearest:
      return fusedLanes<V, LaneOutput::nearest>(m, lim, in, out, begin, end, rare);
  }
  return 0;
}

}  // namespace
}  // namespace kuka_kdl::ik::detail
#endif
