/// \file
/// \brief A guard for the layout of kuka_kdl's public types that hold fixed-size Eigen members
///        (Eigen::Isometry3d, Matrix3d, Vector3d, ...): Eigen aligns them to 16 bytes on the x86-64
///        baseline the library is built for, and to 32 in a program compiled with AVX (-mavx,
///        -march=native), which would then read the library's structs (ik::OpwExtraction, ik::OpwModel,
///        ...) at other offsets, silently. Such a program fails here instead; build it with the library's
///        alignment, -DEIGEN_MAX_STATIC_ALIGN_BYTES=16 for the default build (docs/ik.md "Building with AVX").
#pragma once

#include <Eigen/Core>

namespace kuka_kdl::core {

/// The alignment (bytes) of Eigen's fixed-size types in the library's own build: KUKA_KDL_EIGEN_ALIGN,
/// which the CMake target kuka_kdl::kuka_kdl passes on; 16 (the x86-64 baseline build) without it.
#if defined(KUKA_KDL_EIGEN_ALIGN)
inline constexpr int kLibraryEigenAlignment = KUKA_KDL_EIGEN_ALIGN;
#else
inline constexpr int kLibraryEigenAlignment = 16;
#endif

#if defined(KUKA_KDL_EIGEN_ALIGN) || defined(__x86_64__) || defined(_M_X64)
static_assert(EIGEN_MAX_STATIC_ALIGN_BYTES == kLibraryEigenAlignment,
              "kuka_kdl's Eigen alignment differs from this translation unit's (built with AVX, or without "
              "it against a library built with it?): define EIGEN_MAX_STATIC_ALIGN_BYTES as the library was "
              "built (docs/ik.md \"Building with AVX\")");
#endif

}  // namespace kuka_kdl::core
