// The output files of `kuka-kdl weld --out` and `kuka-kdl trajectory` read back into a PathView.
#include <kuka_kdl/view/cell_view.hpp>

#include <kuka_kdl/conventions/kuka_pose.hpp>

#include <nlohmann/json.hpp>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>

namespace kuka_kdl::view {

namespace {

using Json = nlohmann::json;

// "ptp" -> "PTP": motion types as KRL writes them.
std::string upper(std::string s) {
  for (char& c : s)
    if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
  return s;
}

[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw ViewInputError(where + ": " + what, where);
}

Json parseJson(const std::string& text, const std::string& where) {
  Json j = Json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) fail(where, "not a JSON object");
  return j;
}

const Json& field(const Json& j, const char* name, const std::string& where) {
  const auto it = j.find(name);
  if (it == j.end()) fail(where, std::string("no field '") + name + "'");
  return *it;
}

double numberField(const Json& j, const char* name, const std::string& where) {
  const Json& v = field(j, name, where);
  if (!v.is_number()) fail(where, std::string("field '") + name + "' is not a number");
  return v.get<double>();
}

// The fields of a CSV line (RFC 4180: a field in quotes may hold commas and "" for a quote, as weld_path.csv
// writes group names).
std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      cells.back() += '"';
      ++i;
    } else if (c == '"' && (quoted || cells.back().empty())) {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      cells.emplace_back();
    } else {
      cells.back() += c;
    }
  }
  if (line.empty()) cells.clear();
  return cells;
}

// A whole-number field (an index, a segment, Status, Turn) as int: a finite value within int's range (the
// conversion of anything else is undefined), truncated toward zero as the files never hold fractions.
int intValue(double v, const std::string& where, const std::string& name) {
  if (!(v >= -2147483648.0 && v < 2147483648.0)) {
    char shown[32];
    std::snprintf(shown, sizeof shown, "%g", v);
    fail(where, "field '" + name + "' is " + shown + ", not a number within +-2^31");
  }
  return static_cast<int>(v);
}

double csvNumber(const std::string& text, const std::string& where) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(v))
    fail(where, "'" + text.substr(0, 40) + "' is not a finite number");
  return v;
}

// The columns a path needs: t, x, y, z, every q_<joint>, and motion, segment, the weld job's clearance,
// collision_a, collision_b when there.
struct Columns {
  int t = -1, x = -1, y = -1, z = -1, motion = -1, segment = -1, clearance = -1, collision_a = -1, collision_b = -1;
  std::vector<int> q;
};

Columns columns(const std::vector<std::string>& header, const std::string& where) {
  Columns c;
  for (int i = 0; i < static_cast<int>(header.size()); ++i) {
    const std::string& h = header[static_cast<std::size_t>(i)];
    if (h == "t") c.t = i;
    if (h == "x") c.x = i;
    if (h == "y") c.y = i;
    if (h == "z") c.z = i;
    if (h == "motion") c.motion = i;
    if (h == "segment") c.segment = i;
    if (h == "clearance") c.clearance = i;
    if (h == "collision_a") c.collision_a = i;
    if (h == "collision_b") c.collision_b = i;
    if (h.rfind("q_", 0) == 0) c.q.push_back(i);
  }
  if (c.t < 0 || c.x < 0 || c.y < 0 || c.z < 0 || c.q.empty()) fail(where, "header lacks t, x, y, z or q_ columns");
  return c;
}

// A sample's clearance (a number or inf: no pair checked) and its pair in collision (both names, or neither).
void readCollisionCells(const std::vector<std::string>& cells, const Columns& c, const std::string& at,
                        PathCollisionsView& out, std::map<std::pair<std::string, std::string>, int>& index) {
  const std::string& text = cells[static_cast<std::size_t>(c.clearance)];
  out.clearance.push_back(text == "inf" ? INFINITY : csvNumber(text, at));
  const std::string &a = cells[static_cast<std::size_t>(c.collision_a)],
                    &b = cells[static_cast<std::size_t>(c.collision_b)];
  if (a.empty() != b.empty()) fail(at, "collision_a and collision_b: one is empty, the other not");
  if (a.empty()) {
    out.collision.push_back(-1);
    return;
  }
  const auto [it, added] = index.emplace(std::make_pair(a, b), static_cast<int>(out.pairs.size()));
  if (added) out.pairs.emplace_back(a, b);
  out.collision.push_back(it->second);
}

