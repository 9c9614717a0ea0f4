/// \file
/// \brief Private (src/ik only): the OPW kernel of opw_kernel.cpp on several poses at once, one pose per
///        SIMD lane (GCC/Clang vector extensions), as one template on the vector type. Compiled twice: 2 lanes
///        with the x86-64 baseline (opw_batch_sse2.cpp) and 4 lanes with -mavx2 (opw_batch_avx2.cpp).
///
/// Every lane runs the operations of opwSolve in the same order (no FMA), so its results are the same
/// bits. The rare poses opwSolve treats specially (free A1 or A4 taken from the seed, the wrist centre at
/// the A2 axis, non-finite values) are not written here but listed for the caller to solve with opwSolve.
///
/// The AVX2 copy must not emit any function that the linker could pick for the baseline code (an inline
/// function of a header, emitted weak, with AVX2 instructions): so this header includes no library header
/// and calls no inline function of one. Everything below is in an anonymous namespace (local symbols)
/// except the plain-data interface (LaneModel, the layout constants), and only builtins are called.
#pragma once

#include <cstddef>
#include <cstdint>

namespace kuka_kdl::ik::detail {

/// \brief What the lanes need of a KernelModel and the tolerances, as plain numbers (no Eigen).
struct LaneModel {
  double tool_r[9], tool_t[3];  ///< tool⁻¹: rotation row-major, translation
  double base_r[9], base_t[3];  ///< base⁻¹
  bool base_is_identity;
  double a1, a2, b, c1, c2, c3, c4;
  double len3, psi;
  double sign[6], offset[6];
  bool atan_joints;  ///< every offset 0 and every sign ±1: each joint but A3 is ± an atan2's value (|θ| <= π)
  double tol_singular, tol_reach;
};

/// The memory layout the lanes write and read (checked against Branch and KDL::Frame in
/// opw_batch_dispatch.cpp): a Branch and a frame as byte offsets.
inline constexpr std::size_t kLaneBranchBytes = 64, kLaneQ = 0, kLaneValid = 48, kLaneOverhead = 49, kLaneSingular = 52,
                             kLaneFree = 56;
inline constexpr std::size_t kLaneFrameDoubles = 12, kLaneFrameP = 0, kLaneFrameM = 3;
/// The singularity bits (checked against kuka_kdl/ik/ik_solution.hpp in opw_batch_dispatch.cpp).
inline constexpr unsigned kLaneWrist = 1, kLaneShoulder = 2, kLaneElbow = 4;

/// \brief The entry points: \p n frames (kLaneFrameDoubles each) into \p out (8 branches per pose, as
///        opwSolve writes them) and \p counts, except the poses listed in \p rare (indices, returned count),
///        which the caller solves with opwSolve. \p n at most kLaneBlock.
inline constexpr std::size_t kLaneBlock = 64;
std::size_t opwLanes2(const LaneModel& m, const double* frames, std::size_t n, unsigned char* out, int* counts,
                      std::uint32_t* rare) noexcept;
std::size_t opwLanes4(const LaneModel& m, const double* frames, std::size_t n, unsigned char* out, int* counts,
                      std::uint32_t* rare) noexcept;

}  // namespace kuka_kdl::ik::detail

#ifdef KUKA_KDL_LANES_IMPLEMENTATION
#if defined(__SSE2__)
#include <immintrin.h>  // (its functions are always inlined: no symbol of their own)
#endif
namespace kuka_kdl::ik::detail {
namespace {

// π and friends as opw_kernel.cpp's kPi etc. (core/constants.hpp), and the table of fastAtan2x2
// (fast_math.hpp): local copies, since reading those inline variables could emit them here.
constexpr double kLPi = 3.14159265358979323846, kLHalfPi = kLPi / 2, kLTwoPi = 2 * kLPi;
constexpr double kLRound = 6755399441055744.0;  // 1.5·2⁵²
constexpr double kLAtan[32] = {0.0,
                               0.06241880999595735,
                               0.12435499454676144,
                               0.18534794999569476,
                               0.24497866312686414,
                               0.3028848683749714,
                               0.35877067027057225,
                               0.4124104415973873,
                               0.4636476090008061,
                               0.5123894603107377,
                               0.5585993153435624,
                               0.6022873461349642,
                               0.6435011087932844,
                               0.6823165548747481,
                               0.7188299996216245,
                               0.7531512809621944,
                               0.7853981633974483};

// V: a vector of doubles (one pose per lane); M: the integer vector of its comparisons.
template <class V>
struct Lanes {
  using M = decltype(V{} < V{});
  static constexpr int n = static_cast<int>(sizeof(V) / sizeof(double));

