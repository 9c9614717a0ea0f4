// The collision model (collision/collision_model.hpp): the tree's forward kinematics, the bodies posed by it,
// and the pairs of groups the allowed-collision matrix leaves checked.
#include <kuka_kdl/collision/collision_model.hpp>
#include <kuka_kdl/model/mesh_path.hpp>
#include <kuka_kdl/model/robot_model.hpp>

#include "../core/parallel_for.hpp"
#include "fcl_shapes.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace kuka_kdl::collision {

struct CollisionModel::Impl {
  struct Segment {
    int parent = -1;  // index into segments; -1: the root
    KDL::Segment segment;
    int q = -1;      // index into a state, -1 for a fixed joint
    KDL::Frame tip;  // after the joint's motion: KDL::Segment's own f_tip, joint.pose(0)^-1 * getFrameToTip()
  };
  std::string robot;
  std::vector<Segment> segments;          // parents first; segments[0] is the root link
  std::map<std::string, int> link_index;  // link name -> segment
  std::vector<std::string> joint_names;   // by state index
  std::vector<std::pair<double, double>> limits;
  std::vector<std::pair<std::string, std::string>> edges;  // parent link, child link
  std::vector<std::string> bare_moving_links;              // visuals, no collision, moving
  std::vector<Body> bodies;
  std::vector<detail::FclGeometry> fcl;  // per body
  std::vector<int> body_segment;         // per body: its link's segment, -1 for a cell object
  std::vector<std::size_t> body_group;   // per body: index into groups
  std::vector<std::string> groups;
  std::vector<bool> group_object;

  std::size_t groupIndex(const std::string& name) const {
    for (std::size_t i = 0; i < groups.size(); ++i)
      if (groups[i] == name) return i;
    return groups.size();
  }
  void addBody(Body b, int segment, bool object);
  std::vector<KDL::Frame> linkFrames(const KDL::JntArray& q) const;
  std::vector<detail::Posed> posedBodies(const KDL::JntArray& q) const;
};

namespace {

using Impl = CollisionModel::Impl;

// The joint's transform at q. Not KDL::Joint::pose: it caches its last rotation in mutable members, a data
// race when threads share the tree (check() is const and runs on many threads at once).
KDL::Frame jointPose(const KDL::Joint& j, double q) {
  switch (j.getType()) {
    case KDL::Joint::RotAxis:
      return KDL::Frame(KDL::Rotation::Rot2(j.JointAxis(), q), j.JointOrigin());
    case KDL::Joint::TransAxis:
      return KDL::Frame(j.JointOrigin() + j.JointAxis() * q);
    case KDL::Joint::Fixed:
      return KDL::Frame::Identity();
    default: {
      const KDL::Joint copy = j;  // the other kinds (never built from a URDF): a copy of this thread's own
      return copy.pose(q);
    }
  }
}

void buildTree(const model::RobotModel& m, Impl& impl) {
  const KDL::Tree& tree = m.tree();
  std::vector<KDL::SegmentMap::const_iterator> order{tree.getRootSegment()};
  impl.segments.push_back({-1, GetTreeElementSegment(order[0]->second), -1, KDL::Frame::Identity()});
  impl.link_index[order[0]->first] = 0;
  std::map<unsigned, std::string> joint_by_q;
  for (std::size_t i = 0; i < order.size(); ++i) {
    for (const auto& child : GetTreeElementChildren(order[i]->second)) {
      const KDL::Segment& s = GetTreeElementSegment(child->second);
      const bool moving = s.getJoint().getType() != KDL::Joint::Fixed;
      const unsigned q = GetTreeElementQNr(child->second);
      impl.segments.push_back({static_cast<int>(i), s, moving ? static_cast<int>(q) : -1,
                               jointPose(s.getJoint(), 0).Inverse() * s.getFrameToTip()});
      impl.link_index[child->first] = static_cast<int>(order.size());
      impl.edges.emplace_back(order[i]->first, child->first);
      if (moving) joint_by_q[q] = s.getJoint().getName();
      order.push_back(child);
    }
  }
  for (const auto& [q, name] : joint_by_q) {
    impl.joint_names.push_back(name);
    std::pair<double, double> lim{-INFINITY, INFINITY};
    for (const model::JointInfo& j : m.joints())
      if (j.name == name && j.limits.has_position_limits) lim = {j.limits.lower, j.limits.upper};
    impl.limits.push_back(lim);
  }
}

bool finiteFrame(const KDL::Frame& f) {
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(f.p(i))) return false;
    for (int j = 0; j < 3; ++j)
      if (!std::isfinite(f.M(i, j))) return false;
  }
  return true;
}

