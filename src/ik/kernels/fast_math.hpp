/// \file
/// \brief Private math kernels of the closed forms (src/ik only): a table-reduced atan2 that works on
///        two lanes at once (one SIMD register: SSE2 on x86-64, NEON on arm64, scalar elsewhere) and
///        an angle wrap. No libm call, no state, noexcept. Tested in tests/ik/test_fast_math.cpp.
#pragma once

#include <kuka_kdl/core/constants.hpp>

#include <cstdint>

namespace kuka_kdl::ik {

namespace detail {
/// atan(k/16), k = 0…16: the doubles nearest the exact values (computed with mpmath at 200 bits;
/// FastMath.TableIsAtan checks them against std::atan). Entries 17–31 are only indexed for NaN input.
inline constexpr double kAtanTable[32] = {0.0,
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

// GCC/Clang generic vectors: element-wise arithmetic, comparisons give all-ones/all-zero lanes.
using V2d = double __attribute__((vector_size(16)));
using V2m = std::int64_t __attribute__((vector_size(16)));

inline V2d select(V2m mask, V2d a, V2d b) noexcept {
  return reinterpret_cast<V2d>((reinterpret_cast<V2m>(a) & mask) | (reinterpret_cast<V2m>(b) & ~mask));
}
}  // namespace detail

/// \brief atan2 of two (y, x) pairs: out[i] = atan2(y[i], x[i]) in [−π, π], as std::atan2 for finite
///        arguments (atan2(±0, +0) = ±0, atan2(±0, −0) = ±π), within 5e-16 rad of it; NaN for NaN.
///        For t = min/max(|x|, |y|) ∈ [0, 1] and k = round(16·t): atan t = atan(k/16) + atan u with
///        u = (t − k/16)/(1 + t·k/16), |u| ≤ 1/32, and atan u by its Taylor series to u⁹ (next term
///        below 3e-18). Branch-free: the two lanes, and any number of calls, overlap in the pipeline.
inline void fastAtan2x2(const double* y, const double* x, double* out) noexcept {
  using core::kHalfPi;
  using core::kPi;
  using detail::select;
  using detail::V2d;
  using detail::V2m;
  constexpr double kRound = 6755399441055744.0;  // 1.5·2⁵²: (v + kRound) − kRound rounds v to an integer
  const V2m sign = {INT64_MIN, INT64_MIN};
  const V2d vy = {y[0], y[1]}, vx = {x[0], x[1]};
  const V2d ax = reinterpret_cast<V2d>(reinterpret_cast<V2m>(vx) & ~sign);
  const V2d ay = reinterpret_cast<V2d>(reinterpret_cast<V2m>(vy) & ~sign);
  const V2m swap = ay > ax;
  const V2d num = select(swap, ax, ay), den = select(swap, ay, ax);
  const V2d one = {1.0, 1.0};
  const V2d t = num / select(den == 0.0, one, den);  // atan2(±0, ±0): t = 0
  const V2d shifted = t * 16.0 + kRound;             // k = round(16·t) ∈ {0, …, 16} in the low bits
  const V2d c = (shifted - kRound) * (1.0 / 16.0);
  const V2d u = (t - c) / (one + t * c);
  const V2d u2 = u * u;
  const V2d poly = u * (one + u2 * (-1.0 / 3 + u2 * (1.0 / 5 + u2 * (-1.0 / 7 + u2 * (1.0 / 9)))));
  const V2m k = reinterpret_cast<V2m>(shifted) & 31;  // in the table even for NaN input (NaN out)
  const V2d table = {detail::kAtanTable[k[0]], detail::kAtanTable[k[1]]};
  V2d a = table + poly;
  a = select(swap, kHalfPi - a, a);
  a = select(reinterpret_cast<V2m>(vx) >> 63, kPi - a, a);  // x negative (also −0)
  const V2d r = reinterpret_cast<V2d>((reinterpret_cast<V2m>(a) & ~sign) | (reinterpret_cast<V2m>(vy) & sign));
  out[0] = r[0];
  out[1] = r[1];
}

/// \brief An angle in (−π, π] without data-dependent branches: a − 2π·round(a/2π), rounding by the
///        1.5·2⁵² trick (exact for |a| < 2⁵³ rad in the default rounding mode), the rare −π moved to π.
inline double wrapAngle(double a) noexcept {
  using core::kPi;
  using core::kTwoPi;
  constexpr double kRound = 6755399441055744.0;  // 1.5·2⁵²
  const double k = (a * (1.0 / kTwoPi) + kRound) - kRound;
  const double r = a - kTwoPi * k;
  return r <= -kPi ? r + kTwoPi : r;
}

}  // namespace kuka_kdl::ik
