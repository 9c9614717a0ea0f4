// The 2-lane batch kernels (opw_batch_lanes.hpp, opw_fused_lanes.hpp): SSE2 on x86-64 (the baseline), NEON
// on arm64, GCC's generic vectors elsewhere.
#define KUKA_KDL_LANES_IMPLEMENTATION 1
#include "opw_fused_lanes.hpp"

namespace kuka_kdl::ik::detail {

namespace {
using V2 = double __attribute__((vector_size(16)));
}  // namespace

std::size_t opwLanes2(const LaneModel& m, const double* frames, std::size_t n, unsigned char* out, int* counts,
                      std::uint32_t* rare) noexcept {
  return solveLanes<V2>(m, frames, n, out, counts, rare);
}

std::size_t opwFused2(const LaneModel& m, const LaneLimits& lim, const LaneInput& in, const LaneOutput& out,
                      std::size_t begin, std::size_t end, std::uint32_t* rare) noexcept {
  return fusedEntry<V2>(m, lim, in, out, begin, end, rare);
}

}  // namespace kuka_kdl::ik::detail