  static V splat(double x) noexcept {  // x's bits broadcast (not V{} + x: that turns −0 into +0)
    return reinterpret_cast<V>(M{} + __builtin_bit_cast(std::int64_t, x));
  }
  static V asV(M m) noexcept { return reinterpret_cast<V>(m); }
  static M asM(V v) noexcept { return reinterpret_cast<M>(v); }
  static V sel(M mask, V a, V b) noexcept {  // (mask lanes all ones or all zeros)
#if defined(__AVX__)
    if constexpr (sizeof(V) == 32) return _mm256_blendv_pd(b, a, asV(mask));
#endif
    return asV((asM(a) & mask) | (asM(b) & ~mask));
  }
  static V sqrt(V a) noexcept {
#if defined(__AVX512F__)
    if constexpr (sizeof(V) == 64) {
      return _mm512_mask_sqrt_pd(a, static_cast<__mmask8>(0xFF), a);  // (as vmax below)
    } else
#endif
#if defined(__AVX__)
        if constexpr (sizeof(V) == 32) {
      return __builtin_ia32_sqrtpd256(a);
    } else
#endif
#if defined(__SSE2__)
        if constexpr (sizeof(V) == 16) {
      return __builtin_ia32_sqrtpd(a);
    } else
#endif
    {
      V r = a;
      for (int i = 0; i < n; ++i) r[i] = __builtin_sqrt(a[i]);
      return r;
    }
  }
  static V abs(V a) noexcept {
    return asV(asM(a) & ~asM(splat(-0.0)));
  }
  // x > y ? x : y and x < y ? x : y lane by lane: the semantics of MAXPD and MINPD, one instruction each.
  // (AVX-512: the masked forms with every lane of the mask set, not _mm512_max_pd, whose undefined
  // pass-through operand GCC 12 reports as uninitialized once it is inlined into some functions.)
  static V vmax(V x, V y) noexcept {
#if defined(__AVX512F__)
    if constexpr (sizeof(V) == 64) return _mm512_mask_max_pd(x, static_cast<__mmask8>(0xFF), x, y);
#endif
#if defined(__AVX__)
    if constexpr (sizeof(V) == 32) return _mm256_max_pd(x, y);
#endif
#if defined(__SSE2__)
    if constexpr (sizeof(V) == 16) return _mm_max_pd(x, y);
#endif
    return sel(x > y, x, y);
  }
  static V vmin(V x, V y) noexcept {
#if defined(__AVX512F__)
    if constexpr (sizeof(V) == 64) return _mm512_mask_min_pd(x, static_cast<__mmask8>(0xFF), x, y);
#endif
#if defined(__AVX__)
    if constexpr (sizeof(V) == 32) return _mm256_min_pd(x, y);
#endif
#if defined(__SSE2__)
    if constexpr (sizeof(V) == 16) return _mm_min_pd(x, y);
#endif
    return sel(x < y, x, y);
  }
  static V maxStd(V a, V b) noexcept {
    return vmax(b, a);
  }  // std::max(a, b) = a < b ? b : a
  static V minStd(V a, V b) noexcept {
    return vmin(b, a);
  }  // std::min(a, b) = b < a ? b : a
  static V round(V x) noexcept {
    return (x + kLRound) - kLRound;
  }  // to an integer (|x| < 2^51)
  // Bit l set where lane l of the mask is (all ones or all zeros per lane): MOVMSKPD, or AVX-512 DQ's mask.
  static unsigned bits(M m) noexcept {
#if defined(__AVX512DQ__)
    if constexpr (sizeof(V) == 64) return _mm512_movepi64_mask(reinterpret_cast<__m512i>(m));
#endif
#if defined(__AVX__)
    if constexpr (sizeof(V) == 32) return static_cast<unsigned>(_mm256_movemask_pd(asV(m)));
#endif
#if defined(__SSE2__)
    if constexpr (sizeof(V) == 16) return static_cast<unsigned>(_mm_movemask_pd(asV(m)));
#endif
    unsigned b = 0;
    for (int i = 0; i < n; ++i) b |= static_cast<unsigned>(m[i] != 0) << i;
    return b;
  }
  static bool any(M m) noexcept {
    return bits(m) != 0;
  }

