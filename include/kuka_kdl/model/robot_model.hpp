/// \file
/// \brief A URDF robot model loaded into a KDL::Tree, with what KDL does not keep (joint limits,
///        link inertials as written, warnings) beside it.
///
/// Namespace kuka_kdl::model. Only this module and the validation module touch urdfdom, and only in
/// src/: no urdfdom type appears in a public header (model/urdf_parse.hpp hands urdfdom's model on as
/// an opaque pointer to a forward-declared type).
#pragma once

#include <kuka_kdl/core/error.hpp>

#include <kdl/chain.hpp>
#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/tree.hpp>

#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace kuka_kdl::model {

/// \brief Error thrown by the model loader. Names the source (file or "<string>"), the URDF element
///        at fault ("joint 'a3'", "link 'link_2'", "robot") and what is wrong.
///
/// what() is "SOURCE: ELEMENT: DETAIL" (without ": ELEMENT" when there is no element); where() (from
/// core::InputError) is "SOURCE: ELEMENT" (or "SOURCE").
class ModelError : public core::InputError {
 public:
  enum class Code {
    io,                 ///< the file cannot be read
    xml,                ///< not well-formed XML, or no <robot> element
    urdf,               ///< urdfdom rejected the document (missing attribute, broken tree, ...)
    unsupported_joint,  ///< floating or planar joint: KDL has no such joint
    invalid_value,      ///< NaN/Inf, zero-length axis or another value no KDL chain can hold
    no_such_link,       ///< a requested chain end is not a link of the model
    no_chain,           ///< no chain between the requested links
  };

  ModelError(Code code, std::string source, std::string element, std::string detail);

  Code code() const noexcept { return code_; }
  const std::string& source() const noexcept { return source_; }    ///< file path or "<string>"
  const std::string& element() const noexcept { return element_; }  ///< e.g. "joint 'a3'"
  const std::string& detail() const noexcept { return detail_; }

 private:
  Code code_;
  std::string source_;
  std::string element_;
  std::string detail_;
};

/// \brief Short stable name of an error code ("io", "xml", ...), for reports and JSON.
const char* toString(ModelError::Code code) noexcept;

/// \brief Joint types a KDL chain can represent. URDF floating and planar joints are refused.
enum class JointType { revolute, continuous, prismatic, fixed };

const char* toString(JointType type) noexcept;

/// \brief The limits of one joint as written in the URDF.
/// \note Units: rad, rad/s, N·m for revolute joints; m, m/s, N for prismatic ones. "No limit" is
///       ±infinity (never numeric_limits::min()). A continuous joint has no position limits.
struct JointLimits {
  static constexpr double inf = std::numeric_limits<double>::infinity();
  bool has_limit_element = false;    ///< a <limit> element was present
  bool has_position_limits = false;  ///< lower/upper are meaningful (revolute, prismatic)
  double lower = -inf;
  double upper = inf;
  double velocity = inf;
  double effort = inf;
};

/// \brief One URDF joint, as written.
struct JointInfo {
  std::string name;
  JointType type = JointType::fixed;
  std::string parent_link;
  std::string child_link;
  KDL::Frame origin;                        ///< parent link frame -> joint frame (<origin>)
  KDL::Vector axis = KDL::Vector(1, 0, 0);  ///< in the joint frame, as written (<axis>)
  JointLimits limits;

  bool movable() const noexcept { return type != JointType::fixed; }
};

/// \brief A link's <inertial> exactly as written (inertia about the centre of mass, in the frame
///        given by origin.M; kdl_parser rotates it into the link frame).
struct InertialInfo {
  double mass = 0;
  KDL::Frame origin;  ///< link frame -> inertial frame; origin.p is the centre of mass
  double ixx = 0, ixy = 0, ixz = 0, iyy = 0, iyz = 0, izz = 0;
};

/// \brief Collision primitive of a link, for plausibility checks (mesh extents are unknown).
struct CollisionShape {
  enum class Kind { box, cylinder, sphere, mesh } kind = Kind::box;
  KDL::Frame origin;                              ///< link frame -> shape frame
  KDL::Vector size;                               ///< box edge lengths
  double radius = 0;                              ///< cylinder, sphere
  double length = 0;                              ///< cylinder (along the shape's z)
  std::string mesh_filename;                      ///< mesh: the filename attribute as written
  KDL::Vector mesh_scale = KDL::Vector(1, 1, 1);  ///< mesh: the scale attribute
};

/// \brief A <visual> of a link: its geometry (as a CollisionShape) and its material's colour.
struct VisualShape {
  CollisionShape geometry;
  std::string material;  ///< the material name, empty if none
  bool has_color = false;
  double rgba[4] = {0.7, 0.7, 0.7, 1.0};  ///< the material's colour when \c has_color
};

/// \brief One URDF link.
struct LinkInfo {
  std::string name;
  std::string parent_joint;  ///< empty for the root link
  std::optional<InertialInfo> inertial;
  std::vector<CollisionShape> collisions;
  std::vector<VisualShape> visuals;  ///< the <visual> elements, in order (for viewers)
};

/// \brief A KDL chain between two links, with the URDF data of its movable joints in chain order.
/// \note A segment walked from child to parent (tip above base in the tree) has its joint axis
///       reversed and its transform inverted by KDL::Tree::getChain, so a joint value means the same
///       physical angle either way and the URDF limits apply unchanged; \c reversed says which.
struct KinematicChain {
  std::string base;
  std::string tip;
  KDL::Chain chain;
  std::vector<JointInfo> joints;  ///< one per movable segment of \c chain, same order
  std::vector<bool> reversed;     ///< per movable joint: walked against the URDF direction

