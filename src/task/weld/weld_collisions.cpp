// Stage 6 of the weld job: the cell's collision model (the robot, the torch's shapes, the program's objects)
// and every path sample checked against it (task/weld_stages.hpp).
#include <kuka_kdl/task/weld_stages.hpp>

#include <cmath>
#include <map>
#include <set>
#include <stdexcept>

namespace kuka_kdl::task {

namespace {

std::string lineOf(const WeldProgram& program, const CellShape& s) {
  return program.source + ":" + std::to_string(s.line);
}

}  // namespace

collision::Geometry cellGeometry(const CellShape& s) {
  const auto sizes = [&](std::size_t n) {
    if (s.size.size() != n)
      throw std::invalid_argument("shape '" + s.name + "': a " + s.shape + " needs " + std::to_string(n) +
                                  " sizes, not " + std::to_string(s.size.size()));
  };
  if (s.shape == "box") {
    sizes(3);
    return collision::Geometry::box(s.size[0], s.size[1], s.size[2]);
  }
  if (s.shape == "cylinder") {
    sizes(2);
    return collision::Geometry::cylinder(s.size[0], s.size[1]);
  }
  if (s.shape == "sphere") {
    sizes(1);
    return collision::Geometry::sphere(s.size[0]);
  }
  if (s.shape == "half_space") return collision::Geometry::halfSpace();
  if (s.shape == "mesh") return collision::Geometry::fromMesh(collision::readMesh(s.mesh_file), s.mesh_file);
  throw std::invalid_argument("shape '" + s.name + "': unknown shape '" + s.shape + "'");
}

core::Result weldCollisionModel(const WeldProgram& program, const WeldCell& cell, const std::string& tool_link,
                                collision::CollisionModel& model, collision::AllowedCollisionMatrix& acm) {
  if (!cell.collision)
    return core::Result::failure(core::Outcome::invalid_input, "no collision model", "cell.collision");
  model = *cell.collision;
  const CellShape* at = nullptr;
  try {
    for (const CellShape& s : program.tool_shapes) {
      at = &s;
      model.attach(tool_link, s.name, cellGeometry(s), s.pose);
    }
    for (const CellShape& s : program.objects) {
      at = &s;
      model.addObject(s.name, cellGeometry(s),
                      s.frame == CellShape::Frame::workpiece ? cell.placement * s.pose : s.pose);
    }
  } catch (const std::exception& e) {  // CollisionError (a mesh) or invalid_argument (a name, a shape)
    return core::Result::failure(core::Outcome::invalid_input, e.what(), lineOf(program, *at));
  }
  acm = cell.acm;
  for (const collision::DisabledPair& p : collision::adjacentPairs(model).pairs())
    acm.disable(p.link1, p.link2, p.reason);
  const std::vector<std::string> groups = model.groups();
  const std::set<std::string> known(groups.begin(), groups.end());
  for (const auto& [a, b] : program.allowed_collisions) {
    for (const std::string& g : {a, b})
      if (!known.count(g))
        return core::Result::failure(
            core::Outcome::invalid_input,
            "allow_collision: '" + g + "' is no link with collision geometry, tool shape or object", program.source);
    acm.disable(a, b, collision::AcmReason::user);
  }
  return core::Result::success();
}

namespace {

PathContact contactAt(const WeldSample& s, std::size_t i, const collision::PairDistance& p) {
  PathContact c;
  c.sample = i;
  c.t = s.t;
  c.segment = s.segment;
  c.group_a = p.group_a;
  c.group_b = p.group_b;
  c.distance = p.distance;
  c.point = p.point_a;
  return c;
}

}  // namespace

PathCollisions checkWeldCollisions(const collision::CollisionModel& model, const collision::AllowedCollisionMatrix& acm,
                                   const KinematicChain& chain, const std::vector<WeldSample>& samples,
                                   unsigned threads, collision::Query query) {
  PathCollisions out;
  out.checked = true;
  for (const std::string& g : model.groups())
    if (model.isObject(g)) out.objects.push_back(g);
  for (const collision::Body& b : model.bodies())
    if (b.element.rfind("tool '", 0) == 0 && (out.tool.empty() || out.tool.back() != b.group))
      out.tool.push_back(b.group);
  std::vector<KDL::JntArray> states;
  states.reserve(samples.size());
  for (const WeldSample& s : samples) states.push_back(model.stateOf(chain, s.q));
  const std::vector<collision::StateCheck> checks = model.checkMany(states, acm, query, threads);
  out.samples = checks.size();
  out.sample_clearance.assign(checks.size(), INFINITY);
  out.sample_collision.assign(checks.size(), -1);
  std::map<std::pair<std::string, std::string>, int> pair_index;
  for (std::size_t i = 0; i < checks.size(); ++i) {
    const collision::StateCheck& c = checks[i];
    out.sample_clearance[i] = c.min_distance;
    if (c.in_collision) {
      ++out.colliding;
      if (!out.first) out.first = contactAt(samples[i], i, *c.first_collision);
      const auto key = std::make_pair(c.first_collision->group_a, c.first_collision->group_b);
      const auto [it, added] = pair_index.emplace(key, static_cast<int>(out.pair_names.size()));
      if (added) out.pair_names.push_back(key);
      out.sample_collision[i] = it->second;
    }
    if (c.closest && (!out.clearance || c.min_distance < out.clearance->distance))
      out.clearance = contactAt(samples[i], i, *c.closest);
  }
  const std::vector<std::string> groups = model.groups();
  for (std::size_t i = 0; i < groups.size(); ++i)
    for (std::size_t j = i + 1; j < groups.size(); ++j)
      out.pairs += !(model.isObject(groups[i]) && model.isObject(groups[j])) && !acm.allowed(groups[i], groups[j]);
  return out;
}

}  // namespace kuka_kdl::task
