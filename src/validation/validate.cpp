#include <kuka_kdl/model/inertia.hpp>
#include <kuka_kdl/validation/validate.hpp>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace kuka_kdl::validation {

namespace {

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string linkElement(const std::string& name) {
  return "link '" + name + "'";
}
std::string jointElement(const std::string& name) {
  return "joint '" + name + "'";
}

void checkLimits(const RobotModel& model, Report& report) {
  for (const JointInfo& j : model.joints()) {
    if (!j.movable()) continue;
    const JointLimits& l = j.limits;
    const std::string el = jointElement(j.name);
    if (!l.has_limit_element) {
      report.add(Severity::info, "limits.none", el,
                 std::string(toString(j.type)) + " joint without <limit>: no velocity or effort limit");
      continue;
    }
    if (l.has_position_limits && !(l.lower < l.upper))
      report.add(Severity::error, "limits.order", el,
                 "lower limit " + fmt(l.lower) + " is not below upper limit " + fmt(l.upper));
    if (!(l.velocity > 0))
      report.add(Severity::error, "limits.velocity", el, "velocity limit " + fmt(l.velocity) + " is not positive");
    if (l.effort < 0)
      report.add(Severity::error, "limits.effort", el, "effort limit " + fmt(l.effort) + " is negative");
  }
}

void checkInertias(const RobotModel& model, Report& report) {
  for (const LinkInfo& link : model.links()) {
    const std::string el = linkElement(link.name);
    const bool root = link.name == model.rootLink();
    if (root) {
      if (link.inertial)
        report.add(Severity::warning, "inertia.root_ignored", el,
                   "the root link's <inertial> is ignored by KDL (kdl_parser drops it); add a massless root link "
                   "above it if its mass matters");
      continue;
    }
    const JointInfo* parent = model.findJoint(link.parent_joint);
    const bool moving = parent && parent->movable();
    const bool leaf = GetTreeElementChildren(model.tree().getSegment(link.name)->second).empty();
    if (!link.inertial || link.inertial->mass == 0) {
      if (moving)
        report.add(Severity::error, "inertia.massless_moving_link", el,
                   "link moved by joint '" + parent->name + "' has no mass: its dynamics are undefined");
      else if (leaf)
        report.add(Severity::info, "inertia.massless_leaf", el, "massless frame (no <inertial>)");
      continue;
    }
    const InertialInfo& in = *link.inertial;
    if (in.mass < 0) {
      report.add(Severity::error, "inertia.mass_negative", el, "mass " + fmt(in.mass) + " kg is negative");
      continue;
    }
    const InertiaCheck c = checkInertia(in);
    const Eigen::Vector3d& p = c.principal_moments;
    const std::string moments = "principal moments " + fmt(p(0)) + ", " + fmt(p(1)) + ", " + fmt(p(2)) + " kg·m²";
    if (!c.positive_definite)
      report.add(Severity::error, "inertia.not_positive_definite", el,
                 "inertia tensor is not symmetric positive definite (" + moments + ")");
    if (!c.triangle)
      report.add(Severity::error, "inertia.triangle", el,
                 "principal moments violate the triangle inequality I1 + I2 >= I3 (" + moments + ")");
    if (!c.pseudo_inertia_pd)
      report.add(Severity::error, "inertia.pseudo_inertia", el,
                 "4x4 pseudo-inertia is not positive definite (smallest eigenvalue " + fmt(c.min_pseudo_eigenvalue) +
                     "): no rigid body has these parameters");
  }
}

// "--" inside a comment is not well-formed XML (XML 1.0 §2.5): urdfdom and tinyxml2 accept it, but
// strict parsers (libxml2, Python's, so xacro) reject the file.
void checkComments(const std::string& xml, Report& report) {
  std::size_t pos = 0;
  while ((pos = xml.find("<!--", pos)) != std::string::npos) {
    const std::size_t end = xml.find("-->", pos + 4);
    const std::size_t body_end = end == std::string::npos ? xml.size() : end;
    const std::size_t dash = xml.find("--", pos + 4);
    if (dash < body_end) {
      const auto line = 1 + std::count(xml.begin(), xml.begin() + static_cast<std::ptrdiff_t>(dash), '\n');
      report.add(Severity::warning, "xml.comment_double_hyphen", "line " + std::to_string(line),
                 "'--' inside a comment is not well-formed XML; strict parsers (libxml2, xacro) reject the file");
    }
    if (end == std::string::npos) break;
    pos = end + 3;
  }
}

}  // namespace

void checkModel(const RobotModel& model, const Options& options, Report& report) {
  report.robot_name = model.name();
  if (!options.tip.empty()) {
    try {
      const KinematicChain kc = model.chain(options.base, options.tip);
      report.add(Severity::info, "structure.chain", "",
                 "chain '" + options.base + "' -> '" + options.tip + "': " + std::to_string(kc.dof()) + " joints, " +
                     std::to_string(kc.chain.getNrOfSegments()) + " segments");
    } catch (const ModelError& e) {
      report.add(Severity::error,
                 e.code() == ModelError::Code::no_such_link ? "structure.no_such_link" : "structure.no_chain",
                 e.element(), e.detail());
    }
  }
  checkLimits(model, report);
  checkInertias(model, report);
}

Report validateString(const std::string& urdf_xml, const std::string& source, const Options& options) {
  Report report;
  report.source = source;
  checkComments(urdf_xml, report);
  try {
    const RobotModel model = RobotModel::fromString(urdf_xml, source);
    report.loaded = true;
    checkModel(model, options, report);
  } catch (const ModelError& e) {
    report.add(Severity::error, std::string("load.") + toString(e.code()), e.element(), e.detail());
  }
  return report;
}

Report validateFile(const std::string& path, const Options& options) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    Report report;
    report.source = path;
    report.io_error = true;
    report.add(Severity::error, "load.io", "", "cannot open the file for reading");
    return report;
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return validateString(buffer.str(), path, options);
}

}  // namespace kuka_kdl::validation