// One <collision> as a Geometry; a mesh read through the search folders, each file once.
Geometry linkGeometry(const model::CollisionShape& s, const model::MeshSearch& search, const std::string& where,
                      std::map<std::string, std::shared_ptr<const TriangleMesh>>& read) {
  using K = model::CollisionShape::Kind;
  if (s.kind == K::box) return Geometry::box(s.size.x(), s.size.y(), s.size.z());
  if (s.kind == K::sphere) return Geometry::sphere(s.radius);
  if (s.kind == K::cylinder) return Geometry::cylinder(s.radius, s.length);
  const model::MeshPlace place = model::meshPlace(s.mesh_filename, search);
  const std::filesystem::path file = model::firstExisting(place);
  if (file.empty()) throw CollisionError(where + ": mesh '" + s.mesh_filename + "' " + place.not_found, where);
  std::shared_ptr<const TriangleMesh>& mesh = read[file.string()];
  if (!mesh) {
    try {
      mesh = std::make_shared<const TriangleMesh>(readMesh(file.string()));
    } catch (const CollisionError& e) {
      throw CollisionError(where + ": mesh '" + s.mesh_filename + "': " + e.what(), where);
    }
  }
  TriangleMesh scaled = *mesh;
  for (KDL::Vector& v : scaled.vertices)
    v = KDL::Vector(v.x() * s.mesh_scale.x(), v.y() * s.mesh_scale.y(), v.z() * s.mesh_scale.z());
  return Geometry::fromMesh(std::move(scaled), file.string());
}

void addLinkBodies(const model::RobotModel& m, const MeshOptions& options, Impl& impl) {
  std::vector<std::string> packages = options.package_paths;
  if (options.ros_package_path)
    for (const std::string& p : model::rosPackagePath()) packages.push_back(p);
  const std::string urdf = !options.urdf_path.empty() ? options.urdf_path : m.source() == "<string>" ? "-" : m.source();
  model::MeshSearch search;
  try {
    search = model::meshSearch(urdf, packages);
  } catch (const std::invalid_argument& e) {
    throw CollisionError(urdf + ": package path " + e.what(), urdf);
  }
  std::map<std::string, std::shared_ptr<const TriangleMesh>> read;
  for (const model::LinkInfo& link : m.links()) {
    for (std::size_t k = 0; k < link.collisions.size(); ++k) {
      const std::string where = m.source() + ": link '" + link.name + "' <collision> " + std::to_string(k + 1);
      const model::CollisionShape& s = link.collisions[k];
      if (!finiteFrame(s.origin)) throw CollisionError(where + ": the origin is not finite", where);
      Body b{link.name, link.name, s.origin, linkGeometry(s, search, where, read), where};
      if (const std::string p = b.geometry.problem(); !p.empty()) throw CollisionError(where + ": " + p, where);
      impl.addBody(std::move(b), impl.link_index.at(link.name), false);
    }
  }
}

// The links with visuals and no collision geometry below a moving joint.
void findBareLinks(const model::RobotModel& m, Impl& impl) {
  for (const model::LinkInfo& link : m.links()) {
    if (link.visuals.empty() || !link.collisions.empty()) continue;
    bool moving = false;
    for (int s = impl.link_index.at(link.name); s >= 0 && !moving; s = impl.segments[s].parent)
      moving = impl.segments[s].q >= 0;
    if (moving) impl.bare_moving_links.push_back(link.name);
  }
}

}  // namespace

