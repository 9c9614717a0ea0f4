/// \file
/// \brief Unit mistakes caught: joint values more than a turn outside the URDF limits (degrees typed as
///        radians?) and Cartesian targets farther from the base than twice the arm's reach (millimetres
///        typed as metres?). The check returns hints; the CLI prints them, Python warns with them.
///
/// Namespace kuka_kdl::model. The library never prints: a caller shows UnitHint::message its own way.
#pragma once

#include <kuka_kdl/model/robot_model.hpp>

#include <kdl/frames.hpp>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace kuka_kdl::model {

/// \brief One likely unit mistake in a caller's input.
struct UnitHint {
  enum class Kind {
    joint_beyond_limits,  ///< a revolute joint's value more than a turn (2π rad) outside its limits
    target_beyond_reach,  ///< a target origin farther from the base than twice the arm's reach
  };
  Kind kind = Kind::joint_beyond_limits;
  std::size_t joint = 0;  ///< joint_beyond_limits: the joint's index in chain order
  std::string name;       ///< joint_beyond_limits: the joint's name; else empty
  double value = 0;       ///< the joint value (rad), or the target's distance from the base (m)
  double bound = 0;       ///< the limit exceeded (rad), or twice the reach (m)
  /// What is wrong and the likely cause, e.g. "joint 'a2' = 90 rad (5156.62 deg) is more than a turn
  /// outside its limits [-2.70526, 0.610865] rad: degrees given as radians?", or "the target is 1500 m
  /// from the base, farther than twice the arm's reach (2 x 2.4 m): millimetres given as metres?".
  std::string message;
};

/// \brief The check of one chain's inputs: its limits and its reach, measured once.
///
/// The reach is an upper bound of the distance of the tip origin from the base origin: the sum over the
/// segments of the largest distance of each one's tip frame origin from its root frame's (for a revolute
/// joint with origin o, |o| + |f_tip.p − o|: the sum of the link lengths for a URDF chain; for a
/// prismatic one that plus the largest |limit|; infinite for a prismatic joint without limits, and then
/// no target is ever flagged). Only revolute joints with
/// position limits are checked (continuous joints have none; a prismatic joint's value is a length).
/// Values that are not finite are never flagged (NaN and Inf are not unit mistakes).
class UnitCheck {
 public:
  explicit UnitCheck(const KinematicChain& chain);

  /// The hints for \p q (chain.dof() values, rad): one per joint beyond its limits by more than a turn.
  std::vector<UnitHint> joints(const double* q) const;
  /// Whether no joint of \p q is beyond its limits by more than a turn (joints(q) empty), without a message.
  bool jointsPlausible(const double* q) const noexcept;

  /// The hint for a target (the tip frame in the chain's base frame), if it is beyond twice the reach.
  std::optional<UnitHint> target(const KDL::Frame& target) const;
  /// Whether \p p (a target origin in the base frame, m) is within twice the reach (no target() hint).
  bool targetPlausible(const KDL::Vector& p) const noexcept;

  double reach() const noexcept { return reach_; }  ///< the reach bound (m)
  unsigned dof() const noexcept { return static_cast<unsigned>(lo_.size()); }

 private:
  std::vector<std::string> names_;
  std::vector<double> lo_, hi_;  ///< the bounds beyond which a value is flagged: limit ∓ 2π (±inf: none)
  std::vector<double> limit_lo_, limit_hi_;
  double reach_ = 0;
};

}  // namespace kuka_kdl::model
