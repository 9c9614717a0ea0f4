/// \file
/// \brief Private (src/ik only): the OPW kernel on several poses at once (SIMD lanes), with the results
///        of opwSolve for each pose, and the fused batch kernel after it (opw_fused_lanes.hpp: the solver's
///        steps on the lanes, into the caller's arrays). The vector code is one template compiled per
///        instruction set: 2 lanes with the x86-64 baseline (SSE2; NEON on arm64) in opw_batch_sse2.cpp,
///        4 lanes with -mavx2 in opw_batch_avx2.cpp, 8 lanes (the fused kernel only) with -mavx512f in
///        opw_batch_avx512.cpp, chosen at run time.
#pragma once

#include <kuka_kdl/ik/batch.hpp>
#include "../kernels/opw_kernel.hpp"
#include "branches_avx2.hpp"
#include "opw_fused_lanes.hpp"

#include <kdl/frames.hpp>

#include <cstddef>

namespace kuka_kdl::ik::detail {

/// \brief opwSolve for \p n poses: out[i] and counts[i] equal opwSolve(m, tips[i], seed_i, out[i], tol)
///        (same branches, flags and singularity bits; angles within 1e-12 rad, bit-identical where the
///        same operations run). Seed i is \p seeds + i·\p seed_stride (stride 0: one seed for all; \p seeds
///        nullptr: none). A pose the vector path does not treat (free joints taken from the seed, the
///        wrist centre at the A2 axis, any lane with non-finite values) is solved by opwSolve itself.
/// \param level scalar (opwSolve pose by pose), sse2 or avx2; lowered to what runs here (effectiveSimdLevel,
///        which also honours KUKA_KDL_SIMD).
void opwSolveBatch(SimdLevel level, const KernelModel& m, const KDL::Frame* tips, std::size_t n, const double* seeds,
                   std::size_t seed_stride, Branches* out, int* counts, const Tolerances& tol) noexcept;

/// \brief The fused batch kernel (opw_fused_lanes.hpp) of one solver, made once per batch: the kernel
///        model and the solver's limits and codes as plain numbers, and the level (sse2 or avx2) it runs at.
struct FusedPlan {
  LaneModel model;
  LaneLimits limits;
  SimdLevel level = SimdLevel::sse2;
};

/// \brief The plan for kernel model \p m, tolerances \p tol and the solver's \p limits at \p level.
/// \return false where the fused kernel does not run (level scalar after effectiveSimdLevel).
bool makeFusedPlan(const KernelModel& m, const Tolerances& tol, const BranchLimits& limits, SimdLevel level,
                   FusedPlan& plan) noexcept;

/// \brief Lets the plan's kernel solve aligned wrists (LaneLimits::free_split), where the solver's split of A4
///        and A6 can run in the lanes: with \p seed (one seed for every target, 6 values; nullptr: none), or,
///        where \p lane_seeds (one seed per target, or the nearest solution; \p seed unused), with each lane's
///        own (the lanes leave seeds beyond the distance scale 1 to the scalar solver). \p wrist_sigma is the
///        solver's dA6/dA4 at A5 = 0.
void planFreeWrist(FusedPlan& plan, const double* seed, bool lane_seeds, double wrist_sigma) noexcept;

/// \brief Targets [begin, end) through the fused kernel at the plan's level: every output of \p out written
///        as ChainIkSolverPos_Analytic's CartToJntAll or CartToJnt (with Status, Turn, branchOf) would, bit for
///        bit, except for the targets listed in \p rare (room for end − begin), which the caller solves with the
///        scalar solver (failed input checks, the kernel's rare poses, seeds beyond 2^498). \return their number.
std::size_t opwFusedBatch(const FusedPlan& plan, const LaneInput& in, const LaneOutput& out, std::size_t begin,
                          std::size_t end, std::uint32_t* rare) noexcept;

/// The lane count of \p level (1, 2, 4 or 8).
int simdLanes(SimdLevel level) noexcept;

/// Whether this build has the AVX2 kernel and this CPU (and OS) runs it; KUKA_KDL_SIMD does not change it.
bool cpuHasAvx2() noexcept;
/// The same for the AVX-512 (F and DQ) fused kernel.
bool cpuHasAvx512() noexcept;

}  // namespace kuka_kdl::ik::detail