  // kLAtan[k] per lane (k in 0 … 16): a two-register permute with AVX-512, one vector gather with AVX2, lane
  // by lane otherwise.
  static V table(M k) noexcept {
#if defined(__AVX512F__)
    if constexpr (sizeof(V) == 64) {  // entries 0–15 from two registers (one two-source permute), 16 selected
      V lo, hi;
      __builtin_memcpy(&lo, kLAtan, sizeof lo);
      __builtin_memcpy(&hi, kLAtan + 8, sizeof hi);
      const V t = _mm512_permutex2var_pd(lo, reinterpret_cast<__m512i>(k), hi);
      return sel(k == 16, splat(kLAtan[16]), t);
    }
#endif
#if defined(__AVX2__)
    if constexpr (sizeof(V) == 32) return _mm256_i64gather_pd(kLAtan, reinterpret_cast<__m256i>(k), 8);
#endif
    V t = {};
    for (int i = 0; i < n; ++i) t[i] = kLAtan[k[i]];
    return t;
  }

  // fastAtan2x2 lane by lane, the same operations.
  static V atan2(V y, V x) noexcept {
    const M sign = asM(splat(-0.0));
    const V ax = asV(asM(x) & ~sign), ay = asV(asM(y) & ~sign);
    const M swap = ay > ax;
    const V num = sel(swap, ax, ay), den = sel(swap, ay, ax);
    const V one = splat(1.0);
    const V t = num / sel(den == 0.0, one, den);
    const V shifted = t * 16.0 + kLRound;
    const V c = (shifted - kLRound) * (1.0 / 16.0);
    const V u = (t - c) / (one + t * c);
    const V u2 = u * u;
    const V poly = u * (one + u2 * (-1.0 / 3 + u2 * (1.0 / 5 + u2 * (-1.0 / 7 + u2 * (1.0 / 9)))));
    const M k = asM(shifted) & 31;
    V a = table(k) + poly;
    a = sel(swap, kLHalfPi - a, a);
    a = sel(asM(x) < 0, kLPi - a, a);  // x negative (also −0)
    return asV((asM(a) & ~sign) | (asM(y) & sign));
  }