void Impl::addBody(Body b, int segment, bool object) {
  std::size_t g = groupIndex(b.group);
  if (g == groups.size()) {
    groups.push_back(b.group);
    group_object.push_back(object);
  }
  fcl.push_back(detail::toFcl(b.geometry));
  body_segment.push_back(segment);
  body_group.push_back(g);
  bodies.push_back(std::move(b));
}

std::vector<KDL::Frame> Impl::linkFrames(const KDL::JntArray& q) const {
  if (q.rows() != joint_names.size())
    throw std::invalid_argument("a state needs " + std::to_string(joint_names.size()) + " joint values, not " +
                                std::to_string(q.rows()));
  for (unsigned i = 0; i < q.rows(); ++i)
    if (!std::isfinite(q(i))) throw std::invalid_argument("joint '" + joint_names[i] + "' is not finite");
  std::vector<KDL::Frame> f(segments.size());
  for (std::size_t i = 1; i < segments.size(); ++i) {
    const Segment& s = segments[i];
    f[i] = f[static_cast<std::size_t>(s.parent)] *
           jointPose(s.segment.getJoint(), s.q >= 0 ? q(static_cast<unsigned>(s.q)) : 0.0) * s.tip;
  }
  return f;
}

std::vector<detail::Posed> Impl::posedBodies(const KDL::JntArray& q) const {
  const std::vector<KDL::Frame> frames = linkFrames(q);
  std::vector<detail::Posed> out;
  out.reserve(bodies.size());
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const KDL::Frame pose =
        body_segment[b] < 0 ? bodies[b].origin : frames[static_cast<std::size_t>(body_segment[b])] * bodies[b].origin;
    out.push_back(detail::posed(bodies[b].geometry, fcl[b], pose));
  }
  return out;
}

CollisionModel CollisionModel::fromModel(const model::RobotModel& m, const MeshOptions& meshes) {
  CollisionModel c;
  c.impl_ = std::make_shared<Impl>();
  c.impl_->robot = m.name();
  buildTree(m, *c.impl_);
  addLinkBodies(m, meshes, *c.impl_);
  findBareLinks(m, *c.impl_);
  return c;
}

void CollisionModel::attach(const std::string& link, const std::string& name, const Geometry& geometry,
                            const KDL::Frame& origin) {
  const auto it = impl_->link_index.find(link);
  if (it == impl_->link_index.end()) throw std::invalid_argument("tool '" + name + "': no link '" + link + "'");
  if (impl_->link_index.count(name) || impl_->groupIndex(name) < impl_->groups.size())
    throw std::invalid_argument("tool '" + name + "': the name is already a link, tool or object");
  if (geometry.kind == Geometry::Kind::half_space)
    throw std::invalid_argument("tool '" + name + "': a half-space can only be a cell object");
  if (const std::string p = geometry.problem(); !p.empty()) throw std::invalid_argument("tool '" + name + "': " + p);
  if (!finiteFrame(origin)) throw std::invalid_argument("tool '" + name + "': the origin is not finite");
  const int segment = it->second;          // before the copy below: it may free what `it` points into
  impl_ = std::make_shared<Impl>(*impl_);  // copies made before share nothing that changes
  impl_->edges.emplace_back(link, name);
  impl_->addBody(Body{name, link, origin, geometry, "tool '" + name + "'"}, segment, false);
}

void CollisionModel::addObject(const std::string& name, const Geometry& geometry, const KDL::Frame& pose) {
  if (impl_->link_index.count(name) || impl_->groupIndex(name) < impl_->groups.size())
    throw std::invalid_argument("object '" + name + "': the name is already a link, tool or object");
  if (const std::string p = geometry.problem(); !p.empty()) throw std::invalid_argument("object '" + name + "': " + p);
  if (!finiteFrame(pose)) throw std::invalid_argument("object '" + name + "': the pose is not finite");
  impl_ = std::make_shared<Impl>(*impl_);
  impl_->addBody(Body{name, "", pose, geometry, "object '" + name + "'"}, -1, true);
}

