// The collision check of the page's initial slider state (kuka-kdl view --joints): FCL through
// collision::CollisionModel, as the weld job checks its path (the page itself has no collision code).
#include <kuka_kdl/task/weld_stages.hpp>
#include <kuka_kdl/view/cell_view.hpp>

#include <stdexcept>

namespace kuka_kdl::view {

namespace {

// The library's reading of a declared shape (task::cellGeometry), for a shape the page was given.
collision::Geometry geometryOf(const ShapeView& s) {
  task::CellShape c;
  c.name = s.name;
  c.shape = s.shape;
  c.size = s.size;
  c.mesh_file = s.mesh_file;
  return task::cellGeometry(c);
}

std::string names(const std::vector<ShapeView>& shapes) {
  std::string out;
  for (const ShapeView& s : shapes) out += (out.empty() ? "" : ", ") + s.name;
  return out.empty() ? std::string("none") : out;
}

}  // namespace

StateCollisionsView stateCollisions(const collision::CollisionModel& robot, const model::KinematicChain& chain,
                                    const std::vector<double>& q, const PathView* path) {
  collision::CollisionModel model = robot;
  StateCollisionsView out;
  out.q = q;
  out.checked = "self-collision (adjacent links not checked)";
  if (path) {
    for (const ShapeView& s : path->tool_shapes) model.attach(chain.tip, s.name, geometryOf(s), s.pose);
    for (const ShapeView& s : path->objects) model.addObject(s.name, geometryOf(s), s.pose);
    out.checked += "; tool shapes: " + names(path->tool_shapes) + "; objects: " + names(path->objects);
  }
  collision::AllowedCollisionMatrix acm = collision::adjacentPairs(model);
  if (path)
    for (const auto& [a, b] : path->allowed) acm.disable(a, b, collision::AcmReason::user);
  KDL::JntArray qc(static_cast<unsigned>(q.size()));
  for (std::size_t i = 0; i < q.size(); ++i) qc(static_cast<unsigned>(i)) = q[i];
  const KDL::JntArray state = model.stateOf(chain, qc);
  const collision::StateCheck c = model.check(state, acm, collision::Query::distance);
  if (c.closest) out.least = ContactView{0, 0, c.closest->group_a, c.closest->group_b, c.closest->distance};
  // Every pair in collision: check() names the first; disabled, the next check names the next one.
  collision::AllowedCollisionMatrix rest = acm;
  const std::size_t groups = model.groups().size(), most = groups * groups;
  for (collision::StateCheck k = c; k.in_collision && k.first_collision && out.pairs.size() < most;
       k = model.check(state, rest, collision::Query::collision)) {
    out.pairs.emplace_back(k.first_collision->group_a, k.first_collision->group_b);
    rest.disable(k.first_collision->group_a, k.first_collision->group_b, collision::AcmReason::user);
  }
  return out;
}

}  // namespace kuka_kdl::view