  // wrapAngle lane by lane.
  static V wrap(V a) noexcept {
    const V k = round(a * (1.0 / kLTwoPi));
    const V r = a - kLTwoPi * k;
    return sel(r <= -kLPi, r + kLTwoPi, r);
  }
  // wrap(a) for |a| <= π (an atan2's value, or its negation), bit for bit: the turn count k rounds to +0, so
  // r = a − 2π·(+0) is a itself (−0 included); at a = π the product may round k to 1, and r = −π then wraps
  // back to π.
  static V wrapSmall(V a) noexcept {
    return sel(a <= -kLPi, a + kLTwoPi, a);
  }
};

// A complex number per lane, as opw_kernel.cpp's Cplx.
template <class V>
struct CV {
  V c, s;
  CV operator*(const CV& o) const noexcept { return {c * o.c - s * o.s, s * o.c + c * o.s}; }
  CV operator*(V k) const noexcept { return {c * k, s * k}; }
  CV conj() const noexcept { return {c, -s}; }
  V norm2() const noexcept { return c * c + s * s; }
};

// One block of poses: the canonical target (Isometry products in Eigen's order), then everything of
// opwSolve lane-parallel.
template <class V>
struct Block {
  using L = Lanes<V>;
  using M = typename L::M;
  V r[9], w[3];  // canonical flange rotation (row-major) and wrist centre
  V ys[20], xs[20], angle[20];
  V rad;            // t.r
  V inv1;           // 1 / |e^{iθ1}| of the unnormalised direction
  M reject;         // no branch (the cylinder test): count 0
  M rare;           // solved by opwSolve
  M pos_ok[2];      // shoulder sh reaches
  bool active[2];   // some lane that is solved here needs shoulder sh (else its work is skipped)
  M sing[4];        // the singularity bits (kLane*) of arm position k, per lane
  M free[4];        // arm position k's wrist is aligned (A4 free), where the caller takes A4 from the seed
  M shoulder_flag;  // kLaneShoulder or 0, per lane
};

// Eigen's 3×3 products as opw_kernel.cpp's canonicalTarget gets them (Eigen 3.4, SSE2: rows 0 and 1 are
// summed left to right by packets, row 2 as x0 + (x1 + x2)); test_batch_kernel.cpp checks the bits.
template <class V>
inline V dot3(int row, V a0, V a1, V a2, double b0, double b1, double b2) noexcept {
  return row < 2 ? (a0 * b0 + a1 * b1) + a2 * b2 : a0 * b0 + (a1 * b1 + a2 * b2);
}
template <class V>
inline V dot3l(int row, double a0, double a1, double a2, V b0, V b1, V b2) noexcept {
  return row < 2 ? (a0 * b0 + a1 * b1) + a2 * b2 : a0 * b0 + (a1 * b1 + a2 * b2);
}

// The canonical target of lanes whose target rotation (row-major) and position are \p R and \p p: base⁻¹·tip
// (when the base is not the identity), then ·tool⁻¹, in Eigen's product order.
template <class V>
inline void canonicalLanes(const LaneModel& m, const V (&R_in)[9], const V (&p_in)[3], Block<V>& b) noexcept {
  V p[3], R[9];
  for (int k = 0; k < 3; ++k) p[k] = p_in[k];
  for (int k = 0; k < 9; ++k) R[k] = R_in[k];
  if (!m.base_is_identity) {  // base⁻¹·tip first
    V R2[9], p2[3];
    for (int r = 0; r < 3; ++r) {
      const double* a = m.base_r + 3 * r;
      for (int c = 0; c < 3; ++c) R2[3 * r + c] = dot3l(r, a[0], a[1], a[2], R[c], R[3 + c], R[6 + c]);
      p2[r] = dot3l(r, a[0], a[1], a[2], p[0], p[1], p[2]) + m.base_t[r];
    }
    for (int k = 0; k < 9; ++k) R[k] = R2[k];
    for (int k = 0; k < 3; ++k) p[k] = p2[k];
  }
  const double* tl = m.tool_r;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c)
      b.r[3 * r + c] = dot3(r, R[3 * r], R[3 * r + 1], R[3 * r + 2], tl[c], tl[3 + c], tl[6 + c]);
    const V tr = dot3(r, R[3 * r], R[3 * r + 1], R[3 * r + 2], m.tool_t[0], m.tool_t[1], m.tool_t[2]) + p[r];
    b.w[r] = tr - m.c4 * b.r[3 * r];
  }
}

// Loads lanes [i, i + n) of the frames (the last pose repeated past \p count) into the canonical target.
template <class V>
inline void loadTarget(const LaneModel& m, const double* frames, std::size_t i, std::size_t count,
                       Block<V>& b) noexcept {
  using L = Lanes<V>;
  const double* f[L::n];  // the frames of the lanes
  for (int l = 0; l < L::n; ++l) {
    const std::size_t j = i + static_cast<std::size_t>(l) < count ? i + static_cast<std::size_t>(l) : count - 1;
    f[l] = frames + j * kLaneFrameDoubles;
  }
  V v[kLaneFrameDoubles];  // field k of every lane (built in registers: no store-to-load forwarding stall)
  for (std::size_t k = 0; k < kLaneFrameDoubles; ++k) {
    if constexpr (L::n == 4) {
      v[k] = V{f[0][k], f[1][k], f[2][k], f[3][k]};
    } else if constexpr (L::n == 2) {
      v[k] = V{f[0][k], f[1][k]};
    } else {
      double t[L::n];
      for (int l = 0; l < L::n; ++l) t[l] = f[l][k];
      __builtin_memcpy(&v[k], t, sizeof(V));
    }
  }
  V p[3], R[9];
  for (int k = 0; k < 3; ++k) p[k] = v[kLaneFrameP + k];
  for (int k = 0; k < 9; ++k) R[k] = v[kLaneFrameM + k];
  canonicalLanes(m, R, p, b);
}

