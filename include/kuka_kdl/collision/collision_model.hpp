/// \file
/// \brief The collision model of a robot (namespace kuka_kdl::collision): every link's <collision> shapes posed
///        by the forward kinematics of the KDL tree, tools attached to links and objects fixed in the cell, with
///        FCL (the Flexible Collision Library) answering "in collision?" and "how far apart?" per state.
///
/// Collision groups: every link with collision geometry (its name), every attached tool and every cell object
/// (their names; no two groups share a name). The allowed-collision matrix (collision/acm.hpp) disables pairs
/// of groups. Distances are in metres, signed: negative is the penetration depth of a pair in collision.
#pragma once

#include <kuka_kdl/collision/acm.hpp>
#include <kuka_kdl/collision/geometry.hpp>

#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>

#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace kuka_kdl::model {
class RobotModel;
struct KinematicChain;
}  // namespace kuka_kdl::model

namespace kuka_kdl::collision {

/// \brief One shape of a group.
struct Body {
  std::string group;    ///< the link, tool or object it belongs to
  std::string link;     ///< the link it moves with; empty: fixed in the cell (the root link's frame)
  KDL::Frame origin;    ///< link frame (the root's for a cell object) -> shape frame
  Geometry geometry;    ///< the shape
  std::string element;  ///< where it was declared ("link 'link_2' <collision> 1", "object 'table'")
};

/// \brief Where the meshes of a URDF's <collision> elements are looked for (model/mesh_path.hpp).
struct MeshOptions {
  std::string urdf_path;  ///< the URDF file (relative meshes are beside it); default: the model's source
  std::vector<std::string> package_paths;  ///< roots for package:// names, searched first
  bool ros_package_path = true;            ///< then the roots in $ROS_PACKAGE_PATH
};

/// \brief A pair of groups and how far apart they are in one state.
struct PairDistance {
  std::string group_a, group_b;                               ///< group_a < group_b (byte order)
  std::size_t body_a = 0, body_b = 0;                         ///< indices into CollisionModel::bodies()
  double distance = std::numeric_limits<double>::infinity();  ///< m; < 0: penetration depth
  KDL::Vector point_a, point_b;  ///< the closest points (in collision: a contact point), root frame
};

/// \brief The answer for one state.
struct StateCheck {
  bool in_collision = false;
  std::optional<PairDistance> first_collision;  ///< the first pair in collision (pairs in group order)
  std::optional<PairDistance> closest;          ///< with distances: the pair of least signed distance
  /// with distances: closest->distance (+inf if no pair is checked); without: NaN
  double min_distance = std::numeric_limits<double>::quiet_NaN();
};

/// \brief What check() computes.
enum class Query {
  collision,  ///< in collision yes/no and the first pair (stops at the first pair in collision)
  distance,   ///< also the least signed distance over all checked pairs, with the pair and its points
};

/// \brief The body pairs a matrix leaves checked, made once for many checks (CollisionModel::pairsFor); valid
///        for the model that made it (and copies of it without added groups).
struct CheckedPairs {
  std::vector<std::pair<std::size_t, std::size_t>> bodies;  ///< indices into bodies(), in group order
  std::size_t groups = 0;                                   ///< the model's group count when made
};

/// \brief A robot's collision model. Immutable once built, except by attach() and addObject(); const access
///        from several threads is safe (check() keeps no state).
class CollisionModel {
 public:
  /// \brief Every <collision> of every link of \p model (mesh files read with readMesh, scaled).
  /// \throws CollisionError naming the link and the element: a mesh that cannot be found or read, a shape of
  ///         zero size, a non-finite number.
  static CollisionModel fromModel(const model::RobotModel& model, const MeshOptions& meshes = {});

  /// \brief Attaches tool group \p name to \p link: \p geometry at \p origin in the link's frame. It moves with
  ///        the link and is adjacent to it (adjacentPairs).
  /// \throws std::invalid_argument: no such link, a name already used, a bad shape (Geometry::problem).
  void attach(const std::string& link, const std::string& name, const Geometry& geometry, const KDL::Frame& origin);
  /// \brief Adds cell object \p name: \p geometry at \p pose in the root link's frame.
  /// \throws std::invalid_argument: a name already used, a bad shape.
  void addObject(const std::string& name, const Geometry& geometry, const KDL::Frame& pose);

  const std::string& robotName() const noexcept;
  const std::vector<Body>& bodies() const noexcept;
  /// Every group: the links with geometry (tree order), the tools, the objects.
  std::vector<std::string> groups() const;
  bool isObject(const std::string& group) const;  ///< a cell object (fixed in the cell)
  /// A group that no joint moves: a cell object, or a link (or a tool on it) fixed to the root link.
  bool isFixed(const std::string& group) const;
  /// The links of the model that have visuals but no collision geometry and move (a joint not fixed above them).
  std::vector<std::string> linksWithoutCollision() const;
  /// The moving joints of the tree, in the order of a state's values (KDL's tree numbering).
  const std::vector<std::string>& jointNames() const noexcept;
  /// Per joint of jointNames(): its position limits (±inf where none).
  const std::vector<std::pair<double, double>>& jointLimits() const noexcept;
  /// The default state: every joint at 0, or its nearest limit (the matrix's "Default", the CLI's state).
  KDL::JntArray defaultState() const;
  /// The links joined by a joint (parent, child), with whether each has collision geometry: for adjacentPairs.
  const std::vector<std::pair<std::string, std::string>>& linkEdges() const noexcept;

  /// \brief A state (one value per jointNames()) from a chain's joint values; joints off the chain are at 0.
  /// \throws std::invalid_argument if the chain has a joint the model does not, or q's size is not its dof.
  KDL::JntArray stateOf(const model::KinematicChain& chain, const KDL::JntArray& q) const;

  /// \brief The groups' pairs that \p acm does not disable, in state \p q. \p q must have jointNames().size()
  ///        finite values (std::invalid_argument otherwise).
  StateCheck check(const KDL::JntArray& q, const AllowedCollisionMatrix& acm, Query query = Query::distance) const;
  /// \brief The pairs \p acm leaves checked: check(q, pairsFor(acm)) is check(q, acm) without working them out.
  CheckedPairs pairsFor(const AllowedCollisionMatrix& acm) const;
  /// \brief check() with pairs made by pairsFor (std::invalid_argument if made for a model with other groups).
  StateCheck check(const KDL::JntArray& q, const CheckedPairs& pairs, Query query = Query::distance) const;
  /// \brief check() of every state, on \p threads workers (0: all cores); the results do not depend on threads.
  std::vector<StateCheck> checkMany(const std::vector<KDL::JntArray>& states, const AllowedCollisionMatrix& acm,
                                    Query query = Query::distance, unsigned threads = 0) const;

  /// \brief The pose of \p link in state \p q, in the root link's frame (the forward kinematics the bodies are
  ///        posed by). \throws std::invalid_argument for an unknown link or a bad state.
  KDL::Frame linkPose(const KDL::JntArray& q, const std::string& link) const;

  /// \brief The signed distance of bodies \p a and \p b (indices into bodies()) in state \p q, with the points.
  PairDistance pairDistance(const KDL::JntArray& q, std::size_t a, std::size_t b) const;

  struct Impl;

 private:
  std::shared_ptr<Impl> impl_;
};

}  // namespace kuka_kdl::collision
