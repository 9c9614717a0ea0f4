#include "urdf_to_kdl.hpp"

#include <kuka_kdl/core/norm.hpp>
#include <kuka_kdl/model/inertia.hpp>

#include <cmath>

namespace kuka_kdl::detail {

namespace {

bool finite(const KDL::Vector& v) {
  return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

bool finite(const urdf::Pose& p) {
  return std::isfinite(p.position.x) && std::isfinite(p.position.y) && std::isfinite(p.position.z) &&
         std::isfinite(p.rotation.x) && std::isfinite(p.rotation.y) && std::isfinite(p.rotation.z) &&
         std::isfinite(p.rotation.w);
}

}  // namespace

KDL::Vector toKdl(const urdf::Vector3& v) {
  return KDL::Vector(v.x, v.y, v.z);
}

KDL::Rotation toKdl(const urdf::Rotation& r) {
  return KDL::Rotation::Quaternion(r.x, r.y, r.z, r.w);
}

KDL::Frame toKdl(const urdf::Pose& p) {
  return KDL::Frame(toKdl(p.rotation), toKdl(p.position));
}

JointInfo toJointInfo(const urdf::Joint& joint, const std::string& source) {
  const std::string element = "joint '" + joint.name + "'";
  JointInfo info;
  info.name = joint.name;
  info.parent_link = joint.parent_link_name;
  info.child_link = joint.child_link_name;
  switch (joint.type) {
    case urdf::Joint::REVOLUTE:
      info.type = JointType::revolute;
      break;
    case urdf::Joint::CONTINUOUS:
      info.type = JointType::continuous;
      break;
    case urdf::Joint::PRISMATIC:
      info.type = JointType::prismatic;
      break;
    case urdf::Joint::FIXED:
      info.type = JointType::fixed;
      break;
    case urdf::Joint::FLOATING:
      throw ModelError(ModelError::Code::unsupported_joint, source, element,
                       "type 'floating' has no KDL equivalent (kdl_parser would silently make it fixed)");
    case urdf::Joint::PLANAR:
      throw ModelError(ModelError::Code::unsupported_joint, source, element,
                       "type 'planar' has no KDL equivalent (kdl_parser would silently make it fixed)");
    default:
      throw ModelError(ModelError::Code::unsupported_joint, source, element, "unknown joint type");
  }
  if (!finite(joint.parent_to_joint_origin_transform))
    throw ModelError(ModelError::Code::invalid_value, source, element + " <origin>", "value is not finite");
  info.origin = toKdl(joint.parent_to_joint_origin_transform);
  info.axis = toKdl(joint.axis);
  if (info.movable()) {
    if (!finite(info.axis))
      throw ModelError(ModelError::Code::invalid_value, source, element + " <axis>", "value is not finite");
    if (core::norm(info.axis) < 1e-12)
      throw ModelError(ModelError::Code::invalid_value, source, element + " <axis>",
                       "axis has zero length (KDL would divide by zero)");
  }
  if (joint.limits) {
    const urdf::JointLimits& l = *joint.limits;
    info.limits.has_limit_element = true;
    for (double v : {l.lower, l.upper, l.velocity, l.effort})
      if (!std::isfinite(v))
        throw ModelError(ModelError::Code::invalid_value, source, element + " <limit>", "value is not finite");
    info.limits.velocity = l.velocity;
    info.limits.effort = l.effort;
    if (info.type == JointType::revolute || info.type == JointType::prismatic) {
      info.limits.has_position_limits = true;
      info.limits.lower = l.lower;
      info.limits.upper = l.upper;
    }
  }
  return info;
}

InertialInfo toInertialInfo(const urdf::Inertial& in) {
  InertialInfo info;
  info.mass = in.mass;
  info.origin = toKdl(in.origin);
  info.ixx = in.ixx;
  info.ixy = in.ixy;
  info.ixz = in.ixz;
  info.iyy = in.iyy;
  info.iyz = in.iyz;
  info.izz = in.izz;
  return info;
}

std::vector<CollisionShape> toCollisionShapes(const urdf::Link& link) {
  std::vector<CollisionShape> shapes;
  for (const auto& c : link.collision_array) {
    if (!c || !c->geometry) continue;
    CollisionShape s;
    s.origin = toKdl(c->origin);
    switch (c->geometry->type) {
      case urdf::Geometry::BOX: {
        const auto& b = static_cast<const urdf::Box&>(*c->geometry);
        s.kind = CollisionShape::Kind::box;
        s.size = toKdl(b.dim);
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& cy = static_cast<const urdf::Cylinder&>(*c->geometry);
        s.kind = CollisionShape::Kind::cylinder;
        s.radius = cy.radius;
        s.length = cy.length;
        break;
      }
      case urdf::Geometry::SPHERE: {
        s.kind = CollisionShape::Kind::sphere;
        s.radius = static_cast<const urdf::Sphere&>(*c->geometry).radius;
        break;
      }
      default:
        s.kind = CollisionShape::Kind::mesh;
        break;
    }
    shapes.push_back(s);
  }
  return shapes;
}

KDL::Joint toKdlJoint(const JointInfo& info) {
  switch (info.type) {
    case JointType::revolute:
    case JointType::continuous:
      return KDL::Joint(info.name, info.origin.p, info.origin.M * info.axis, KDL::Joint::RotAxis);
    case JointType::prismatic:
      return KDL::Joint(info.name, info.origin.p, info.origin.M * info.axis, KDL::Joint::TransAxis);
    case JointType::fixed:
      break;
  }
  return KDL::Joint(info.name, KDL::Joint::None);
}

}  // namespace kuka_kdl::detail
