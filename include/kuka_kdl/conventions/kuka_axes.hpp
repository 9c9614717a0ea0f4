/// \file
/// \brief Whether a chain's joint values are KUKA axis angles: the axis directions of KUKA's convention
///        (docs/kuka_data.md §1), checked on the chain itself. What KRL export and KUKA's HOME need.
#pragma once

#include <kdl/chain.hpp>

#include <string>

namespace kuka_kdl::conventions {

/// \brief Empty when \p chain has six joints whose axes, in the zero pose and in the chain's base frame, are
///        KUKA's: A1 about −z, A2 and A3 about +y, A4 about −x, A5 about +y, A6 about −x (to 1e-6); the joint
///        values are then the controller's axis angles A1..A6 (the shipped models and ROS-Industrial's KUKA
///        URDFs). Otherwise the first difference, e.g. "joint 'joint_1' turns about (0, 0, 1) in the zero pose,
///        KUKA's A1 about (0, 0, -1)", or "the chain has 7 joints, a KUKA arm 6".
std::string kukaAxisProblem(const KDL::Chain& chain);

}  // namespace kuka_kdl::conventions
