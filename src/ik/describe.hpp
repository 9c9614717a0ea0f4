/// \file
/// \brief Private (src/ik only): the step after the kernel that turns the eight branches of a target into
///        IkSolutions (limits and 2π variants, Turn, Status), as ChainIkSolverPos_Analytic::describe does
///        one branch at a time; here for all eight at once on AVX2 (src/ik/describe_avx2.cpp, the one
///        other file built with -mavx2, run only on CPUs that have it). The batch uses it at its AVX2 level.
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
                             kSolutionBranch = 50, kSolutionStatus = 51, kSolutionTurn = 52,
                             kSolutionSingular = 56, kSolutionFree = 60;
}  // namespace layout

/// \brief What describing needs of a solver: its joint limits (±infinity for none), which joints need the
///        2π-variant search (a range beyond ±π on one side only), and the stretched A3 (Status bit 1).
struct DescribeLimits {
  const double* q_min;
  const double* q_max;
  const bool* wraps;
  double q3_stretched;
};

/// \brief Every field of the eight IkSolutions at \p solutions (IkSolutionSet::solutions) from the eight
///        Branches at \p branches, exactly as describe() writes them branch by branch (the same operations,
///        lane by lane: bit-identical). Only in builds with KUKA_KDL_HAVE_AVX2_KERNEL, and only on CPUs with
///        AVX2 (the batch's level avx2, which effectiveSimdLevel grants only then).
void describeBranchesAvx2(const DescribeLimits& limits, const unsigned char* branches,
                          unsigned char* solutions) noexcept;

}  // namespace kuka_kdl::ik::detail
