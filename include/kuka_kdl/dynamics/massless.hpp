/// \file
/// \brief Whether a chain's dynamics mean anything: most third-party URDFs carry no <inertial>, and KDL's
///        RNE (like the Lagrange–Euler model) then returns torques without those links' gravity and
///        inertia (zeros for a model with no mass at all), silently. One warning text for every caller
///        (`kuka-kdl dynamics`, `trajectory`, `weld`, and Python).
#pragma once

#include <kuka_kdl/model/robot_model.hpp>

#include <string>

namespace kuka_kdl::dynamics {

/// \brief "" when every link of \p chain that a joint moves has mass (the segment of a movable joint, with a
///        mass > 0); otherwise one line (no final newline, no prefix) saying how many and which of those
///        links have none, what the torques then are, and how `kuka-kdl validate` reports it: no moving
///        link with mass at all (also none in the fixed segments after the first joint) is a
///        kinematics-only model, whose torques are zeros without gravity or inertia (a payload's alone,
///        if one is given), validator code inertia.kinematics_only; some massless links among massive ones
///        are inertia.massless_moving_link, one error per link. The first 8 links are named. Never throws.
std::string masslessWarning(const model::KinematicChain& chain);

}  // namespace kuka_kdl::dynamics
