/// \file
/// \brief Inverse-kinematics results shared by kuka_kdl's analytic solvers: every branch in a fixed
///        order with its KUKA Status and Turn, and the metrics that pick one for a seed.
#pragma once

#include <kdl/frames.hpp>

#include <array>
#include <cmath>
#include <cstdint>

namespace kuka_kdl::ik {

/// \brief Singularity bits of a solution (IkSolution::singular, ::free; also the low bits of the solvers'
///        warning codes W_SINGULAR + bits).
enum Singularity : unsigned {
  kWristSingular = 1,     ///< |sin θ5| below the tolerance: A4 and A6 are aligned
  kShoulderSingular = 2,  ///< the wrist centre is on the A1 axis (b = 0): A1 is free
  kElbowSingular = 4,     ///< the arm is fully stretched or folded: the two elbow branches meet
};

/// \brief How CartToJnt measures the distance from the seed.
enum class DistanceMetric {
  l2,       ///< Σ (q_i − seed_i)²
  max_abs,  ///< max |q_i − seed_i|: holds the branch, never trades one large move for small ones
  time,     ///< max |q_i − seed_i| / v_max,i: the synchronous PTP time at full axis speed
};

/// \brief One inverse-kinematics branch.
struct IkSolution {
  std::array<double, 6> q{};  ///< rad, chain joint order; all zero when !valid
  bool valid = false;         ///< the branch reaches the target
  bool in_limits = false;     ///< q (or the 2π variant stored in q) is inside every joint limit
  std::uint8_t branch = 0;    ///< 4·shoulder + 2·elbow + wrist (fixed order, see IkSolutionSet)
  std::uint8_t status = 0;    ///< KUKA Status S (docs/kuka_data.md §3)
  std::uint8_t turn = 0;      ///< KUKA Turn T: bit i set when axis i+1 is negative
  unsigned singular = 0;      ///< Singularity bits of this branch
  unsigned free = 0;          ///< Singularity bits of the joints chosen by the free-joint rule (A1, A4/A6)
};

/// \brief The 2π variant value + 2πk inside [\p lower, \p upper] nearest to \p reference (a value within
///        1e-12 rad outside a limit counts as on it and is clamped onto it; ±infinity: no limit). The
///        analytic solvers' CartToJnt picks each joint with it; use it to continue a motion on a branch.
/// \return false (and \p out unchanged) if no variant is inside.
bool nearestVariant(double value, double reference, double lower, double upper, double* out) noexcept;

/// \brief How far a rotation is from a proper one: the largest element of |RᵀR − I| and det R. The
///        analytic solvers accept a target when the error is within Tolerances::target (1e-6) and
///        det > 0 (a mirror has det −1); a non-finite R fails that test (error Inf or det NaN).
struct RotationCheck {
  double orthonormality_error = 0;
  double det = 0;
};
inline RotationCheck checkRotation(const KDL::Rotation& r) noexcept {
  RotationCheck c;  // columns orthonormal (RᵀR = I), and a right-handed triple
  for (int i = 0; i < 3; ++i)
    for (int k = i; k < 3; ++k) {
      const double e = std::abs(r(0, i) * r(0, k) + r(1, i) * r(1, k) + r(2, i) * r(2, k) - (i == k ? 1.0 : 0.0));
      // NaN (0·Inf, Inf − Inf) and Inf stick: a later finite error must not replace them.
      if (e > c.orthonormality_error || e != e) c.orthonormality_error = e;
    }
  c.det = r(0, 0) * (r(1, 1) * r(2, 2) - r(1, 2) * r(2, 1)) - r(0, 1) * (r(1, 0) * r(2, 2) - r(1, 2) * r(2, 0)) +
          r(0, 2) * (r(1, 0) * r(2, 1) - r(1, 1) * r(2, 0));
  return c;
}

/// \brief All eight branches of an analytic solver, in their fixed order: index = 4·shoulder + 2·elbow +
///        wrist, with shoulder 0 = wrist centre in front of A1 (KUKA Status bit 0 clear), elbow 0 = A3
///        below its stretched value (Status bit 1 clear), wrist 0 = canonical θ5 ≥ 0. Status bit 1 is
///        KUKA's comparison of the A3 value with the stretched angle; it equals the elbow index while
///        |A3 − stretched| < π, which the A3 range of the KUKA arms guarantees (near the fully folded
///        arm, outside it, the two may differ).
struct IkSolutionSet {
  std::array<IkSolution, 8> solutions{};
  int valid_count = 0;      ///< branches that reach the target
  int in_limits_count = 0;  ///< of those, inside the limits
};

}  // namespace kuka_kdl::ik