const std::string& CollisionModel::robotName() const noexcept {
  return impl_->robot;
}
const std::vector<Body>& CollisionModel::bodies() const noexcept {
  return impl_->bodies;
}
std::vector<std::string> CollisionModel::groups() const {
  return impl_->groups;
}
bool CollisionModel::isObject(const std::string& group) const {
  const std::size_t g = impl_->groupIndex(group);
  return g < impl_->groups.size() && impl_->group_object[g];
}
bool CollisionModel::isFixed(const std::string& group) const {
  for (std::size_t b = 0; b < impl_->bodies.size(); ++b) {
    if (impl_->bodies[b].group != group) continue;
    for (int s = impl_->body_segment[b]; s >= 0; s = impl_->segments[static_cast<std::size_t>(s)].parent)
      if (impl_->segments[static_cast<std::size_t>(s)].q >= 0) return false;
    return true;
  }
  return false;
}

std::vector<std::string> CollisionModel::linksWithoutCollision() const {
  return impl_->bare_moving_links;
}
const std::vector<std::string>& CollisionModel::jointNames() const noexcept {
  return impl_->joint_names;
}
const std::vector<std::pair<double, double>>& CollisionModel::jointLimits() const noexcept {
  return impl_->limits;
}
KDL::JntArray CollisionModel::defaultState() const {
  KDL::JntArray q(static_cast<unsigned>(impl_->limits.size()));
  for (unsigned i = 0; i < q.rows(); ++i) q(i) = std::clamp(0.0, impl_->limits[i].first, impl_->limits[i].second);
  return q;
}

const std::vector<std::pair<std::string, std::string>>& CollisionModel::linkEdges() const noexcept {
  return impl_->edges;
}

KDL::JntArray CollisionModel::stateOf(const model::KinematicChain& chain, const KDL::JntArray& q) const {
  if (q.rows() != chain.dof())
    throw std::invalid_argument("the chain has " + std::to_string(chain.dof()) + " joints, not " +
                                std::to_string(q.rows()));
  KDL::JntArray state(static_cast<unsigned>(impl_->joint_names.size()));
  for (unsigned i = 0; i < chain.dof(); ++i) {
    std::size_t k = 0;
    while (k < impl_->joint_names.size() && impl_->joint_names[k] != chain.joints[i].name) ++k;
    if (k == impl_->joint_names.size())
      throw std::invalid_argument("joint '" + chain.joints[i].name + "' is not a moving joint of the model");
    state(static_cast<unsigned>(k)) = q(i);
  }
  return state;
}