  unsigned int dof() const noexcept { return chain.getNrOfJoints(); }
  KDL::JntArray lowerLimits() const;     ///< -inf where a joint has no position limit
  KDL::JntArray upperLimits() const;     ///< +inf where a joint has no position limit
  KDL::JntArray velocityLimits() const;  ///< +inf where none is given
  std::vector<std::string> jointNames() const;
};

/// \brief A robot model: the KDL::Tree that kdl_parser would build from the URDF, plus the URDF
///        data KDL does not keep.
///
/// The tree is built exactly as kdl_parser::treeFromUrdfModel does: one segment per non-root link,
/// named after the link, hooked to the parent link's segment; revolute and continuous joints become
/// KDL::Joint::RotAxis, prismatic TransAxis, fixed None, with origin and axis expressed in the parent
/// link frame; the segment's f_tip is the joint's <origin>; the <inertial> is converted with its
/// <origin> rotation applied to the inertia; the root link's inertia is dropped (KDL cannot hold it)
/// and a warning says so. Unlike kdl_parser, joint types KDL cannot represent are refused instead of
/// silently turned into fixed joints.
///
/// A RobotModel is immutable after loading; const access from several threads is safe.
class RobotModel {
 public:
  /// Deeper trees are refused with ModelError::Code::invalid_value (KDL::Tree copies recursively, so a
  /// very deep tree would overflow the stack; real robots are a few dozen links deep).
  static constexpr std::size_t kMaxTreeDepth = 1000;

  /// \brief Load a URDF file (read by readUrdfFile). \throws ModelError (io, xml, urdf,
  ///        unsupported_joint, invalid_value).
  static RobotModel fromFile(const std::string& path);
  /// \brief Load URDF text; \p source names it in messages. \throws ModelError: the first problem
  ///        found (model::parseUrdf, model/urdf_parse.hpp, gives all of them without throwing).
  static RobotModel fromString(const std::string& urdf_xml, const std::string& source = "<string>");

  const std::string& name() const noexcept { return name_; }      ///< <robot name>
  const std::string& source() const noexcept { return source_; }  ///< file path or "<string>"
  const std::string& rootLink() const noexcept { return root_link_; }
  const KDL::Tree& tree() const noexcept { return tree_; }
  const std::vector<LinkInfo>& links() const noexcept { return links_; }     ///< tree order
  const std::vector<JointInfo>& joints() const noexcept { return joints_; }  ///< tree order
  /// Non-fatal remarks made while loading (e.g. the root link's inertia that KDL ignores).
  const std::vector<std::string>& warnings() const noexcept { return warnings_; }

  const LinkInfo* findLink(const std::string& name) const noexcept;
  const JointInfo* findJoint(const std::string& name) const noexcept;

  /// \brief The chain from \p base to \p tip (either may be above the other in the tree).
  /// \throws ModelError (no_such_link, no_chain).
  KinematicChain chain(const std::string& base = "base_link", const std::string& tip = "tool0") const;

  /// \brief The ends of the chain that kuka-kdl fk, ik and validate use when the user names none.
  struct ChainEnds {
    std::string base;  ///< the given base; else "base_link" if the model has it; else the root link
    std::string tip;   ///< the given tip; else "tool0" if the model has it; else the leaf that ends the
                       ///< serial chain below \c base; empty when the tree branches below it
    std::vector<std::string> candidates;  ///< when \c tip is empty: the leaves below \c base, sorted
                                          ///< (none if \c base is not a link)
  };
  /// \brief Fills in the ends the caller left empty (a given name is returned as is, even if it is not
  ///        a link: chain() then reports it).
  ChainEnds defaultChainEnds(const std::string& base = "", const std::string& tip = "") const;

  /// \brief The ends of a chain that carries a tool or a payload (kuka-kdl weld, trajectory, dynamics): as
  ///        defaultChainEnds, but the tip "flange" when none is given and the model has that link (KUKA's and
  ///        ROS-Industrial's flange frame, x out of the flange: the frame the default torch and payloads are
  ///        given in).
  ChainEnds toolChainEnds(const std::string& base = "", const std::string& tip = "") const;

  /// \brief The chain between the ends of defaultChainEnds(base, tip): what kuka-kdl and Python's
  ///        RobotModel.chain() take when the user names no end (one function, one message).
  /// \throws ModelError Code::no_chain, element the base link, when no tip is given, the model has no
  ///         'tool0' and the tree branches below the base: "no 'tool0' and the tree branches below
  ///         'l1': give the tip link (one of camera, l2)"; and chain()'s errors.
  KinematicChain defaultChain(const std::string& base = "", const std::string& tip = "") const;

 private:
  RobotModel() = default;
  friend class RobotModelBuilder;

  std::string name_;
  std::string source_;
  std::string root_link_;
  KDL::Tree tree_;
  std::vector<LinkInfo> links_;
  std::vector<JointInfo> joints_;
  std::vector<std::string> warnings_;
};

/// \brief The whole of the URDF file \p path (core::readFile, capped at core::kUrdfCap; "-" is standard
///        input; a directory, FIFO, device or socket is refused without blocking).
/// \throws ModelError with Code::io, source \p path and the reason as detail ("no such file", "is a
///         FIFO (named pipe); give a regular file (or '-' for stdin)", "larger than 256 MiB, the cap on
///         this input", "cannot open (Permission denied)", "read error (...)").
std::string readUrdfFile(const std::string& path);

}  // namespace kuka_kdl::model

// Top-level names (docs/architecture.md "Namespaces")
namespace kuka_kdl {
using model::KinematicChain;
using model::ModelError;
using model::RobotModel;
}  // namespace kuka_kdl
