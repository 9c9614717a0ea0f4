/// \file
/// \brief The Euclidean norm of a KDL::Vector, for measuring small errors and lengths (kuka_kdl::core).
///
/// KDL::Vector::Norm() (KDL 1.5.1) returns 0 whenever the largest component is x and is below
/// KDL::epsilon (1e-6), and KDL::Vector::Normalize() then sets the vector to (1, 0, 0): neither can
/// measure a sub-micrometre error or normalise a short vector. kuka_kdl measures with this instead.
#pragma once

#include <kdl/frames.hpp>

#include <cmath>

namespace kuka_kdl::core {

/// \brief |v|, without KDL's cut-off below 1e-6 and without overflow or underflow.
inline double norm(const KDL::Vector& v) noexcept {
  return std::hypot(v.x(), v.y(), v.z());
}

}  // namespace kuka_kdl::core
