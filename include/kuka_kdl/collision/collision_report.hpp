/// \file
/// \brief The text and JSON of `kuka-kdl collisions` (one state of a collision model), for the CLI and Python.
#pragma once

#include <kuka_kdl/collision/collision_model.hpp>

#include <string>

namespace kuka_kdl::collision {

/// \brief What a state report says besides the check: the model file and how the matrix was made.
struct StateReportInputs {
  std::string model;       ///< the URDF path as given
  std::string acm_source;  ///< "adjacent links", "SRDF FILE", "computed (N states, seed S)"
  bool degrees = false;    ///< print joint values in degrees
};

/// "in_collision: yes/no", "min_distance: … m (A – B)", the closest points, the first pair in collision.
std::string stateText(const CollisionModel& model, const KDL::JntArray& q, const AllowedCollisionMatrix& acm,
                      const StateCheck& check, const StateReportInputs& in);
/// The same as JSON: model, robot, joints {names, values (rad)}, acm {source, disabled, by_reason, pairs},
/// pairs_checked, in_collision, first_collision, min_distance (null if no pair is checked), closest.
std::string stateJson(const CollisionModel& model, const KDL::JntArray& q, const AllowedCollisionMatrix& acm,
                      const StateCheck& check, const StateReportInputs& in);
/// The matrix as JSON: robot, disabled pairs with reasons, and the count per reason.
std::string acmJson(const AllowedCollisionMatrix& acm, const std::string& robot_name);

/// The number of group pairs the matrix leaves checked (cell-object pairs are never checked).
std::size_t checkedPairCount(const CollisionModel& model, const AllowedCollisionMatrix& acm);

}  // namespace kuka_kdl::collision
