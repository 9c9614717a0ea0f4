#include <kuka_kdl/model/unit_check.hpp>

#include <kuka_kdl/core/constants.hpp>
#include <kuka_kdl/core/format.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace kuka_kdl::model {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The largest distance of a segment's tip frame origin from its root frame's origin, over its joint's range.
double segmentReach(const KDL::Segment& s, const JointInfo* joint) {
  const KDL::Joint& j = s.getJoint();
  if (j.getType() == KDL::Joint::None) return s.getFrameToTip().p.Norm();
  // A revolute joint turns about its axis through its origin o: the tip is at o + R·(f_tip.p − o).
  const KDL::Vector o = j.JointOrigin();
  double r = o.Norm() + (s.getFrameToTip().p - o).Norm();
  const bool prismatic = j.getType() == KDL::Joint::TransAxis || j.getType() == KDL::Joint::TransX ||
                         j.getType() == KDL::Joint::TransY || j.getType() == KDL::Joint::TransZ;
  if (!prismatic) return r;
  if (!joint || !joint->limits.has_position_limits) return kInf;
  return r + std::max(std::abs(joint->limits.lower), std::abs(joint->limits.upper));
}

std::string rad(double v) {
  return core::general(v, 6) + " rad";
}

}  // namespace

UnitCheck::UnitCheck(const KinematicChain& chain) {
  const unsigned n = chain.dof();
  names_ = chain.jointNames();
  lo_.assign(n, -kInf);
  hi_.assign(n, kInf);
  limit_lo_.assign(n, -kInf);
  limit_hi_.assign(n, kInf);
  for (unsigned i = 0; i < n && i < chain.joints.size(); ++i) {
    const JointInfo& j = chain.joints[i];
    if (j.type != JointType::revolute || !j.limits.has_position_limits) continue;
    limit_lo_[i] = j.limits.lower;
    limit_hi_[i] = j.limits.upper;
    lo_[i] = j.limits.lower - core::kTwoPi;
    hi_[i] = j.limits.upper + core::kTwoPi;
  }
  unsigned k = 0;  // the movable joint of each segment, in chain order
  for (const KDL::Segment& s : chain.chain.segments) {
    const bool movable = s.getJoint().getType() != KDL::Joint::None;
    reach_ += segmentReach(s, movable && k < chain.joints.size() ? &chain.joints[k] : nullptr);
    k += movable;
  }
}

bool UnitCheck::jointsPlausible(const double* q) const noexcept {
  for (std::size_t i = 0; i < lo_.size(); ++i)
    if (std::isfinite(q[i]) && (q[i] < lo_[i] || q[i] > hi_[i])) return false;
  return true;
}

std::vector<UnitHint> UnitCheck::joints(const double* q) const {
  std::vector<UnitHint> hints;
  for (std::size_t i = 0; i < lo_.size(); ++i) {
    if (!std::isfinite(q[i]) || (q[i] >= lo_[i] && q[i] <= hi_[i])) continue;
    UnitHint h;
    h.kind = UnitHint::Kind::joint_beyond_limits;
    h.joint = i;
    h.name = names_[i];
    h.value = q[i];
    h.bound = q[i] < lo_[i] ? limit_lo_[i] : limit_hi_[i];
    const double deg = q[i] * 180 / core::kPi;  // beyond about 3e306 rad no double holds it: left out
    h.message = "joint '" + names_[i] + "' = " + rad(q[i]) +
                (std::isfinite(deg) ? " (" + core::general(deg, 6) + " deg)" : std::string()) +
                " is more than a turn outside its limits [" + core::general(limit_lo_[i], 6) + ", " +
                core::general(limit_hi_[i], 6) + "] rad: degrees given as radians?";
    hints.push_back(std::move(h));
  }
  return hints;
}

bool UnitCheck::targetPlausible(const KDL::Vector& p) const noexcept {
  const double d = p.Norm();
  return !std::isfinite(d) || d <= 2 * reach_;
}

std::optional<UnitHint> UnitCheck::target(const KDL::Frame& target) const {
  if (targetPlausible(target.p)) return std::nullopt;
  UnitHint h;
  h.kind = UnitHint::Kind::target_beyond_reach;
  h.value = target.p.Norm();
  h.bound = 2 * reach_;
  h.message = "the target is " + core::general(h.value, 6) +
              " m from the base, farther than twice the arm's reach (2 x " + core::general(reach_, 4) +
              " m): millimetres given as metres?";
  return h;
}

}  // namespace kuka_kdl::model
