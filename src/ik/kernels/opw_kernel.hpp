/// \file
/// \brief Private (src/ik only): closed-form inverse kinematics of the OPW model: all eight branches,
///        noexcept, no allocation, no NaN. Derived for kuka_kdl from the canonical model of
///        kuka_kdl/ik/opw_model.hpp. Also the branch type and the model form all three kernels share.
#pragma once

#include <kuka_kdl/core/constants.hpp>
#include <kuka_kdl/ik/ik_solution.hpp>
#include <kuka_kdl/ik/options.hpp>
#include <kuka_kdl/ik/opw_model.hpp>

#include <array>
#include <cstdint>

namespace kuka_kdl::ik {

/// \brief One branch of a closed form.
struct Branch {
  std::array<double, 6> q{};  ///< chain joint values, each in (−π, π]; all zero if !valid
  bool valid = false;         ///< this branch reaches the target
  bool overhead = false;      ///< wrist centre at negative x in the A1 frame (KUKA Status bit 0)
  unsigned singular = 0;      ///< Singularity bits of this branch (exact or within the warning band)
  /// Singularity bits of the joints the closed form leaves undetermined here, whose value came from the
  /// seed: kShoulderSingular = A1 (the wrist centre on the A1 axis, within 1e-12 of the arm's size),
  /// kWristSingular = A4 (|sin θ5| < 1e-12: only A4 ± A6 is determined, A6 follows A4). The solver
  /// then chooses them (ChainIkSolverPos_Analytic: inside the limits, nearest to the seed).
  unsigned free = 0;
};

/// \brief The eight branches in the fixed order of IkSolutionSet (index = 4·shoulder + 2·elbow + wrist).
using Branches = std::array<Branch, 8>;

/// \brief Both wrists of one arm solution into their slots 4·\p shoulder + 2·\p elbow (+ 1) of \p out:
///        \p th holds θ1…θ6 in the canonical form with θ5 >= 0; the other wrist is θ4 + π, −θ5, θ6 + π.
///        \p joint(i, θ) is joint i's chain value of canonical angle θ. The one branch emission of the
///        Paul and quadratic kernels; the OPW kernel forms the other wrist from the first one's chain
///        values instead (its SIMD lanes repeat those operations bit for bit).
template <class JointOf>
inline void emitWristPair(Branches& out, int shoulder, int elbow, const double (&th)[6], const JointOf& joint,
                          bool overhead, unsigned singular, unsigned free) noexcept {
  for (int wr = 0; wr < 2; ++wr) {
    Branch& b = out[static_cast<std::size_t>(4 * shoulder + 2 * elbow + wr)];
    const double w[6] = {
        th[0], th[1], th[2], wr ? th[3] + core::kPi : th[3], wr ? -th[4] : th[4], wr ? th[5] + core::kPi : th[5]};
    for (int i = 0; i < 6; ++i) b.q[static_cast<std::size_t>(i)] = joint(i, w[i]);
    b.valid = true;
    b.overhead = overhead;
    b.singular = singular;
    b.free = free;
  }
}

/// \brief An OpwModel with what the kernels derive from it, computed once when a solver is built (the
///        public OpwModel holds only parameters, so a user cannot make these inconsistent).
struct KernelModel {
  OpwGeometry g;
  std::array<double, 6> sign{1, 1, 1, 1, 1, 1};
  std::array<double, 6> offset{0, 0, 0, 0, 0, 0};
  Eigen::Isometry3d base_inv = Eigen::Isometry3d::Identity();  ///< base⁻¹
  Eigen::Isometry3d tool_inv = Eigen::Isometry3d::Identity();  ///< tool⁻¹
  bool base_is_identity = true;  ///< skip the product (the common case: base_link is the A1 base)
  double psi = 0;                ///< atan2(a2, c3): the forearm's offset angle
  double len3 = 0;               ///< √(c3² + a2²): A3 to the wrist centre
  double q3_stretched = 0;       ///< OpwModel::q3Stretched()

  KernelModel() = default;
  explicit KernelModel(const OpwModel& m);
};

/// \brief A target in the canonical frame of \p m: the flange rotation, the wrist centre, and the seed's
///        canonical θ1 and θ4 (the free joints at the shoulder and wrist singularities).
struct CanonicalTarget {
  Eigen::Matrix3d r;
  Eigen::Vector3d w;
  double seed1 = 0, seed4 = 0;
};
/// \return false for non-finite input.
bool canonicalTarget(const KernelModel& m, const Eigen::Isometry3d& tip, const double* seed,
                     CanonicalTarget& out) noexcept;

/// \brief The spherical wrist of the canonical model: given the canonical flange rotation \p fr and
///        (cos, sin) of θ1 and θ2+θ3, the wrist angles with θ5 >= 0 (the other wrist is θ4 + π, −θ5,
///        θ6 + π). \p seed4 (canonical θ4) is used when A4 and A6 are aligned.
/// \return kWristSingular if |sin θ5| < \p singular_tol, else 0. \p free (optional) is set to whether A4
///         was taken from \p seed4 (A4 and A6 exactly aligned).
unsigned opwWrist(const Eigen::Matrix3d& fr, double c1, double s1, double c23, double s23, double seed4,
                  double singular_tol, double* t4, double* t5, double* t6, bool* free = nullptr) noexcept;

/// \brief Solves for the chain tip frame \p tip (in the chain base frame). \p seed (6 chain joint
///        values, may be nullptr for zeros) picks A1 at a shoulder singularity and A4 at a wrist
///        singularity, where the closed form leaves them free.
/// \return number of valid branches (0: out of reach). Never produces NaN for finite input.
int opwSolve(const KernelModel& m, const Eigen::Isometry3d& tip, const double* seed, Branches& out,
             const Tolerances& tol = {}) noexcept;

}  // namespace kuka_kdl::ik
