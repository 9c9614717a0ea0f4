/// \file
/// \brief Private (src/ik only): the OPW kernel on several poses at once (SIMD lanes), with the results
///        of opwSolve for each pose. The vector code is one template (opw_batch_lanes.hpp) compiled
///        twice: 2 lanes with the x86-64 baseline (SSE2; NEON on arm64) in opw_batch_sse2.cpp, and
///        4 lanes with -mavx2 in opw_batch_avx2.cpp, chosen at run time.
#pragma once

#include <kuka_kdl/ik/batch.hpp>
#include "../kernels/opw_kernel.hpp"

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

/// The lane count of \p level (1, 2 or 4).
int simdLanes(SimdLevel level) noexcept;

/// Whether this build has the AVX2 kernel and this CPU (and OS) runs it; KUKA_KDL_SIMD does not change it.
bool cpuHasAvx2() noexcept;

}  // namespace kuka_kdl::ik::detail