// Stage 1 of opwSolve (prepare): the radius, the cylinder test, the rare lanes so far.
template <class V>
inline void prepareLanes(const LaneModel& m, Block<V>& b) noexcept {
  using L = Lanes<V>;
  V zero = L::splat(0.0);
  for (int k = 0; k < 9; ++k) zero = zero + (b.r[k] - b.r[k]);
  for (int k = 0; k < 3; ++k) zero = zero + (b.w[k] - b.w[k]);
  const auto finite = zero == 0.0;
  const double scale = m.c2 + m.len3 + __builtin_fabs(m.a1) + __builtin_fabs(m.b);
  const V rho2 = b.w[0] * b.w[0] + b.w[1] * b.w[1];
  V r2 = rho2 - m.b * m.b;
  b.reject = finite & (r2 < -2 * m.tol_reach * scale * scale);
  r2 = L::maxStd(L::splat(0.0), r2);
  b.rad = L::sqrt(r2);
  const V mod1 = L::sqrt(rho2 * (r2 + m.b * m.b));
  const auto on_axis = (L::sqrt(rho2) < 1e-12 * scale) | ~(mod1 > 0.0);
  b.inv1 = 1.0 / mod1;  // (on the axis: a rare lane)
  b.rare = ~finite | (~b.reject & on_axis);
  b.shoulder_flag = (b.rad < m.tol_singular * scale) & static_cast<std::int64_t>(kLaneShoulder);
}

// Where an aligned wrist's A4 comes from: the cosine and sine of the seed's kernel A4 (canonicalTarget's
// seed4), the same for every lane (\c cs set, \c seed4 null), or each lane's own, made from \c seed4 on first
// use (the solver's cos and sin, lane by lane: only blocks with an aligned wrist pay for them).
template <class V>
struct FreeA4 {
  V cs[2];
  const V* seed4;
  void need() noexcept {
    if (seed4) fill();
  }
  [[gnu::noinline, gnu::cold]] void fill() noexcept {  // (out of line: the kernel around it keeps its registers)
    for (int l = 0; l < Lanes<V>::n; ++l) cs[0][l] = __builtin_cos((*seed4)[l]), cs[1][l] = __builtin_sin((*seed4)[l]);
    seed4 = nullptr;
  }
};

// The wrist's atan2 arguments of arm position \p k (opw_kernel.cpp's wristArgs). An aligned wrist (A4 free)
// takes A4 from the seed, through \p free; without it (null) its lanes are returned as rare.
template <class V>
inline typename Lanes<V>::M wristLanes(const LaneModel& m, const V n0[3], const V n1[3], const V* r2, CV<V> u23, int k,
                                       Block<V>& b, FreeA4<V>* free_a4) noexcept {
  using L = Lanes<V>;
  const V c = u23.c, s = u23.s;
  const V m00 = c * n0[0] - s * r2[0];
  const V m10 = n1[0], m11 = n1[1], m12 = n1[2];
  const V m20 = s * n0[0] + c * r2[0], m21 = s * n0[1] + c * r2[1], m22 = s * n0[2] + c * r2[2];
  const V sb = L::sqrt(m10 * m10 + m20 * m20);
  V* y = b.ys + 8 + 3 * k;
  V* x = b.xs + 8 + 3 * k;
  y[0] = m10, x[0] = -m20;
  y[1] = sb, x[1] = m00;
  y[2] = m20 * m12 - m10 * m22, x[2] = m10 * m21 - m20 * m11;
  b.sing[k] = b.sing[k] | ((sb < m.tol_singular) & static_cast<std::int64_t>(kLaneWrist));
  const auto free = ~(sb >= 1e-12);
  b.free[k] = free_a4 ? free : typename L::M{};
  if (!free_a4) return free;  // rare
  if (__builtin_expect(L::any(free), 0)) {
    free_a4->need();
    const V c4 = free_a4->cs[0], s4 = free_a4->cs[1];
    y[0] = L::sel(free, s4, y[0]), x[0] = L::sel(free, c4, x[0]);
    y[1] = L::sel(free, s4 * m10 - c4 * m20, y[1]);
    y[2] = L::sel(free, -(c4 * m12 + s4 * m22), y[2]), x[2] = L::sel(free, c4 * m11 + s4 * m21, x[2]);
  }
  return typename L::M{};
}

