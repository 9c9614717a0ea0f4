// The 4-lane batch kernels (opw_batch_lanes.hpp, opw_fused_lanes.hpp), built with -mavx2 -mno-fma
// (CMakeLists.txt) and run only on CPUs with AVX2 (opw_batch_dispatch.cpp). Its external symbols are
// opwLanes4 and opwFused4: everything else it compiles is local (tools/scripts/check_avx2_object.sh checks
// the object), so the linker cannot pick an AVX2 copy of a shared inline function for the baseline code.
#define KUKA_KDL_LANES_IMPLEMENTATION 1
#include "opw_fused_lanes.hpp"

namespace kuka_kdl::ik::detail {

namespace {
using V4 = double __attribute__((vector_size(32)));
}  // namespace

std::size_t opwLanes4(const LaneModel& m, const double* frames, std::size_t n, unsigned char* out, int* counts,
                      std::uint32_t* rare) noexcept {
  return solveLanes<V4>(m, frames, n, out, counts, rare);
}

std::size_t opwFused4(const LaneModel& m, const LaneLimits& lim, const LaneInput& in, const LaneOutput& out,
                      std::size_t begin, std::size_t end, std::uint32_t* rare) noexcept {
  return fusedEntry<V4>(m, lim, in, out, begin, end, rare);
}

}  // namespace kuka_kdl::ik::detail
