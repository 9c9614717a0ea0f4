/// \file
/// \brief Inverse dynamics of a chain of revolute joints without allocation: the recursive Newton–Euler
///        algorithm of KDL::ChainIdSolver_RNE (no external wrenches) on segment data prepared once.
///        The fixed segments are folded into the moving body before them (their inertia) and into the
///        transform to the next joint, so a 6R chain with a base, a flange and a payload is six bodies.
///        The torques agree with KDL's to rounding (tests/dynamics/test_revolute_rne.cpp: within 1e-9
///        relative on random states of both shipped models with a payload); they are not bit-identical
///        to KDL's, so a caller that needs KDL's exact numbers uses them only to decide what is clearly
///        on one side of a limit (task::searchPlacement).
#pragma once

#include <kdl/chain.hpp>
#include <kdl/frames.hpp>

#include <vector>

namespace kuka_kdl::dynamics {

class RevoluteRne {
 public:
  /// \brief Prepares \p chain for gravity \p gravity (in the chain's base frame, as for
  ///        KDL::ChainIdSolver_RNE). A chain with a joint that is not a rotation about an axis (a prismatic
  ///        joint, or a scale or offset other than 1 and 0) is not supported: ok() is false and
  ///        torques() gives nothing.
  RevoluteRne(const KDL::Chain& chain, const KDL::Vector& gravity);

  bool ok() const noexcept { return ok_; }
  /// The number of joints (the length of the arrays of torques()).
  unsigned joints() const noexcept { return static_cast<unsigned>(bodies_.size()); }

  /// \brief The joint torques \p tau for positions \p q, velocities \p qd and accelerations \p qdd
  ///        (joints() values each), as KDL::ChainIdSolver_RNE::CartToJnt with zero external wrenches
  ///        (the joints' rotor inertia included). No allocation; at most kMaxJoints joints. Thread-safe.
  void torques(const double* q, const double* qd, const double* qdd, double* tau) const noexcept;

  static constexpr unsigned kMaxJoints = 16;

 private:
  struct Body {
    double axis[3];                 ///< the joint axis (unit), in the body frame and in the frame before the joint
    double rot[9];                  ///< parent body frame -> this body before the joint rotation (row major)
    double pos[3];                  ///< the body's origin (on the joint axis) in the parent body frame
    double mass, h[3], inertia[6];  ///< about the body origin: m, m·c, I (xx yy zz xy xz yz)
    double rotor;                   ///< the joint's rotor inertia (KDL::Joint::getInertia)
  };
  std::vector<Body> bodies_;
  double gravity_[3];
  bool ok_ = false;
};

}  // namespace kuka_kdl::dynamics
