// Private to src/task/weld: small helpers the weld job's stages share.
#pragma once

#include <kdl/frames.hpp>

#include <cmath>
#include <functional>
#include <string>

namespace kuka_kdl::task::detail {

constexpr double kNoMotion = 1e-9;  // m, rad: below this a move is no move

inline std::string stopName(int index) {
  return index == 0 ? "HOME" : "point " + std::to_string(index);
}

// The angle of the rotation from a to b, exact for all angles (KDL's GetRotAngle returns 0 below 1e-6 rad).
inline double rotationAngle(const KDL::Rotation& a, const KDL::Rotation& b) {
  const KDL::Rotation r = a.Inverse() * b;
  const double c = (r(0, 0) + r(1, 1) + r(2, 2) - 1) / 2;
  const double s =
      0.5 * std::sqrt(std::pow(r(2, 1) - r(1, 2), 2) + std::pow(r(0, 2) - r(2, 0), 2) + std::pow(r(1, 0) - r(0, 1), 2));
  return std::atan2(s, c);
}

// "x= y= z= (m) a= b= c= (deg)", each at most once, into \p out (KUKA's A about z, B about y, C about x); the
// names other than those are \p extra's (e.g. "frame" of an object line: \p extra returns false for a name
// it does not know; \p extra_names names them in the message, e.g. " or frame="). The problem, or "".
std::string readCellPose(const std::string& text, KDL::Frame& out,
                         const std::function<bool(const std::string& key, const std::string& value)>& extra = {},
                         const std::string& extra_names = "");

}  // namespace kuka_kdl::task::detail
