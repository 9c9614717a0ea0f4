/// \file
/// \brief Private (src/ik only): the solver's two steps after the kernel, on the eight branches of a target
///        at once with AVX2 (src/ik/simd/branches_avx2.cpp, built with -mavx2 and run only on CPUs that have
///        it): describing them (limits and 2π variants, Turn, Status: ChainIkSolverPos_Analytic::describe)
///        and choosing the one nearest to a seed (ChainIkSolverPos_Analytic::nearest). The same operations
///        as those, lane by lane: bit-identical results. The batch uses them at its level avx2.
#pragma once

#include <cstddef>

namespace kuka_kdl::ik::detail {

/// \brief The byte layouts the AVX2 file reads (ik::Branch) and writes (ik::IkSolution) without including
///        their headers (Eigen and KDL inline code compiled with -mavx2 could be bound by the baseline code);
///        chainiksolverpos_analytic.cpp static_asserts them against the real types.
namespace layout {
inline constexpr std::size_t kBranchSize = 64, kBranchQ = 0, kBranchValid = 48, kBranchOverhead = 49,
                             kBranchSingular = 52, kBranchFree = 56;
inline constexpr std::size_t kSolutionSize = 64, kSolutionQ = 0, kSolutionValid = 48, kSolutionInLimits = 49,
                             kSolutionBranch = 50, kSolutionStatus = 51, kSolutionTurn = 52, kSolutionSingular = 56,
                             kSolutionFree = 60;
}  // namespace layout

/// \brief What the two steps need of a solver: its joint limits (±infinity for none), which joints need the
///        2π-variant search in describe (a range beyond ±π on one side only), the stretched A3 (Status
///        bit 1), the axis speeds and the metric (DistanceMetric as an int: 0 l2, 1 max_abs, 2 time).
struct BranchLimits {
  const double* q_min;
  const double* q_max;
  const bool* wraps;
  double q3_stretched;
  const double* v_max;
  int metric;
};

/// \brief Every field of the eight IkSolutions at \p solutions (IkSolutionSet::solutions) from the eight
///        Branches at \p branches, as describe() writes them branch by branch.
void describeBranchesAvx2(const BranchLimits& limits, const unsigned char* branches, unsigned char* solutions) noexcept;

/// \brief nearest() of the eight Branches at \p branches for the seed \p seed (6 values), none of them with
///        an aligned wrist: the valid branch whose every joint has a 2π variant inside the limits with the
///        smallest cost (the lowest index among equal costs), its joint values into \p q and its cost into
///        \p cost. \return its index, or -1 if no branch qualifies.
int nearestBranchAvx2(const BranchLimits& limits, const unsigned char* branches, const double* seed, double* q,
                      double* cost) noexcept;

}  // namespace kuka_kdl::ik::detail
