#include "urdf_to_kdl.hpp"

#include <kuka_kdl/core/norm.hpp>
#include <kuka_kdl/model/inertia.hpp>

#include <cmath>

namespace kuka_kdl::model {

namespace detail {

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

CollisionShape toShape(const urdf::Geometry& g, const urdf::Pose& origin) {
  CollisionShape s;
  s.origin = toKdl(origin);
  switch (g.type) {
    case urdf::Geometry::BOX:
      s.kind = CollisionShape::Kind::box;
      s.size = toKdl(static_cast<const urdf::Box&>(g).dim);
      break;
    case urdf::Geometry::CYLINDER: {
      const auto& cy = static_cast<const urdf::Cylinder&>(g);
      s.kind = CollisionShape::Kind::cylinder;
      s.radius = cy.radius;
      s.length = cy.length;
      break;
    }
    case urdf::Geometry::SPHERE:
      s.kind = CollisionShape::Kind::sphere;
      s.radius = static_cast<const urdf::Sphere&>(g).radius;
      break;
    default: {
      s.kind = CollisionShape::Kind::mesh;
      if (g.type == urdf::Geometry::MESH) {
        const auto& m = static_cast<const urdf::Mesh&>(g);
        s.mesh_filename = m.filename;
        s.mesh_scale = toKdl(m.scale);
      }
      break;
    }
  }
  return s;
}

std::vector<CollisionShape> toCollisionShapes(const urdf::Link& link) {
  std::vector<CollisionShape> shapes;
  for (const auto& c : link.collision_array)
    if (c && c->geometry) shapes.push_back(toShape(*c->geometry, c->origin));
  return shapes;
}

std::vector<VisualShape> toVisualShapes(const urdf::Link& link) {
  std::vector<VisualShape> visuals;
  for (const auto& v : link.visual_array) {
    if (!v || !v->geometry) continue;
    VisualShape s;
    s.geometry = toShape(*v->geometry, v->origin);
    s.material = v->material_name;
    if (v->material) {
      const urdf::Color& c = v->material->color;
      s.has_color = true;
      s.rgba[0] = c.r;
      s.rgba[1] = c.g;
      s.rgba[2] = c.b;
      s.rgba[3] = c.a;
    }
    visuals.push_back(std::move(s));
  }
  return visuals;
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

}  // namespace detail

namespace {

bool finiteInertial(const InertialInfo& i) {
  for (double v : {i.mass, i.ixx, i.ixy, i.ixz, i.iyy, i.iyz, i.izz, i.origin.p.x(), i.origin.p.y(), i.origin.p.z()})
    if (!std::isfinite(v)) return false;
  return true;
}

ModelError tooDeep(const std::string& link, const std::string& source) {
  return ModelError(ModelError::Code::invalid_value, source, "link '" + link + "'",
                    "the tree is more than " + std::to_string(RobotModel::kMaxTreeDepth) +
                        " links deep (kuka_kdl refuses deeper trees: KDL copies a tree recursively)");
}

}  // namespace

/// Builds a RobotModel from urdfdom's model (a friend of RobotModel; kept out of the public header so
/// that it needs no urdfdom type). The structure checks ran before urdfdom was asked
/// (model/urdf_parse.hpp); what is left to refuse here is what the conversion to KDL cannot hold.
class RobotModelBuilder {
 public:
  static RobotModel build(const urdf::ModelInterface& urdf_model, const std::string& source) {
    RobotModel m;
    m.name_ = urdf_model.getName();
    m.source_ = source;
    m.root_link_ = urdf_model.getRoot()->name;
    m.tree_ = KDL::Tree(m.root_link_);
    // Mirror kdl_parser::treeFromUrdfModel: the root link's inertia cannot be held by KDL.
    const urdf::Link& root = *urdf_model.getRoot();
    LinkInfo root_info = linkInfo(root, source);
    if (root.inertial)
      m.warnings_.push_back("link '" + root.name +
                            "': the root link has an <inertial>, which KDL ignores (add a massless root "
                            "link above it if the mass matters)");
    m.links_.push_back(std::move(root_info));
    addSubtrees(root, source, m);
    return m;
  }

 private:
  static LinkInfo linkInfo(const urdf::Link& link, const std::string& source) {
    LinkInfo info;
    info.name = link.name;
    if (link.parent_joint) info.parent_joint = link.parent_joint->name;
    if (link.inertial) {
      info.inertial = detail::toInertialInfo(*link.inertial);
      if (!finiteInertial(*info.inertial))
        throw ModelError(ModelError::Code::invalid_value, source, "link '" + link.name + "' <inertial>",
                         "value is not finite");
    }
    info.collisions = detail::toCollisionShapes(link);
    info.visuals = detail::toVisualShapes(link);
    return info;
  }

  // Same walk as kdl_parser's addChildrenToTree (depth first, children in urdfdom's order), without
  // recursion. The structure checks refused deeper trees already; the guard stays, since KDL::Tree
  // copies itself recursively.
  static void addSubtrees(const urdf::Link& root, const std::string& source, RobotModel& m) {
    std::vector<std::pair<const urdf::Link*, std::size_t>> stack;  // link, its depth
    const auto push_children = [&stack](const urdf::Link& link, std::size_t depth) {
      for (auto it = link.child_links.rbegin(); it != link.child_links.rend(); ++it)
        stack.emplace_back(it->get(), depth + 1);
    };
    push_children(root, 0);
    while (!stack.empty()) {
      const auto [link, depth] = stack.back();
      stack.pop_back();
      if (depth > RobotModel::kMaxTreeDepth) throw tooDeep(link->name, source);
      addLink(*link, source, m);
      push_children(*link, depth);
    }
  }

  static void addLink(const urdf::Link& link, const std::string& source, RobotModel& m) {
    const urdf::Joint& joint = *link.parent_joint;
    JointInfo joint_info = detail::toJointInfo(joint, source);
    LinkInfo link_info = linkInfo(link, source);
    const KDL::RigidBodyInertia inertia =
        link_info.inertial ? toRigidBodyInertia(*link_info.inertial) : KDL::RigidBodyInertia::Zero();
    const KDL::Segment segment(link.name, detail::toKdlJoint(joint_info), joint_info.origin, inertia);
    if (!m.tree_.addSegment(segment, joint.parent_link_name))
      throw ModelError(ModelError::Code::urdf, source, "link '" + link.name + "'",
                       "cannot be added to the KDL tree (duplicate name?)");
    m.joints_.push_back(std::move(joint_info));
    m.links_.push_back(std::move(link_info));
  }
};

RobotModel detail::buildRobotModel(const urdf::ModelInterface& urdf, const std::string& source) {
  return RobotModelBuilder::build(urdf, source);
}

}  // namespace kuka_kdl::model
