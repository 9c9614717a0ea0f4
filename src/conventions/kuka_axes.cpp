#include <kuka_kdl/conventions/kuka_axes.hpp>

#include <kuka_kdl/core/format.hpp>

#include <cmath>

namespace kuka_kdl::conventions {

namespace {

std::string vectorText(const KDL::Vector& v) {
  const auto n = [](double x) { return core::general(std::abs(x) < 5e-7 ? 0.0 : x, 3); };
  return "(" + n(v.x()) + ", " + n(v.y()) + ", " + n(v.z()) + ")";
}

}  // namespace

std::string kukaAxisProblem(const KDL::Chain& chain) {
  static const KDL::Vector kAxes[6] = {{0, 0, -1}, {0, 1, 0}, {0, 1, 0}, {-1, 0, 0}, {0, 1, 0}, {-1, 0, 0}};
  if (chain.getNrOfJoints() != 6)
    return "the chain has " + std::to_string(chain.getNrOfJoints()) + " joints, a KUKA arm 6";
  KDL::Frame f = KDL::Frame::Identity();
  unsigned j = 0;
  for (const KDL::Segment& s : chain.segments) {
    const KDL::Joint& joint = s.getJoint();
    if (joint.getType() != KDL::Joint::None) {
      if (joint.getType() == KDL::Joint::TransAxis || joint.getType() == KDL::Joint::TransX ||
          joint.getType() == KDL::Joint::TransY || joint.getType() == KDL::Joint::TransZ)
        return "joint '" + joint.getName() + "' is prismatic; KUKA's A" + std::to_string(j + 1) + " is revolute";
      const KDL::Vector axis = f.M * joint.JointAxis();
      if ((axis - kAxes[j]).Norm() > 1e-6)
        return "joint '" + joint.getName() + "' turns about " + vectorText(axis) + " in the zero pose, KUKA's A" +
               std::to_string(j + 1) + " about " + vectorText(kAxes[j]);
      ++j;
    }
    f = f * s.getFrameToTip();  // the zero pose (not pose(0): its cache is not thread-safe)
  }
  return "";
}

}  // namespace kuka_kdl::conventions