std::vector<PathSample> readSamples(const std::string& csv, const std::string& where,
                                    PathCollisionsView* collisions = nullptr) {
  std::istringstream in(csv);
  std::string line;
  if (!std::getline(in, line)) fail(where, "empty file");
  const std::vector<std::string> header = splitCsv(line);
  const Columns c = columns(header, where + ": line 1");
  const bool checked = collisions && c.clearance >= 0 && c.collision_a >= 0 && c.collision_b >= 0;
  if (checked) collisions->checked = true;
  std::map<std::pair<std::string, std::string>, int> pair_index;
  std::vector<PathSample> samples;
  for (int n = 2; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    const std::string at = where + ": line " + std::to_string(n);
    const std::vector<std::string> cells = splitCsv(line);
    if (cells.size() != header.size())
      fail(at, std::to_string(cells.size()) + " fields, the header has " + std::to_string(header.size()));
    const auto num = [&](int i) { return csvNumber(cells[static_cast<std::size_t>(i)], at); };
    PathSample s;
    s.t = num(c.t);
    s.tcp = KDL::Vector(num(c.x), num(c.y), num(c.z));
    for (int i : c.q) s.q.push_back(num(i));
    if (c.motion >= 0) s.motion = upper(cells[static_cast<std::size_t>(c.motion)]);
    if (c.segment >= 0) s.segment = intValue(num(c.segment), at, "segment");
    if (checked) readCollisionCells(cells, c, at, *collisions, pair_index);
    samples.push_back(std::move(s));
  }
  if (samples.empty()) fail(where, "no samples");
  return samples;
}

KDL::Frame kukaPose(const Json& j, const std::string& where) {
  if (!j.is_object()) fail(where, "not an X, Y, Z, A, B, C object");
  return conventions::fromKukaXyzAbc({numberField(j, "x", where), numberField(j, "y", where),
                                      numberField(j, "z", where), numberField(j, "a", where),
                                      numberField(j, "b", where), numberField(j, "c", where)});
}

KDL::Frame rowsFrame(const Json& j, const std::string& where) {
  if (!j.is_array() || j.size() != 4) fail(where, "not a 4x4 matrix");
  KDL::Frame f;
  for (int r = 0; r < 3; ++r) {
    const Json& row = j[static_cast<std::size_t>(r)];
    if (!row.is_array() || row.size() != 4) fail(where, "not a 4x4 matrix");
    for (int c = 0; c < 4; ++c) {
      const Json& v = row[static_cast<std::size_t>(c)];
      if (!v.is_number()) fail(where, "not a 4x4 matrix of numbers");
      if (c < 3)
        f.M(r, c) = v.get<double>();
      else
        f.p(r) = v.get<double>();
    }
  }
  return f;
}

PathPoint weldPoint(const Json& p, const std::string& where) {
  if (!p.is_object()) fail(where, "not an object");
  PathPoint pt;
  pt.index = intValue(numberField(p, "index", where), where, "index");
  const Json& motion = field(p, "motion", where);
  if (motion.is_string()) pt.motion = upper(motion.get<std::string>());
  const auto d = p.find("description");
  if (d != p.end() && d->is_string()) pt.description = d->get<std::string>();
  const auto e = p.find("errata");
  if (e != p.end() && e->is_string()) pt.errata = e->get<std::string>();
  pt.target = rowsFrame(field(p, "target", where), where + ".target");
  const auto q = p.find("q");
  if (q != p.end() && q->is_array())
    for (const Json& v : *q) {
      if (!v.is_number()) fail(where + ".q", "not a number");
      pt.q.push_back(v.get<double>());
    }
  const auto st = p.find("status");
  if (st != p.end() && st->is_number()) pt.status = intValue(st->get<double>(), where, "status");
  const auto tu = p.find("turn");
  if (tu != p.end() && tu->is_number()) pt.turn = intValue(tu->get<double>(), where, "turn");
  return pt;
}

std::string stringField(const Json& j, const char* name, const std::string& where) {
  const Json& v = field(j, name, where);
  if (!v.is_string()) fail(where, std::string("field '") + name + "' is not a string");
  return v.get<std::string>();
}

// summary.json's collisions.first_collision or min_clearance (null: none).
std::optional<ContactView> contactView(const Json& j, const std::string& where) {
  if (j.is_null()) return std::nullopt;
  if (!j.is_object()) fail(where, "not an object");
  ContactView c;
  const int sample = intValue(numberField(j, "sample", where), where, "sample");
  if (sample < 0) fail(where, "field 'sample' is negative");
  c.sample = static_cast<std::size_t>(sample);
  c.t = numberField(j, "t", where);
  c.group_a = stringField(j, "group_a", where);
  c.group_b = stringField(j, "group_b", where);
  c.distance = numberField(j, "distance_m", where);
  return c;
}