// Stage 2 of opwSolve (shoulderArgs) for shoulder \p sh on all lanes (\p free_a4: as wristLanes). Always
// inlined: called out of line (GCC 12's choice once it grew), the kernel ran 5 % slower.
template <class V>
[[gnu::always_inline]] inline void shoulderLanes(const LaneModel& m, int sh, Block<V>& b,
                                                 FreeA4<V>* free_a4 = nullptr) noexcept {
  using L = Lanes<V>;
  using M = typename L::M;
  const V rr = sh == 0 ? b.rad : -b.rad;
  const CV<V> z1 = CV<V>{b.w[0], b.w[1]} * CV<V>{rr, L::splat(-m.b)};
  b.ys[sh] = z1.s, b.xs[sh] = z1.c;
  const CV<V> u1 = z1 * b.inv1;
  const V x = rr - m.a1;
  const V y = -(b.w[2] - m.c1);
  const V dd = (x * x + y * y - m.c2 * m.c2 - m.len3 * m.len3) * (1.0 / (2 * m.c2 * m.len3));
  const M ok = L::abs(dd) <= 1 + m.tol_reach;
  b.pos_ok[sh] = ok;
  b.active[sh] = L::any(ok & ~b.reject & ~b.rare);
  if (!b.active[sh]) return;  // (as opwSolve skips an unreachable shoulder)
  const V cphi = L::minStd(L::splat(1.0), L::maxStd(L::splat(-1.0), dd));
  const V sphi_abs = L::sqrt(L::maxStd(L::splat(0.0), 1 - cphi * cphi));
  b.ys[2 + 3 * sh] = sphi_abs, b.xs[2 + 3 * sh] = cphi;
  const CV<V> z{x, y}, v{m.c2 + m.len3 * cphi, m.len3 * sphi_abs};
  const V zv = z.norm2() * v.norm2();
  M rare = ~(zv > 1e-200);  // the wrist centre at or near the A2 axis
  const V inv = 1.0 / L::sqrt(zv);
  V n0[3], n1[3];
  for (int j = 0; j < 3; ++j) {
    n0[j] = u1.c * b.r[j] + u1.s * b.r[3 + j];
    n1[j] = u1.c * b.r[3 + j] - u1.s * b.r[j];
  }
  const CV<V> upsi_conj{L::splat(m.c3 / m.len3), -L::splat(m.a2 / m.len3)};
  for (int el = 0; el < 2; ++el) {
    const int k = 2 * sh + el;
    const bool positive = (el == 1) == (m.sign[2] > 0);
    const CV<V> e_phi{cphi, positive ? sphi_abs : -sphi_abs};
    const CV<V> w2 = z * (positive ? v : v.conj()).conj();
    b.ys[3 + 3 * sh + el] = w2.s, b.xs[3 + 3 * sh + el] = w2.c;
    const CV<V> u23 = w2 * e_phi * upsi_conj * inv;
    b.sing[k] = b.shoulder_flag | ((sphi_abs < m.tol_singular) & static_cast<std::int64_t>(kLaneElbow));
    rare = rare | wristLanes(m, n0, n1, b.r + 6, u23, k, b, free_a4);
  }
  b.rare = b.rare | (~b.reject & ok & rare);
}

// Stage 3 (assemble): writes the branches of lane \p l to \p out (8 Branch records).
template <class V>
inline int storeLane(const LaneModel& m, const Block<V>& b, const V q[4][12], int l, unsigned char* out) noexcept {
  int count = 0;
  const bool reject = b.reject[l] != 0;
  for (int k = 0; k < 4; ++k) {
    const bool ok = !reject && b.active[k / 2] && b.pos_ok[k / 2][l] != 0;
    for (int w = 0; w < 2; ++w) {
      unsigned char* br = out + static_cast<std::size_t>(2 * k + w) * kLaneBranchBytes;
      double* qd = reinterpret_cast<double*>(br + kLaneQ);
      for (int i = 0; i < 6; ++i) qd[i] = ok ? q[k][6 * w + i][l] : 0.0;
      *reinterpret_cast<bool*>(br + kLaneValid) = ok;
      *reinterpret_cast<bool*>(br + kLaneOverhead) = ok && k >= 2 && b.rad[l] > 0;
      *reinterpret_cast<unsigned*>(br + kLaneSingular) = ok ? static_cast<unsigned>(b.sing[k][l]) : 0u;
      *reinterpret_cast<unsigned*>(br + kLaneFree) = 0u;
    }
    count += ok ? 2 : 0;
  }
  (void)m;
  return count;
}

