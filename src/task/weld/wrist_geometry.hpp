/// \file
/// \brief Private (src/task/weld only): the wrist-centre geometry of the weld job's Cartesian margins, shared by
///        the path evaluation (weld_evaluate.cpp) and the placement search's early rejection
///        (placement_search.cpp), so that both measure with the same operations.
#pragma once

#include <kuka_kdl/core/conversions.hpp>
#include <kuka_kdl/core/norm.hpp>
#include <kuka_kdl/ik/opw_model.hpp>

#include <kdl/frames.hpp>

#include <cmath>

namespace kuka_kdl::task::detail {

/// The wrist centre of the canonical flange of an OPW model, and the A2 axis' point at θ1.
class WristGeometry {
 public:
  explicit WristGeometry(const ik::OpwModel& m)
      : m_(m),
        base_inv_(core::toKdl(m.baseInverse())),
        tool_inv_(core::toKdl(m.toolInverse())),
        length_(m.g.c2 + m.forearmLength()) {}

  /// The wrist centre for the TCP frame \p tcp (in base_link), in the canonical base frame.
  KDL::Vector wristCentre(const KDL::Frame& tcp) const {
    const KDL::Frame flange = base_inv_ * tcp * tool_inv_;  // canonical flange
    return flange.p - flange.M.UnitX() * m_.g.c4;
  }
  /// Its distance from the A1 axis.
  static double axisDistance(const KDL::Vector& wc) { return std::hypot(wc.x(), wc.y()); }
  /// Its distance from the A2 axis' point at chain A1 = \p q1, over the arm's length (c2 + forearm).
  double reachRatio(const KDL::Vector& wc, double q1) const {
    const double th1 = m_.sign[0] * q1 + m_.offset[0];
    const KDL::Vector a2(m_.g.a1 * std::cos(th1) - m_.g.b * std::sin(th1),
                         m_.g.a1 * std::sin(th1) + m_.g.b * std::cos(th1), m_.g.c1);
    return core::norm(wc - a2) / length_;
  }
  const ik::OpwModel& model() const { return m_; }

 private:
  const ik::OpwModel& m_;
  KDL::Frame base_inv_, tool_inv_;
  double length_;
};

}  // namespace kuka_kdl::task::detail
