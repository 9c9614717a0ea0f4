/// \file
/// \brief One parse of URDF text (kuka_kdl::model): the one structure checker of the project, and the
///        model built from the same parse. The loader (RobotModel::fromString) throws the first problem
///        that makes the model unloadable; the validator (validation::validateString) turns every
///        problem into a finding. Neither parses the text a second time.
///
/// Each representation is built once: the XML document (tinyxml2, for well-formedness, the lines and
/// the structure problems) and urdfdom's model (from which the KDL tree is built). urdfdom is only
/// asked when the structure has none of the problems the loader refuses (see StructureProblem::Kind).
#pragma once

#include <kuka_kdl/model/robot_model.hpp>

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace urdf {
class ModelInterface;  // urdfdom's model: only code that includes urdfdom's headers can use it
}

namespace kuka_kdl::model {

/// \brief One problem in the tree structure of a URDF document, with the link or joint it is about.
struct StructureProblem {
  enum class Kind {
    duplicate_name,    ///< a second link or joint with a name already used
    missing_link,      ///< a joint's parent or child link is not named or not defined
    multiple_parents,  ///< a link is the child of more than one joint        (the loader refuses it)
    multiple_roots,    ///< a link other than the robot's root has no parent joint
    cycle,             ///< a link is on a cycle of joints                    (the loader refuses it)
    too_deep,          ///< deeper than RobotModel::kMaxTreeDepth             (the loader refuses it)
  };
  Kind kind = Kind::duplicate_name;
  std::string element;  ///< "link 'a'" or "joint 'j1'"
  std::string message;  ///< one sentence, without the element ("defined twice (first at line 3)")
  int line = 0;         ///< 1-based line of the element at fault, 0 if not known
};

/// "duplicate_name", "missing_link", "multiple_parents", "multiple_roots", "cycle", "too_deep".
const char* toString(StructureProblem::Kind kind) noexcept;

/// \brief What the XML parse of a URDF document tells: well-formedness, where each link and joint is
///        defined, and the problems of its tree.
struct UrdfStructure {
  bool well_formed = false;  ///< tinyxml2 parsed it and the document element is <robot>
  std::string xml_error;     ///< when not well formed: "not well-formed XML at line 3: ...", or
                             ///< "the document element is not <robot>"
  int xml_error_line = 0;    ///< the line of that error (0 if unknown)
  std::map<std::string, int> link_lines, joint_lines;  ///< first definition of each name
  /// In this order: duplicate names (document order), then per joint missing links and multiple
  /// parents, then second roots, then the first link found on a cycle or beyond the depth limit.
  std::vector<StructureProblem> problems;
};

/// \brief One attribute of the document, as the structure pass walks it (the values are only valid
///        during the call).
struct XmlAttribute {
  const char* element;  ///< its element's tag ("origin")
  const char* name;     ///< "xyz"
  const char* value;    ///< "0 0 nan"
  int line;             ///< its element's line
  /// The top-level link or joint it is inside ("link 'a'", "joint 'j1'"), or empty (e.g. <material>).
  const std::string& owner;
};
/// Called for every attribute of every element below <robot> (not of <robot> itself), in document order.
using AttributeVisitor = std::function<void(const XmlAttribute&)>;

/// \brief The structure pass alone: one tinyxml2 parse of \p xml; \p visit, if given, sees each attribute.
UrdfStructure checkStructure(const std::string& xml, const AttributeVisitor& visit = {});

/// \brief The result of parsing URDF text once: the structure, urdfdom's model, and the RobotModel or
///        the error RobotModel::fromString throws.
struct ParsedUrdf {
  UrdfStructure structure;
  /// urdfdom's model, when the structure allowed urdfdom to be asked and urdfdom accepted the text
  /// (even if the model then failed to convert). Frees itself without recursion, however deep.
  std::shared_ptr<const urdf::ModelInterface> urdf;
  std::optional<RobotModel> model;  ///< the loaded model, or empty with \c error set
  /// The first problem, exactly as RobotModel::fromString throws it: Code::xml when not well formed;
  /// the first StructureProblem the loader refuses (multiple_parents and cycle as Code::urdf, too_deep
  /// as Code::invalid_value); else urdfdom's rejection (Code::urdf, element "robot", urdfdom's words);
  /// else what the conversion to KDL refuses (unsupported_joint, invalid_value).
  std::optional<ModelError> error;
};

/// \brief Parses \p xml once (model/urdf_parse.hpp); never throws for a defect of the text.
/// \param source names the text in the errors (a file path, or "<string>").
/// \param visit as for checkStructure.
ParsedUrdf parseUrdf(const std::string& xml, const std::string& source, const AttributeVisitor& visit = {});

}  // namespace kuka_kdl::model