namespace {

PairDistance pairOf(const Impl& impl, std::size_t a, std::size_t b, const detail::Separation& s) {
  PairDistance p;
  const bool swap = impl.bodies[b].group < impl.bodies[a].group;
  p.group_a = impl.bodies[swap ? b : a].group;
  p.group_b = impl.bodies[swap ? a : b].group;
  p.body_a = swap ? b : a;
  p.body_b = swap ? a : b;
  p.distance = s.distance;
  p.point_a = swap ? s.point_b : s.point_a;
  p.point_b = swap ? s.point_a : s.point_b;
  return p;
}

// The checked body pairs: different groups, not both cell objects, not disabled; in group then body order.
std::vector<std::pair<std::size_t, std::size_t>> checkedPairs(const Impl& impl, const AllowedCollisionMatrix& acm) {
  const std::size_t n = impl.groups.size();
  std::vector<std::vector<bool>> on(n, std::vector<bool>(n, false));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      on[i][j] = on[j][i] =
          !(impl.group_object[i] && impl.group_object[j]) && !acm.allowed(impl.groups[i], impl.groups[j]);
  std::vector<std::vector<std::size_t>> members(n);
  for (std::size_t b = 0; b < impl.bodies.size(); ++b) members[impl.body_group[b]].push_back(b);
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (std::size_t gi = 0; gi < n; ++gi)
    for (std::size_t gj = gi + 1; gj < n; ++gj)
      if (on[gi][gj])
        for (const std::size_t a : members[gi])
          for (const std::size_t b : members[gj]) out.emplace_back(a, b);
  return out;
}

// Collision: the pairs in order, those whose bounds overlap tested. Distance: the pairs by their bounds'
// distance (stable: among overlapping pairs the group order stays), each computed unless its bound is above the
// least distance so far, so the first pair found in collision is still the first in group order.
StateCheck checkPosed(const Impl& impl, const std::vector<detail::Posed>& posed,
                      const std::vector<std::pair<std::size_t, std::size_t>>& pairs, Query query) {
  StateCheck out;
  const bool distances = query == Query::distance;
  std::vector<std::pair<double, std::size_t>> order(pairs.size());
  for (std::size_t k = 0; k < pairs.size(); ++k)
    order[k] = {detail::lowerBound(posed[pairs[k].first], posed[pairs[k].second]), k};
  if (distances) {
    out.min_distance = INFINITY;
    std::stable_sort(order.begin(), order.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  }
  for (const auto& [bound, k] : order) {
    if (bound > 0 && (!distances || bound >= out.min_distance)) continue;
    const auto [a, b] = pairs[k];
    const detail::Separation s = detail::separation(posed[a], posed[b], distances);
    if (s.collision && !out.in_collision) {
      out.in_collision = true;
      out.first_collision = pairOf(impl, a, b, s);
      if (!distances) return out;
    }
    if (distances && (!out.closest || s.distance < out.min_distance)) {
      out.closest = pairOf(impl, a, b, s);
      out.min_distance = s.distance;
    }
  }
  return out;
}

}  // namespace

StateCheck CollisionModel::check(const KDL::JntArray& q, const AllowedCollisionMatrix& acm, Query query) const {
  return checkPosed(*impl_, impl_->posedBodies(q), checkedPairs(*impl_, acm), query);
}

CheckedPairs CollisionModel::pairsFor(const AllowedCollisionMatrix& acm) const {
  return {checkedPairs(*impl_, acm), impl_->groups.size()};
}

StateCheck CollisionModel::check(const KDL::JntArray& q, const CheckedPairs& pairs, Query query) const {
  if (pairs.groups != impl_->groups.size())
    throw std::invalid_argument("check: the pairs were made for a model with other groups");
  return checkPosed(*impl_, impl_->posedBodies(q), pairs.bodies, query);
}

std::vector<StateCheck> CollisionModel::checkMany(const std::vector<KDL::JntArray>& states,
                                                  const AllowedCollisionMatrix& acm, Query query,
                                                  unsigned threads) const {
  const auto pairs = checkedPairs(*impl_, acm);
  std::vector<StateCheck> out(states.size());
  core::detail::parallelFor(states.size(), threads, 16, [&](std::size_t b, std::size_t e, unsigned) {
    for (std::size_t i = b; i < e; ++i) out[i] = checkPosed(*impl_, impl_->posedBodies(states[i]), pairs, query);
  });
  return out;
}

KDL::Frame CollisionModel::linkPose(const KDL::JntArray& q, const std::string& link) const {
  const auto it = impl_->link_index.find(link);
  if (it == impl_->link_index.end()) throw std::invalid_argument("no link '" + link + "'");
  return impl_->linkFrames(q)[static_cast<std::size_t>(it->second)];
}

PairDistance CollisionModel::pairDistance(const KDL::JntArray& q, std::size_t a, std::size_t b) const {
  if (a >= impl_->bodies.size() || b >= impl_->bodies.size() || a == b)
    throw std::invalid_argument("pairDistance: two different body indices below " +
                                std::to_string(impl_->bodies.size()) + " are needed");
  const std::vector<detail::Posed> posed = impl_->posedBodies(q);
  return pairOf(*impl_, a, b, detail::separation(posed[a], posed[b], true));
}

}  // namespace kuka_kdl::collision
