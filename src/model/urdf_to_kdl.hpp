// Private to src/model: urdfdom's model -> RobotModel (the KDL tree and the URDF data beside it),
// following kdl_parser's rules.
#pragma once

#include <kuka_kdl/model/robot_model.hpp>

#include <urdf_model/joint.h>
#include <urdf_model/link.h>
#include <urdf_model/model.h>
#include <urdf_world/types.h>
#include <urdf_model/pose.h>
#include <kdl/joint.hpp>
#include <kdl/segment.hpp>

namespace kuka_kdl::model::detail {

/// The RobotModel of a model urdfdom accepted (one with a root link), as kdl_parser builds its tree.
/// \throws ModelError (unsupported_joint, invalid_value).
RobotModel buildRobotModel(const urdf::ModelInterface& urdf, const std::string& source);

KDL::Vector toKdl(const urdf::Vector3& v);
KDL::Rotation toKdl(const urdf::Rotation& r);
KDL::Frame toKdl(const urdf::Pose& p);

/// The URDF data of a joint. \throws ModelError (unsupported type, bad value).
JointInfo toJointInfo(const urdf::Joint& joint, const std::string& source);
InertialInfo toInertialInfo(const urdf::Inertial& inertial);
std::vector<CollisionShape> toCollisionShapes(const urdf::Link& link);
std::vector<VisualShape> toVisualShapes(const urdf::Link& link);

/// The KDL joint kdl_parser builds for \p info (origin and axis in the parent link frame).
KDL::Joint toKdlJoint(const JointInfo& info);

}  // namespace kuka_kdl::model::detail
