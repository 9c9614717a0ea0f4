// The collision geometry checks (collision.*): meshes that cannot be read, shapes no body can have, moving
// links drawn but without collision geometry, and non-adjacent links that overlap at the zero configuration.
#include <kuka_kdl/collision/collision_model.hpp>
#include <kuka_kdl/core/format.hpp>
#include <kuka_kdl/model/mesh_path.hpp>

#include "checks.hpp"

namespace kuka_kdl::validation::detail {

namespace {

// collision.mesh_unreadable for every collision mesh that cannot be found or read; true if all can.
bool checkMeshes(const model::RobotModel& model, Report& report) {
  const model::MeshSearch search =
      model::meshSearch(model.source() == "<string>" ? "-" : model.source(), model::rosPackagePath());
  bool all = true;
  for (const model::LinkInfo& link : model.links())
    for (std::size_t k = 0; k < link.collisions.size(); ++k) {
      const model::CollisionShape& s = link.collisions[k];
      if (s.kind != model::CollisionShape::Kind::mesh) continue;
      const std::string el = linkElement(link.name) + " <collision> " + std::to_string(k + 1);
      const model::MeshPlace place = model::meshPlace(s.mesh_filename, search);
      const std::filesystem::path file = model::firstExisting(place);
      std::string problem = file.empty() ? place.not_found : "";
      if (problem.empty()) try {
          collision::readMesh(file.string());
        } catch (const collision::CollisionError& e) {
          problem = std::string("cannot be read: ") + e.what();
        }
      if (problem.empty()) continue;
      report.add("collision.mesh_unreadable", el, "mesh '" + core::printableText(s.mesh_filename) + "' " + problem);
      all = false;
    }
  return all;
}

// Every pair of groups that the adjacency leaves checked and that overlaps at the zero configuration.
void checkZeroState(const collision::CollisionModel& cm, Report& report) {
  const KDL::JntArray q = cm.defaultState();
  const collision::AllowedCollisionMatrix acm = collision::adjacentPairs(cm);
  const std::vector<collision::Body>& bodies = cm.bodies();
  std::map<std::pair<std::string, std::string>, double> deepest;  // pair -> penetration depth
  for (std::size_t a = 0; a < bodies.size(); ++a)
    for (std::size_t b = a + 1; b < bodies.size(); ++b) {
      if (acm.allowed(bodies[a].group, bodies[b].group)) continue;
      const collision::PairDistance d = cm.pairDistance(q, a, b);
      if (d.distance >= 0) continue;
      double& depth = deepest[{d.group_a, d.group_b}];
      depth = std::max(depth, -d.distance);
    }
  for (const auto& [pair, depth] : deepest)
    report.add("collision.self_at_zero", linkElement(pair.first),
               "links '" + core::printableText(pair.first) + "' and '" + core::printableText(pair.second) +
                   "' are in collision at the zero configuration (depth " + core::fixed(1000 * depth, 1) +
                   " mm) but not adjacent: check their collision shapes, or disable the pair in an SRDF");
  const collision::StateCheck s = cm.check(q, acm);
  if (s.closest && s.min_distance >= 0)
    report.add("collision.model", "",
               std::to_string(cm.groups().size()) + " links with collision geometry, " + std::to_string(bodies.size()) +
                   " shapes; least distance of non-adjacent links at the zero "
                   "configuration " +
                   core::fixed(1000 * s.min_distance, 1) + " mm ('" + core::printableText(s.closest->group_a) +
                   "' - '" + core::printableText(s.closest->group_b) + "')");
}

}  // namespace

void checkCollisions(const model::RobotModel& model, Report& report) {
  if (!checkMeshes(model, report)) return;
  collision::MeshOptions meshes;
  std::optional<collision::CollisionModel> cm;
  try {
    cm = collision::CollisionModel::fromModel(model, meshes);
  } catch (const collision::CollisionError& e) {
    report.add("collision.bad_shape", "", e.what());
    return;
  }
  for (const std::string& link : cm->linksWithoutCollision())
    report.add("collision.no_geometry", linkElement(link),
               "moving link '" + core::printableText(link) +
                   "' has visuals but no collision geometry: collision checks cannot see it");
  if (!cm->bodies().empty()) checkZeroState(*cm, report);
}

}  // namespace kuka_kdl::validation::detail