// The joint values of both wrists of each arm position (assemble's arithmetic), all lanes; \p kAtanJoints for a
// model whose offsets are 0 and signs ±1 (LaneModel::atan_joints).
template <bool kAtanJoints, class V>
inline void jointLanesOf(const LaneModel& m, const Block<V>& b, V q[4][12]) noexcept {
  using L = Lanes<V>;
  for (int k = 0; k < 4; ++k) {
    const int sh = k / 2;
    if (!b.active[sh]) continue;
    const bool positive = ((k % 2) == 1) == (m.sign[2] > 0);
    const V* t456 = b.angle + 8 + 3 * k;
    const V th[6] = {b.angle[sh],
                     b.angle[3 + k + sh],
                     (positive ? b.angle[2 + 3 * sh] : -b.angle[2 + 3 * sh]) - m.psi,
                     t456[0],
                     t456[1],
                     t456[2]};
    V* br = q[k];
    V* f = q[k] + 6;
    // kAtanJoints: each joint but A3 (φ − ψ) is ± an atan2's value, |θ| <= π: wrapSmall.
    for (int i = 0; i < 6; ++i) {
      const V a = m.sign[i] * (th[i] - m.offset[i]);
      br[i] = kAtanJoints && i != 2 ? L::wrapSmall(a) : L::wrap(a);
    }
    for (int i = 0; i < 6; ++i) f[i] = br[i];
    f[3] = L::wrap(br[3] + kLPi);
    const V a4 = m.sign[4] * (-th[4] - m.offset[4]);
    f[4] = kAtanJoints ? L::wrapSmall(a4) : L::wrap(a4);
    f[5] = L::wrap(br[5] + kLPi);
  }
}

// The atan2 of each active shoulder's slots (0, 2–4, 8–13; 1, 5–7, 14–19), unrolled: their chains overlap.
template <class V>
inline void angleLanes(Block<V>& b) noexcept {
  static constexpr int kSlots[2][10] = {{0, 2, 3, 4, 8, 9, 10, 11, 12, 13}, {1, 5, 6, 7, 14, 15, 16, 17, 18, 19}};
  for (int sh = 0; sh < 2; ++sh) {
    if (!b.active[sh]) continue;
#pragma GCC unroll 10
    for (int j = 0; j < 10; ++j) b.angle[kSlots[sh][j]] = Lanes<V>::atan2(b.ys[kSlots[sh][j]], b.xs[kSlots[sh][j]]);
  }
}

template <class V>
inline void jointLanes(const LaneModel& m, const Block<V>& b, V q[4][12]) noexcept {
  if (m.atan_joints)
    jointLanesOf<true>(m, b, q);
  else
    jointLanesOf<false>(m, b, q);
}

template <class V>
std::size_t solveLanes(const LaneModel& m, const double* frames, std::size_t n, unsigned char* out, int* counts,
                       std::uint32_t* rare) noexcept {
  using L = Lanes<V>;
  std::size_t n_rare = 0;
  for (std::size_t i = 0; i < n; i += static_cast<std::size_t>(L::n)) {
    Block<V> b;
    loadTarget(m, frames, i, n, b);
    prepareLanes(m, b);
    for (int sh = 0; sh < 2; ++sh) shoulderLanes(m, sh, b);
    angleLanes(b);
    V q[4][12];
    jointLanes(m, b, q);
    for (int l = 0; l < L::n && i + static_cast<std::size_t>(l) < n; ++l) {
      const std::size_t j = i + static_cast<std::size_t>(l);
      if (b.rare[l]) {
        rare[n_rare++] = static_cast<std::uint32_t>(j);
        continue;
      }
      counts[j] = storeLane(m, b, q, l, out + j * 8 * kLaneBranchBytes);
    }
  }
  return n_rare;
}

}  // namespace
}  // namespace kuka_kdl::ik::detail
#endif
