/// \file
/// \brief KUKA controller conventions: Cartesian poses as X, Y, Z (mm) and A, B, C (deg).
#pragma once

#include <kdl/frames.hpp>

namespace kuka_kdl::conventions {

/// \brief A KRL FRAME/POS: X, Y, Z in mm; A, B, C in degrees with R = Rz(A)·Ry(B)·Rx(C).
/// \note A and C in (−180, 180], B in [−90, 90]. At B = ±90 (gimbal lock) A is set to 0 and C
///       carries the whole rotation about the remaining axis.
struct KukaXyzAbc {
  double x = 0, y = 0, z = 0;  ///< mm
  double a = 0, b = 0, c = 0;  ///< deg
};

/// \brief The KUKA representation of \p frame (metres -> millimetres). A rotation with a NaN or infinite
///        entry gives NaN A, B and C (as fromKukaXyzAbc gives a NaN frame for NaN angles); X, Y, Z are the
///        position's, whatever it holds.
KukaXyzAbc toKukaXyzAbc(const KDL::Frame& frame) noexcept;

/// \brief The frame of a KUKA X, Y, Z, A, B, C.
KDL::Frame fromKukaXyzAbc(const KukaXyzAbc& pose) noexcept;

}  // namespace kuka_kdl::conventions
