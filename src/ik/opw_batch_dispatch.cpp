// The batch kernel's run-time choice of instruction set (the SIMD levels are being written: issue 14;
// until then every level runs the one-pose kernel).
#include "opw_batch.hpp"

#include <kuka_kdl/core/conversions.hpp>

namespace kuka_kdl::ik {

SimdLevel detectedSimdLevel() noexcept {
  return SimdLevel::scalar;
}

SimdLevel effectiveSimdLevel(SimdLevel level) noexcept {
  return level == SimdLevel::automatic ? detectedSimdLevel() : SimdLevel::scalar;
}

const char* simdLevelName(SimdLevel level) noexcept {
  switch (level) {
    case SimdLevel::automatic:
      return "automatic";
    case SimdLevel::scalar:
      return "scalar";
    case SimdLevel::sse2:
      return "sse2";
    case SimdLevel::avx2:
      return "avx2";
  }
  return "scalar";
}

namespace detail {

int simdLanes(SimdLevel level) noexcept {
  return level == SimdLevel::avx2 ? 4 : level == SimdLevel::sse2 ? 2 : 1;
}

bool cpuHasAvx2() noexcept {
  return false;
}

void opwSolveBatch(SimdLevel, const KernelModel& m, const KDL::Frame* tips, std::size_t n, const double* seeds,
                   std::size_t seed_stride, Branches* out, int* counts, const Tolerances& tol) noexcept {
  for (std::size_t i = 0; i < n; ++i)
    counts[i] = opwSolve(m, core::toEigen(tips[i]), seeds ? seeds + i * seed_stride : nullptr, out[i], tol);
}

}  // namespace detail
}  // namespace kuka_kdl::ik
