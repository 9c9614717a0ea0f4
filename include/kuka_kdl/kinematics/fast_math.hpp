/// \file
/// \brief Small math kernels for the closed forms: a table-reduced atan2 (the same result as
///        std::atan2 to within 4e-16 rad for finite input, about twice as fast: no libm call) and an
///        angle wrap. No state, noexcept.
#pragma once

#include <cmath>

namespace kuka_kdl::kinematics {

namespace detail {
/// atan(c_k) at the centres c_k = (k + ½)/16 of sixteen intervals of [0, 1] (the doubles nearest the
/// exact values; the test FastMath.TableIsAtan checks them against std::atan).
inline constexpr double kAtanTable[16] = {
    0.031239833430268277, 0.09347678115858947, 0.15499674192394097, 0.21535769969773805,
    0.2741674511196588,   0.3310960767041321,  0.38588266939807375, 0.43833655985795783,
    0.48833395105640554,  0.5358112379604637,  0.5807563535676704,  0.6231993299340659,
    0.6632029927060933,   0.7008544078844502,  0.7362574289814281,  0.7695264804056583};
}  // namespace detail

/// \brief atan2(y, x) in [−π, π], as std::atan2 for finite arguments (atan2(0, 0) = 0,
///        atan2(±0, x < 0) = ±π). For t = min/max(|x|, |y|) ∈ [0, 1]: atan t = atan c_k + atan u with
///        u = (t − c_k)/(1 + t·c_k), |u| < 1/32, and atan u by its Taylor series to u⁹ (next term < 3e-18).
inline double fastAtan2(double y, double x) noexcept {
  constexpr double kPi = 3.14159265358979323846, kHalfPi = 1.57079632679489661923;
  const double ax = std::abs(x), ay = std::abs(y);
  const double num = ax < ay ? ax : ay, den = ax < ay ? ay : ax;  // minsd / maxsd, no branch
  if (den == 0) return std::signbit(x) ? std::copysign(kPi, y) : std::copysign(0.0, y);
  const double t = num / den;
  const int k = static_cast<int>(t * 15.999999999999998);  // t = 1 falls in the last interval
  const double c = (k + 0.5) * (1.0 / 16.0);
  const double u = (t - c) / (1.0 + t * c);
  const double u2 = u * u;
  const double poly = u * (1.0 + u2 * (-1.0 / 3 + u2 * (1.0 / 5 + u2 * (-1.0 / 7 + u2 * (1.0 / 9)))));
  double a = detail::kAtanTable[k] + poly;
  a = ax < ay ? kHalfPi - a : a;
  a = std::signbit(x) ? kPi - a : a;
  return std::copysign(a, y);
}

/// \brief An angle in (−π, π] without data-dependent branches: a − 2π·round(a/2π), rounding by the
///        1.5·2⁵² trick (exact for |a| < 2⁵³ rad in the default rounding mode), the rare −π moved to π.
inline double wrapAngle(double a) noexcept {
  constexpr double kTwoPi = 6.28318530717958647692, kPi = 3.14159265358979323846;
  constexpr double kRound = 6755399441055744.0;  // 1.5·2⁵²
  const double k = (a * (1.0 / kTwoPi) + kRound) - kRound;
  const double r = a - kTwoPi * k;
  return r <= -kPi ? r + kTwoPi : r;
}

}  // namespace kuka_kdl::kinematics
