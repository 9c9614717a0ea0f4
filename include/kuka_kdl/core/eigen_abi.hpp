/// \file
/// \brief A guard for the layout of kuka_kdl's public types that hold fixed-size Eigen members
///        (Eigen::Isometry3d, Matrix3d, Vector3d, ...): Eigen aligns them to 16 bytes on the x86-64
///        baseline the library is built for, and to 32 in a program compiled with AVX (-mavx,
///        -march=native), which would then read the library's structs (ik::OpwExtraction, ik::OpwModel,
///        ...) at other offsets, silently. Such a program fails here instead; build it with
///        -DEIGEN_MAX_STATIC_ALIGN_BYTES=16 (docs/ik.md "Building with AVX").
#pragma once

#include <Eigen/Core>

namespace kuka_kdl::core {

/// The alignment (bytes) of Eigen's fixed-size types in the library's own build on x86-64.
inline constexpr int kLibraryEigenAlignment = 16;

#if defined(__x86_64__) || defined(_M_X64)
static_assert(EIGEN_MAX_STATIC_ALIGN_BYTES == kLibraryEigenAlignment,
              "kuka_kdl is built for the x86-64 baseline (Eigen's fixed-size types aligned to 16 bytes); this "
              "translation unit aligns them differently (AVX?): define EIGEN_MAX_STATIC_ALIGN_BYTES=16 "
              "(docs/ik.md \"Building with AVX\")");
#endif

}  // namespace kuka_kdl::core
