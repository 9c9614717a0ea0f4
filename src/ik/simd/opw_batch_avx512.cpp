// The 8-lane fused batch kernel (opw_fused_lanes.hpp), built with -mavx512f -mavx512dq and without FMA
// (CMakeLists.txt), run only on CPUs with AVX-512 F and DQ (opw_batch_dispatch.cpp). Its one external symbol
// is opwFused8: everything else it compiles is local (tools/scripts/check_avx2_object.sh checks the object).
#define KUKA_KDL_LANES_IMPLEMENTATION 1
#include "opw_fused_lanes.hpp"

namespace kuka_kdl::ik::detail {

namespace {
using V8 = double __attribute__((vector_size(64)));
}  // namespace

std::size_t opwFused8(const LaneModel& m, const LaneLimits& lim, const LaneInput& in, const LaneOutput& out,
                      std::size_t begin, std::size_t end, std::uint32_t* rare) noexcept {
  return fusedEntry<V8>(m, lim, in, out, begin, end, rare);
}

}  // namespace kuka_kdl::ik::detail
