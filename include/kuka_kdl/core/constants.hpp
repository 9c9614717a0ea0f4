/// \file
/// \brief The numbers every area shares: π and its parts, the degree, and the gravity the project's
///        dynamics use. One definition each (kuka_kdl::core); nothing else in the tree defines them.
#pragma once

#include <kdl/frames.hpp>

namespace kuka_kdl::core {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 6.28318530717958647692;
constexpr double kHalfPi = 1.57079632679489661923;
constexpr double kDeg = kPi / 180;  ///< one degree in radians: 90 * kDeg is π/2

/// Standard acceleration of free fall as both papers use it (m/s²), and the gravity vector of a robot
/// standing upright, in its base frame. Every RNE and Lagrange–Euler computation of the project uses it.
constexpr double kGravityAcceleration = 9.81;
inline KDL::Vector uprightGravity() {
  return KDL::Vector(0, 0, -kGravityAcceleration);
}

}  // namespace kuka_kdl::core
