// Whether a chain's moving links have mass (massless.hpp).
#include <kuka_kdl/dynamics/massless.hpp>

#include <cstddef>
#include <vector>

namespace kuka_kdl::dynamics {

namespace {

constexpr std::size_t kNamed = 8;  // links named in the message; the rest are counted

std::string linkList(const std::vector<std::string>& names) {
  std::string s;
  for (std::size_t i = 0; i < names.size() && i < kNamed; ++i) s += (i ? ", " : "") + names[i];
  if (names.size() > kNamed) s += " and " + std::to_string(names.size() - kNamed) + " more";
  return s;
}

}  // namespace

std::string masslessWarning(const model::KinematicChain& chain) {
  std::vector<std::string> massless;  // links moved by a joint of their own, without mass
  std::size_t moved_by_joint = 0;
  double moving_mass = 0;  // every segment from the first movable joint on, fixed ones too
  bool moving = false;
  for (const KDL::Segment& s : chain.chain.segments) {
    const bool joint = s.getJoint().getType() != KDL::Joint::None;
    moving = moving || joint;
    if (!moving) continue;
    const double m = s.getInertia().getMass();
    if (m > 0) moving_mass += m;
    if (!joint) continue;
    ++moved_by_joint;
    if (!(m > 0)) massless.push_back(s.getName());
  }
  if (massless.empty()) return "";
  const std::string chain_text = "the chain " + chain.base + " -> " + chain.tip;
  if (!(moving_mass > 0))
    return "no link that a joint moves has mass in " + chain_text + " (" + std::to_string(moved_by_joint) +
           " links: " + linkList(massless) +
           "): a kinematics-only model, whose joint torques are zeros without gravity or inertia (only a payload's, "
           "if one is given); `kuka-kdl validate` reports it as inertia.kinematics_only";
  return std::to_string(massless.size()) + " of " + std::to_string(moved_by_joint) + " links that a joint moves in " +
         chain_text + " have no mass (" + linkList(massless) +
         "): the joint torques leave out their gravity and inertia; `kuka-kdl validate` reports each as "
         "inertia.massless_moving_link";
}

}  // namespace kuka_kdl::dynamics
