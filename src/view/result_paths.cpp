// The path of the page from the weld job's and trajectory study's results themselves, in full precision
// (path_files.cpp reads the same back from the files, to their precision).
#include <kuka_kdl/view/cell_view.hpp>

#include <nlohmann/json.hpp>

namespace kuka_kdl::view {

namespace {

// As KRL writes motion types (the files' "ptp" read back upper-cased).
std::string krlMotion(task::Motion m) {
  return m == task::Motion::lin ? "LIN" : "PTP";
}

std::vector<double> values(const KDL::JntArray& q) {
  return std::vector<double>(q.data.data(), q.data.data() + q.rows());
}

PathPoint weldPoint(const task::WeldPoint& p, const task::WeldProgram& program) {
  PathPoint pt;
  pt.index = p.index;
  pt.motion = krlMotion(p.motion);
  pt.description = program.points.at(static_cast<std::size_t>(p.index - 1)).description;
  pt.errata = p.paper.errata;
  pt.target = p.target;
  if (p.q.rows() == 6) {  // a solved point, as summary.json has q, status and turn only for those
    pt.q = values(p.q);
    pt.status = p.status;
    pt.turn = p.turn;
  }
  return pt;
}

// The label trajectoryPathFromFiles makes of summary.json's from and to (nlohmann's compact arrays).
std::string studyLabel(const task::StudyOptions& options) {
  const auto vec = [](const KDL::Vector& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}).dump(); };
  return "trajectory study " + vec(options.from) + " -> " + vec(options.to);
}

std::optional<ContactView> contactView(const std::optional<task::PathContact>& c) {
  if (!c) return std::nullopt;
  return ContactView{c->sample, c->t, c->group_a, c->group_b, c->distance};
}

PathCollisionsView collisionsView(const task::PathCollisions& c, std::size_t samples) {
  PathCollisionsView v;
  if (!c.checked || c.sample_clearance.size() != samples) return v;  // as weld_path.csv has no columns then
  v.checked = true;
  v.clearance = c.sample_clearance;
  v.collision = c.sample_collision;
  v.pairs = c.pair_names;
  v.first = contactView(c.first);
  v.least = contactView(c.clearance);
  return v;
}

// A program's shape in the base (\p placement composes a frame=workpiece one) or, for a tool shape, the flange.
ShapeView shapeView(const task::CellShape& s, const KDL::Frame& placement) {
  ShapeView v;
  v.name = s.name;
  v.shape = s.shape;
  v.size = s.size;
  v.mesh_file = s.mesh_file;
  v.pose = s.frame == task::CellShape::Frame::workpiece ? placement * s.pose : s.pose;
  return v;
}

}  // namespace

PathView pathOf(const task::WeldResult& result, const task::WeldProgram& program, const task::WeldCell& cell,
                const std::string& program_label) {
  PathView v;
  v.kind = "weld";
  v.label = program_label;
  v.workpiece = cell.placement;
  v.tool = cell.tool;
  v.payload = cell.payload;
  for (const task::WeldPoint& p : result.points) v.points.push_back(weldPoint(p, program));
  for (const task::WeldSample& s : result.samples) {
    PathSample ps;
    ps.t = s.t;
    ps.motion = krlMotion(result.segments.at(static_cast<std::size_t>(s.segment)).motion);
    ps.segment = s.segment;
    ps.tcp = s.tcp.p;
    ps.q = values(s.q);
    v.samples.push_back(std::move(ps));
  }
  v.collisions = collisionsView(result.collisions, result.samples.size());
  for (const task::CellShape& s : program.objects) v.objects.push_back(shapeView(s, cell.placement));
  for (const task::CellShape& s : program.tool_shapes) v.tool_shapes.push_back(shapeView(s, cell.placement));
  v.allowed = program.allowed_collisions;
  return v;
}

PathView pathOf(const task::StudyResult& result, const task::StudyOptions& options) {
  PathView v;
  v.kind = "trajectory";
  v.label = studyLabel(options);
  for (const task::StudySample& s : result.samples) {
    PathSample ps;
    ps.t = s.t;
    ps.tcp = s.desired.p;
    ps.q = values(s.q);
    v.samples.push_back(std::move(ps));
  }
  return v;
}

}  // namespace kuka_kdl::view
