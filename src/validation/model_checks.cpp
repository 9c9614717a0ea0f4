// Checks on the loaded model: the chain, the joint limits, the inertias.
#include "checks.hpp"

#include <kuka_kdl/core/format.hpp>
#include <kuka_kdl/core/norm.hpp>
#include <kuka_kdl/model/inertia.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <unordered_map>

namespace kuka_kdl::validation::detail {

std::string linkElement(const std::string& name) {
  return "link '" + name + "'";
}
std::string jointElement(const std::string& name) {
  return "joint '" + name + "'";
}

std::optional<model::KinematicChain> checkChain(const model::RobotModel& model, const Options& options,
                                                Report& report) {
  if (!options.chain_checks) return std::nullopt;
  const model::RobotModel::ChainEnds ends = model.defaultChainEnds(options.base, options.tip);
  if (ends.tip.empty() && !ends.candidates.empty()) {
    std::string list;
    for (const std::string& c : ends.candidates) list += (list.empty() ? "'" : ", '") + c + "'";
    report.add("structure.checks_skipped", linkElement(ends.base),
               "no 'tool0' and the tree branches below '" + ends.base + "': give --tip, one of " + list +
                   "; no chain, fidelity, IK or dynamics checks");
    return std::nullopt;
  }
  try {
    model::KinematicChain kc = model.chain(ends.base, ends.tip);
    report.add("structure.chain", "",
               "chain '" + ends.base + "' -> '" + ends.tip + "': " + std::to_string(kc.dof()) + " joints, " +
                   std::to_string(kc.chain.getNrOfSegments()) + " segments");
    return kc;
  } catch (const model::ModelError& e) {
    report.add(e.code() == model::ModelError::Code::no_such_link ? "structure.no_such_link" : "structure.no_chain",
               e.element(), e.detail());
  }
  return std::nullopt;
}

void checkNames(const model::RobotModel& model, Report& report) {
  const auto escaped = [](const std::string& name) {  // printable: every byte outside ASCII as \xHH
    std::string out;
    for (const char c : name) {
      const auto u = static_cast<unsigned char>(c);
      if (u >= 0x20 && u < 0x7F) {
        out += c;
      } else {
        char hex[8];
        std::snprintf(hex, sizeof hex, "\\x%02X", static_cast<unsigned>(u));
        out += hex;
      }
    }
    return out;
  };
  const auto check = [&](const char* kind, const std::string& name) {
    if (firstInvalidUtf8(name) != std::string::npos)
      report.add("xml.encoding", std::string(kind) + " '" + escaped(name) + "'",
                 std::string("the ") + kind + " name is not UTF-8 (JSON, ROS tools and most viewers need UTF-8)");
  };
  check("robot", model.name());
  for (const model::LinkInfo& l : model.links()) check("link", l.name);
  for (const model::JointInfo& j : model.joints()) check("joint", j.name);
}

void checkLimits(const model::RobotModel& model, Report& report) {
  for (const model::JointInfo& j : model.joints()) {
    if (!j.movable()) continue;
    const model::JointLimits& l = j.limits;
    const std::string el = jointElement(j.name);
    if (!l.has_limit_element) {
      report.add("limits.none", el,
                 std::string(toString(j.type)) + " joint without <limit>: no velocity or effort limit");
      continue;
    }
    if (l.has_position_limits && !(l.lower < l.upper))
      report.add("limits.order", el,
                 "lower limit " + core::general(l.lower) + " is not below upper limit " + core::general(l.upper));
    if (!(l.velocity > 0))
      report.add("limits.velocity", el, "velocity limit " + core::general(l.velocity) + " is not positive");
    if (l.effort < 0) report.add("limits.effort", el, "effort limit " + core::general(l.effort) + " is negative");
  }
}

namespace {

// Whether point p (link frame) is inside the primitive, grown by a margin of 10 % of its size plus
// 1 mm: "plausibly inside", since collision shapes are coarse hulls.
bool insideShape(const model::CollisionShape& s, const KDL::Vector& p_link) {
  const KDL::Vector p = s.origin.Inverse() * p_link;
  switch (s.kind) {
    case model::CollisionShape::Kind::box: {
      const double m = 0.1 * std::max({s.size.x(), s.size.y(), s.size.z()}) + 1e-3;
      return std::abs(p.x()) <= s.size.x() / 2 + m && std::abs(p.y()) <= s.size.y() / 2 + m &&
             std::abs(p.z()) <= s.size.z() / 2 + m;
    }
    case model::CollisionShape::Kind::cylinder: {
      const double m = 0.1 * std::max(2 * s.radius, s.length) + 1e-3;
      return std::hypot(p.x(), p.y()) <= s.radius + m && std::abs(p.z()) <= s.length / 2 + m;
    }
    case model::CollisionShape::Kind::sphere:
      return core::norm(p) <= s.radius * 1.2 + 1e-3;
    case model::CollisionShape::Kind::mesh:
      break;
  }
  return false;
}

void checkCentreOfMass(const model::LinkInfo& link, const std::string& el, Report& report) {
  if (link.collisions.empty()) return;
  const KDL::Vector com = link.inertial->origin.p;
  bool mesh = false;
  for (const model::CollisionShape& s : link.collisions) {
    if (s.kind == model::CollisionShape::Kind::mesh) {
      mesh = true;
      continue;
    }
    if (insideShape(s, com)) return;
  }
  const std::string where =
      "(" + core::general(com.x()) + ", " + core::general(com.y()) + ", " + core::general(com.z()) + ") m";
  const bool primitives =
      std::any_of(link.collisions.begin(), link.collisions.end(),
                  [](const model::CollisionShape& s) { return s.kind != model::CollisionShape::Kind::mesh; });
  if (mesh)
    report.add(
        "inertia.com_mesh_skipped", el,
        "centre of mass " + where +
            (primitives ? " is outside the link's collision primitives; the rest" : ": the link's collision geometry") +
            " is mesh, which kuka_kdl does not load: not checked");
  else
    report.add("inertia.com_outside_collision", el,
               "centre of mass " + where + " lies outside every collision box, cylinder and sphere of the link");
}

}  // namespace

bool kinematicsOnly(const model::RobotModel& model) {
  // Only links that a joint moves count: a massive fixed base under a world link (the usual Gazebo
  // layout) leaves the dynamics of a massless arm as undefined as before. An <inertial> with mass 0
  // but a tensor is inertial data (and the massless_moving_link error then names the link).
  std::unordered_map<std::string, const model::JointInfo*> parent_joint;
  for (const model::JointInfo& j : model.joints()) parent_joint.emplace(j.child_link, &j);
  std::unordered_map<std::string, bool> moved;  // links in tree order: parents first
  for (const model::LinkInfo& link : model.links()) {
    const auto pj = parent_joint.find(link.name);
    const bool m = pj != parent_joint.end() && (pj->second->movable() || moved[pj->second->parent_link]);
    moved[link.name] = m;
    if (!m || !link.inertial) continue;
    const model::InertialInfo& in = *link.inertial;
    if (in.mass != 0 || in.ixx != 0 || in.ixy != 0 || in.ixz != 0 || in.iyy != 0 || in.iyz != 0 || in.izz != 0)
      return false;
  }
  return true;
}

void checkInertias(const model::RobotModel& model, Report& report) {
  std::unordered_map<std::string, const model::JointInfo*> joints;  // the model's own lookup is linear
  for (const model::JointInfo& j : model.joints()) joints.emplace(j.name, &j);
  const bool kinematics_only = kinematicsOnly(model);
  bool any_moving = false;
  for (const model::JointInfo& j : model.joints()) any_moving |= j.movable();
  if (kinematics_only && any_moving)
    report.add("inertia.kinematics_only", "",
               "no link that a joint moves has inertial data (mass or inertia): a kinematics-only model; the "
               "dynamics checks were skipped (KDL's dynamic solvers would see massless links)");
  for (const model::LinkInfo& link : model.links()) {
    const std::string el = linkElement(link.name);
    if (link.name == model.rootLink()) {
      if (link.inertial)
        report.add("inertia.root_ignored", el,
                   "the root link's <inertial> is ignored by KDL (kdl_parser drops it); add a massless root link "
                   "above it if its mass matters");
      continue;
    }
    const auto pj = joints.find(link.parent_joint);
    const model::JointInfo* parent = pj == joints.end() ? nullptr : pj->second;
    const bool moving = parent && parent->movable();
    const auto seg = model.tree().getSegment(link.name);
    const bool leaf = seg != model.tree().getSegments().end() && GetTreeElementChildren(seg->second).empty();
    if (!link.inertial || link.inertial->mass == 0) {
      if (moving && !kinematics_only)
        report.add("inertia.massless_moving_link", el,
                   "link moved by joint '" + parent->name + "' has no mass: its dynamics are undefined");
      else if (leaf)
        report.add("inertia.massless_leaf", el, "massless frame (no <inertial>)");
      continue;
    }
    const model::InertialInfo& in = *link.inertial;
    if (in.mass < 0) {
      report.add("inertia.mass_negative", el, "mass " + core::general(in.mass) + " kg is negative");
      continue;
    }
    const auto c = model::checkInertia(in);  // (found by ADL: model/inertia.hpp)
    const Eigen::Vector3d& p = c.principal_moments;
    const std::string moments =
        "principal moments " + core::general(p(0)) + ", " + core::general(p(1)) + ", " + core::general(p(2)) + " kg·m²";
    if (!c.positive_definite)
      report.add("inertia.not_positive_definite", el,
                 "inertia tensor is not symmetric positive definite (" + moments + ")");
    if (!c.triangle)
      report.add("inertia.triangle", el,
                 "principal moments violate the triangle inequality I1 + I2 >= I3 (" + moments + ")");
    if (!c.pseudo_inertia_pd)
      report.add("inertia.pseudo_inertia", el,
                 "4x4 pseudo-inertia is not positive definite (smallest eigenvalue " +
                     core::general(c.min_pseudo_eigenvalue) + "): no rigid body has these parameters");
    checkCentreOfMass(link, el, report);
  }
}

}  // namespace kuka_kdl::validation::detail
