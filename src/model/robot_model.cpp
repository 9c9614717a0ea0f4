#include <kuka_kdl/model/robot_model.hpp>

#include <kuka_kdl/core/read_file.hpp>
#include <kuka_kdl/model/urdf_parse.hpp>

#include <algorithm>

namespace kuka_kdl::model {

namespace {

std::string whereOf(const std::string& source, const std::string& element) {
  return element.empty() ? source : source + ": " + element;
}

}  // namespace

ModelError::ModelError(Code code, std::string source, std::string element, std::string detail)
    : core::InputError(whereOf(source, element) + ": " + detail, whereOf(source, element)),
      code_(code),
      source_(std::move(source)),
      element_(std::move(element)),
      detail_(std::move(detail)) {}

const char* toString(ModelError::Code code) noexcept {
  switch (code) {
    case ModelError::Code::io:
      return "io";
    case ModelError::Code::xml:
      return "xml";
    case ModelError::Code::urdf:
      return "urdf";
    case ModelError::Code::unsupported_joint:
      return "unsupported_joint";
    case ModelError::Code::invalid_value:
      return "invalid_value";
    case ModelError::Code::no_such_link:
      return "no_such_link";
    case ModelError::Code::no_chain:
      return "no_chain";
  }
  return "unknown";
}

const char* toString(JointType type) noexcept {
  switch (type) {
    case JointType::revolute:
      return "revolute";
    case JointType::continuous:
      return "continuous";
    case JointType::prismatic:
      return "prismatic";
    case JointType::fixed:
      return "fixed";
  }
  return "unknown";
}

RobotModel RobotModel::fromString(const std::string& urdf_xml, const std::string& source) {
  ParsedUrdf parsed = parseUrdf(urdf_xml, source);
  if (parsed.error) throw std::move(*parsed.error);
  return std::move(*parsed.model);
}

RobotModel RobotModel::fromFile(const std::string& path) {
  return fromString(readUrdfFile(path), path);
}

std::string readUrdfFile(const std::string& path) {
  std::string xml;
  const core::Result read = core::readFile(path, xml, core::kUrdfCap, "");  // the bare reason: the error names the file
  if (read) return xml;
  throw ModelError(ModelError::Code::io, read.where, "", read.message);  // where: the path, a NUL shown as \0
}

const LinkInfo* RobotModel::findLink(const std::string& name) const noexcept {
  for (const auto& l : links_)
    if (l.name == name) return &l;
  return nullptr;
}

const JointInfo* RobotModel::findJoint(const std::string& name) const noexcept {
  for (const auto& j : joints_)
    if (j.name == name) return &j;
  return nullptr;
}

KinematicChain RobotModel::chain(const std::string& base, const std::string& tip) const {
  for (const std::string* end : {&base, &tip})
    if (!findLink(*end))
      throw ModelError(ModelError::Code::no_such_link, source_, "link '" + *end + "'",
                       "no such link in robot '" + name_ + "'");
  KinematicChain kc;
  kc.base = base;
  kc.tip = tip;
  if (!tree_.getChain(base, tip, kc.chain))
    throw ModelError(ModelError::Code::no_chain, source_, "links '" + base + "' -> '" + tip + "'",
                     "no chain between these links");
  for (unsigned int s = 0; s < kc.chain.getNrOfSegments(); ++s) {
    const KDL::Segment& seg = kc.chain.getSegment(s);
    if (seg.getJoint().getType() == KDL::Joint::None) continue;
    const JointInfo* j = findJoint(seg.getJoint().getName());
    if (!j)  // cannot happen for a tree built by this class
      throw ModelError(ModelError::Code::no_chain, source_, "joint '" + seg.getJoint().getName() + "'",
                       "chain joint not found in the model");
    // getChain names a segment walked upwards after the parent link; it reverses the axis and inverts
    // the transform, so that the same joint value is the same physical angle: the limits stay as written.
    kc.joints.push_back(*j);
    kc.reversed.push_back(seg.getName() != j->child_link);
  }
  return kc;
}

RobotModel::ChainEnds RobotModel::toolChainEnds(const std::string& base, const std::string& tip) const {
  return defaultChainEnds(base, tip.empty() && findLink("flange") ? "flange" : tip);
}

RobotModel::ChainEnds RobotModel::defaultChainEnds(const std::string& base, const std::string& tip) const {
  ChainEnds e;
  e.base = !base.empty() ? base : findLink("base_link") ? "base_link" : root_link_;
  if (!tip.empty()) {
    e.tip = tip;
    return e;
  }
  if (findLink("tool0")) {
    e.tip = "tool0";
    return e;
  }
  const auto start = tree_.getSegment(e.base);
  if (start == tree_.getSegments().end()) return e;  // not a link: chain(e.base, ...) says so
  // Down the serial chain while each link has one child; at a branch, every leaf below is a candidate.
  auto it = start;
  while (GetTreeElementChildren(it->second).size() == 1) it = GetTreeElementChildren(it->second).front();
  if (GetTreeElementChildren(it->second).empty()) {
    e.tip = it->first;
    return e;
  }
  std::vector<KDL::SegmentMap::const_iterator> stack{it};
  while (!stack.empty()) {
    const auto s = stack.back();
    stack.pop_back();
    const auto& children = GetTreeElementChildren(s->second);
    if (children.empty()) e.candidates.push_back(s->first);
    for (const auto& c : children) stack.push_back(c);
  }
  std::sort(e.candidates.begin(), e.candidates.end());
  return e;
}

KinematicChain RobotModel::defaultChain(const std::string& base, const std::string& tip) const {
  const ChainEnds ends = defaultChainEnds(base, tip);
  if (ends.tip.empty() && !ends.candidates.empty()) {
    std::string list;
    for (const std::string& c : ends.candidates) list += (list.empty() ? "" : ", ") + c;
    throw ModelError(
        ModelError::Code::no_chain, source_, "link '" + ends.base + "'",
        "no 'tool0' and the tree branches below '" + ends.base + "': give the tip link (one of " + list + ")");
  }
  return chain(ends.base, ends.tip);
}

namespace {
KDL::JntArray collect(const KinematicChain& kc, double (*get)(const JointLimits&)) {
  KDL::JntArray a(static_cast<unsigned int>(kc.joints.size()));
  for (std::size_t i = 0; i < kc.joints.size(); ++i) a(static_cast<unsigned int>(i)) = get(kc.joints[i].limits);
  return a;
}
}  // namespace

KDL::JntArray KinematicChain::lowerLimits() const {
  return collect(*this, [](const JointLimits& l) { return l.has_position_limits ? l.lower : -JointLimits::inf; });
}
KDL::JntArray KinematicChain::upperLimits() const {
  return collect(*this, [](const JointLimits& l) { return l.has_position_limits ? l.upper : JointLimits::inf; });
}
KDL::JntArray KinematicChain::velocityLimits() const {
  return collect(*this, [](const JointLimits& l) { return l.velocity; });
}
std::vector<std::string> KinematicChain::jointNames() const {
  std::vector<std::string> names;
  for (const auto& j : joints) names.push_back(j.name);
  return names;
}

}  // namespace kuka_kdl::model
