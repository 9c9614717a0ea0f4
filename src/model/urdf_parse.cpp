// One parse of URDF text (model/urdf_parse.hpp): the structure pass, then urdfdom (only when the
// structure lets it be asked), then the conversion to KDL; the first problem becomes the ModelError
// that RobotModel::fromString throws.
#include <kuka_kdl/model/urdf_parse.hpp>

#include "parse_count.hpp"
#include "urdf_to_kdl.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <mutex>

namespace kuka_kdl::model {

namespace {

/// Collects what urdfdom logs through console_bridge while it parses, instead of letting it print.
class CapturingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) messages.push_back(text);
  }
  std::vector<std::string> messages;
};

/// Parses with urdfdom, capturing what it logs into \p messages (it never prints); nullptr if urdfdom
/// rejects the text. The model frees its links without recursion, however deep the tree.
urdf::ModelInterfaceSharedPtr parseWithUrdfdom(const std::string& xml, std::vector<std::string>& messages) {
  detail::countUrdfdomParse();
  // urdfdom reports through a process-wide console_bridge handler; serialise our parses so that the
  // messages of one parse are not mixed with another's.
  static std::mutex parse_mutex;
  std::lock_guard<std::mutex> lock(parse_mutex);
  CapturingHandler handler;
  console_bridge::useOutputHandler(&handler);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(xml);
  } catch (const std::exception& e) {  // urdfdom throws ParseError from a few helpers
    handler.messages.push_back(e.what());
    model.reset();
  }
  console_bridge::restorePreviousOutputHandler();
  messages = std::move(handler.messages);
  if (!model) return model;
  // Each link owns its children, so freeing a deep chain would recurse once per link and overflow the
  // stack: break the parent -> child ownership first, then the link map frees the links one by one.
  urdf::ModelInterface* raw = model.get();
  return urdf::ModelInterfaceSharedPtr(raw, [owner = std::move(model)](urdf::ModelInterface* m) mutable {
    for (auto& entry : m->links_) {
      entry.second->child_links.clear();
      entry.second->child_joints.clear();
    }
    owner.reset();
  });
}

/// The error the loader refuses the model with for \p p, if it refuses it before urdfdom is asked:
/// urdfdom links a child to every joint that names it and frees its links through shared pointers, so
/// a link with two parents or a cycle of joints leaks its tree when urdfdom then rejects the model; a
/// tree too deep would overflow the stack. The other problems urdfdom rejects in its own words.
std::optional<ModelError> refusal(const StructureProblem& p, const std::string& source) {
  using Kind = StructureProblem::Kind;
  switch (p.kind) {
    case Kind::multiple_parents:
      return ModelError(ModelError::Code::urdf, source, p.element, "is the child of more than one joint");
    case Kind::cycle:
      return ModelError(ModelError::Code::urdf, source, p.element, "is on a cycle of joints");
    case Kind::too_deep:
      return ModelError(ModelError::Code::invalid_value, source, p.element, p.message);
    case Kind::duplicate_name:
    case Kind::missing_link:
    case Kind::multiple_roots:
      break;
  }
  return std::nullopt;
}

ModelError rejectedByUrdfdom(const std::vector<std::string>& messages, const std::string& source) {
  std::string detail = "urdfdom rejected the model";
  if (!messages.empty()) {
    detail += ": ";
    for (std::size_t i = 0; i < messages.size(); ++i) detail += (i ? "; " : "") + messages[i];
  }
  return ModelError(ModelError::Code::urdf, source, "robot", detail);
}

}  // namespace

ParsedUrdf parseUrdf(const std::string& xml, const std::string& source, const AttributeVisitor& visit) {
  ParsedUrdf out;
  out.structure = checkStructure(xml, visit);
  if (!out.structure.well_formed) {
    out.error.emplace(ModelError::Code::xml, source, "", out.structure.xml_error);
    return out;
  }
  for (const StructureProblem& p : out.structure.problems)
    if ((out.error = refusal(p, source))) return out;
  std::vector<std::string> messages;
  const urdf::ModelInterfaceSharedPtr urdf_model = parseWithUrdfdom(xml, messages);
  if (!urdf_model || !urdf_model->getRoot()) {
    out.error = rejectedByUrdfdom(messages, source);
    return out;
  }
  out.urdf = urdf_model;
  try {
    out.model = detail::buildRobotModel(*urdf_model, source);
  } catch (const ModelError& e) {
    out.error = e;
  }
  return out;
}

}  // namespace kuka_kdl::model