// summary.json's cell_shapes.objects or tool_shapes: frame=workpiece ones composed with \p placement.
std::vector<ShapeView> shapeViews(const Json& list, const KDL::Frame& placement, const std::string& where) {
  if (!list.is_array()) fail(where, "not an array");
  std::vector<ShapeView> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string at = where + "[" + std::to_string(i) + "]";
    const Json& s = list[i];
    if (!s.is_object()) fail(at, "not an object");
    ShapeView v;
    v.name = stringField(s, "name", at);
    v.shape = stringField(s, "shape", at);
    const Json& size = field(s, "size", at);
    if (!size.is_array()) fail(at, "field 'size' is not an array");
    for (const Json& x : size) {
      if (!x.is_number()) fail(at + ".size", "not a number");
      v.size.push_back(x.get<double>());
    }
    const auto mesh = s.find("mesh");
    if (mesh != s.end() && mesh->is_string()) v.mesh_file = mesh->get<std::string>();
    v.pose = rowsFrame(field(s, "pose", at), at + ".pose");
    if (stringField(s, "frame", at) == "workpiece") v.pose = placement * v.pose;
    out.push_back(std::move(v));
  }
  return out;
}

// What summary.json says of collisions (a file from before them has neither key: nothing).
void readCollisionKeys(const Json& j, PathView& v, const std::string& js) {
  const auto c = j.find("collisions");
  if (c != j.end() && c->is_object() && v.collisions.checked) {
    if (c->contains("first_collision"))
      v.collisions.first = contactView((*c)["first_collision"], js + ": collisions.first_collision");
    if (c->contains("min_clearance"))
      v.collisions.least = contactView((*c)["min_clearance"], js + ": collisions.min_clearance");
  }
  const auto shapes = j.find("cell_shapes");
  if (shapes == j.end() || !shapes->is_object()) return;
  const KDL::Frame placement = v.workpiece.value_or(KDL::Frame::Identity());
  v.objects = shapeViews(field(*shapes, "objects", js), placement, js + ": cell_shapes.objects");
  v.tool_shapes = shapeViews(field(*shapes, "tool_shapes", js), placement, js + ": cell_shapes.tool_shapes");
  const auto allowed = shapes->find("allowed_collisions");
  if (allowed == shapes->end() || !allowed->is_array()) return;
  for (const Json& p : *allowed)
    if (p.is_array() && p.size() == 2 && p[0].is_string() && p[1].is_string())
      v.allowed.emplace_back(p[0].get<std::string>(), p[1].get<std::string>());
}

}  // namespace

PathView weldPathFromFiles(const std::string& summary_json, const std::string& weld_path_csv,
                           const std::string& source) {
  const std::string js = source + "/summary.json";
  const Json j = parseJson(summary_json, js);
  PathView v;
  v.kind = "weld";
  const auto program = j.find("program");
  v.label = program != j.end() && program->is_string() ? program->get<std::string>() : "weld job";
  v.workpiece = kukaPose(field(j, "placement", js), js + ": placement");
  v.tool = kukaPose(field(j, "tool", js), js + ": tool");
  if (j.contains("payload_kg")) v.payload = numberField(j, "payload_kg", js);
  const Json& points = field(j, "points", js);
  if (!points.is_array()) fail(js, "field 'points' is not an array");
  for (std::size_t i = 0; i < points.size(); ++i)
    v.points.push_back(weldPoint(points[i], js + ": points[" + std::to_string(i) + "]"));
  v.samples = readSamples(weld_path_csv, source + "/weld_path.csv", &v.collisions);
  readCollisionKeys(j, v, js);
  return v;
}

PathView trajectoryPathFromFiles(const std::string& summary_json, const std::string& trajectory_csv,
                                 const std::string& source) {
  const std::string js = source + "/summary.json";
  const Json j = parseJson(summary_json, js);
  PathView v;
  v.kind = "trajectory";
  std::ostringstream label;
  label << "trajectory study";
  const auto from = j.find("from"), to = j.find("to");
  if (from != j.end() && to != j.end()) label << " " << from->dump() << " -> " << to->dump();
  v.label = label.str();
  v.samples = readSamples(trajectory_csv, source + "/trajectory.csv");
  return v;
}

}  // namespace kuka_kdl::view
