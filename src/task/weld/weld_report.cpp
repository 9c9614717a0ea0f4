// The weld job's result as text, JSON and CSV (weld_report.hpp). nlohmann-json is private to the library.
#include <kuka_kdl/conventions/kuka_pose.hpp>
#include <kuka_kdl/core/constants.hpp>
#include <kuka_kdl/core/format.hpp>
#include <kuka_kdl/task/assumptions.hpp>
#include <kuka_kdl/task/weld_report.hpp>

#include "../json_text.hpp"

#include <algorithm>
#include <cstdio>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace kuka_kdl::task {

namespace {

using core::kDeg;
using Json = nlohmann::ordered_json;

// Text people read: -0 written as 0.
std::string num(double v, int decimals) {
  return core::fixedNoNegativeZero(v, decimals);
}

std::string kukaText(const KDL::Frame& f) {
  const conventions::KukaXyzAbc p = conventions::toKukaXyzAbc(f);
  return "X " + num(p.x, 1) + ", Y " + num(p.y, 1) + ", Z " + num(p.z, 1) + " mm, A " + num(p.a, 2) + ", B " +
         num(p.b, 2) + ", C " + num(p.c, 2) + " deg";
}

std::string matrixRow(const Eigen::Matrix4d& m, int i) {
  std::string s = "[";
  for (int j = 0; j < 4; ++j) {
    std::string v = num(m(i, j), 4);
    s += std::string(8 - std::min<std::size_t>(8, v.size()), ' ') + v;
  }
  return s + " ]";
}

bool isKukaHome(const KDL::JntArray& home) {
  return home.rows() == 6 && home.data == kukaHome().data;
}

// The program, the robot, the cell, every frame beside the paper's, and the errata.
void framesText(std::ostream& o, const WeldReportInputs& in, const WeldProgram& program, const WeldCell& cell,
                const WeldResult& r) {
  using core::printableText;  // names and paths from the user's files: one line each, no control characters
  o << "weld program: " << printableText(program.name.empty() ? program.source : program.name) << "\n  ("
    << printableText(in.program_label) << ", " << program.points.size() << " points)\n";
  o << "robot: " << printableText(in.header.model) << " (" << printableText(in.header.robot) << "), "
    << printableText(in.header.base) << " -> " << printableText(in.header.tip) << " + torch TCP\n";
  o << "workpiece BASE: " << kukaText(cell.placement) << "\n";
  o << "torch TOOL:     " << kukaText(cell.tool) << ", payload " << num(cell.payload, 1) << " kg\n";
  if (!isKukaHome(cell.home)) {  // KUKA's HOME, the default of the KR 16 KS job, is not repeated
    o << "HOME:          ";
    for (unsigned i = 0; i < cell.home.rows(); ++i) o << " " << num(cell.home(i) / kDeg, 2);
    o << " deg\n";
  }
  o << "\n";
  o << "Frames: composed (left) and as printed in the paper (right); tolerance " << num(kPaperTolerance, 5) << "\n";
  int wrong = 0, printed = 0;
  for (const WeldPoint& p : r.points) {
    const ProgramPoint& pp = program.points[p.index - 1];
    o << "point " << p.index << " (" << toString(pp.motion) << ", " << toString(pp.move.kind)
      << "): " << printableText(pp.description.substr(0, pp.description.find('.'))) << "\n";
    for (int i = 0; i < 4; ++i) {
      o << "  " << matrixRow(p.task_frame, i);
      if (pp.paper_frame) o << "   " << matrixRow(pp.paper_frame->m, i);
      o << "\n";
    }
    if (p.paper.has_paper_frame) {
      ++printed;
      o << "  max |diff| " << num(p.paper.max_abs_diff, 4) << " vs " << pp.paper_frame->reference
        << (p.paper.agrees ? "  (agrees)" : "  ERRATUM") << "\n";
      if (!p.paper.agrees) ++wrong;
    }
  }
  o << "\nErrata: " << wrong << " of " << printed << " printed frames are wrong\n";
  for (const WeldPoint& p : r.points)
    if (!p.paper.errata.empty()) o << "  point " << p.index << ": " << p.paper.errata << "\n";
}

// The configuration and the joint values of every point.
void pointsText(std::ostream& o, const WeldResult& r) {
  o << "\nConfiguration: Status " << r.status << " at every point (feasible:";
  for (int s : r.feasible_statuses) o << " " << s;
  o << ")\n  point  motion   A1      A2      A3      A4      A5      A6   (deg)   S  T   FK error (m, rad)\n";
  for (const WeldPoint& p : r.points) {
    char line[256];
    std::snprintf(line, sizeof line, "  %5d  %-4s ", p.index, toString(p.motion));
    o << line;
    if (p.q.rows() != 6) {
      o << "  not reached (the job stopped before this point)\n";
      continue;
    }
    for (unsigned i = 0; i < 6; ++i) {
      std::snprintf(line, sizeof line, " %7.2f", p.q(i) / kDeg);
      o << line;
    }
    std::snprintf(line, sizeof line, "        %d %2d   %.1e, %.1e\n", p.status, p.turn, p.fk_error_m, p.fk_error_rad);
    o << line;
  }
}

std::string moveName(const WeldResult& r, int segment) {
  const WeldSegment& m = r.segments[static_cast<std::size_t>(segment)];
  const auto stop = [](int i) { return i == 0 ? std::string("HOME") : "P" + std::to_string(i); };
  return "move " + std::to_string(segment + 1) + " " + stop(m.from) + " -> " + stop(m.to) + " " +
         (m.motion == Motion::ptp ? "PTP" : "LIN");
}

// What was checked for collisions, the least clearance and where, the first collision.
void collisionsText(std::ostream& o, const WeldResult& r) {
  const PathCollisions& c = r.collisions;
  if (!c.checked) {
    o << "Collisions: not checked (--no-collisions)\n";
    return;
  }
  const auto names = [](const std::vector<std::string>& v) {
    std::string out;
    for (const std::string& n : v) out += (out.empty() ? "" : ", ") + core::printableText(n);
    return out.empty() ? std::string("none") : out;
  };
  o << "Collisions: " << c.samples << " samples x " << c.pairs << " pairs (self-collision without adjacent links; "
    << "tool shapes: " << names(c.tool) << "; objects: " << names(c.objects) << ")";
  if (c.clearance) {
    const PathContact& m = *c.clearance;
    o << (m.distance < 0 ? "; deepest penetration " : "; clearance >= ") << num(1000 * std::abs(m.distance), 1)
      << " mm (" << core::printableText(m.group_a) << " - " << core::printableText(m.group_b) << ", t = " << num(m.t, 2)
      << " s, " << moveName(r, m.segment) << ")";
  }
  o << (c.first ? "" : "; none in collision") << "\n";
}

// "2070.0 ( 12 %)", or "none" for a joint without an effort limit (most third-party URDFs give 0).
std::string effortText(const JointUsage& u) {
  if (!(u.effort_limit > 0)) return "  none";
  char text[64];
  std::snprintf(text, sizeof text, "%6.1f (%3.0f %%)", u.effort_limit, 100 * u.max_abs_tau / u.effort_limit);
  return text;
}

// The path: the use of every axis, the margins, notes and violations.
void pathText(std::ostream& o, const WeldCell& cell, const WeldResult& r) {
  o << "\nPath: HOME -> points -> HOME, " << r.segments.size() << " moves, " << num(r.duration, 2) << " s, "
    << r.samples.size() << " samples (dt " << num(cell.dt, 3) << " s)\n";
  o << "  axis   used range (deg)      limits        max speed / limit (deg/s)   max acc / limit (deg/s^2)   max "
       "torque / effort (N·m)\n";
  for (const JointUsage& u : r.joints) {
    char line[256];
    std::snprintf(line, sizeof line,
                  "  %-4s %8.1f .. %6.1f   [%6.1f, %5.1f]   %6.1f / %5.1f (%3.0f %%)     %7.1f / %6.1f (%3.0f %%)     "
                  "%6.1f / %s\n",
                  core::printableText(u.name).c_str(), u.min_q / kDeg, u.max_q / kDeg, u.lower / kDeg, u.upper / kDeg,
                  u.max_abs_qd / kDeg, u.velocity_limit / kDeg, 100 * u.max_abs_qd / u.velocity_limit,
                  u.max_abs_qdd / kDeg, u.acceleration_limit / kDeg, 100 * u.max_abs_qdd / u.acceleration_limit,
                  u.max_abs_tau, effortText(u).c_str());
    o << line;
  }
  o << "Margins: axis limits >= " << num(r.min_limit_margin_deg, 1) << " deg; |A5| >= " << num(r.min_abs_a5_deg, 1)
    << " deg (wrist); wrist centre >= " << num(r.min_wrist_axis_distance, 3)
    << " m from the A1 axis (shoulder); reach <= " << num(100 * r.max_reach_ratio, 1) << " % (elbow)\n";
  collisionsText(o, r);
  for (const std::string& n : r.notes) o << "note: " << core::printableText(n, core::Lines::kept) << "\n";
  if (r.violations.empty()) o << "Limits: all respected along the path\n";
  for (const std::string& v : r.violations) o << "VIOLATION: " << core::printableText(v, core::Lines::kept) << "\n";
}

Json contactJson(const std::optional<PathContact>& c) {
  if (!c) return nullptr;
  return {{"sample", c->sample},
          {"t", c->t},
          {"segment", c->segment},
          {"group_a", c->group_a},
          {"group_b", c->group_b},
          {"distance_m", c->distance},
          {"point", {c->point.x(), c->point.y(), c->point.z()}}};
}

Json collisionsJson(const PathCollisions& c) {
  if (!c.checked) return {{"checked", false}};
  return {{"checked", true},
          {"samples", c.samples},
          {"pairs", c.pairs},
          {"colliding_samples", c.colliding},
          {"tool_shapes", c.tool},
          {"objects", c.objects},
          {"first_collision", contactJson(c.first)},
          {"min_clearance", contactJson(c.clearance)}};
}

Json pose(const KDL::Frame& f) {
  const conventions::KukaXyzAbc p = conventions::toKukaXyzAbc(f);
  return Json{{"x", p.x}, {"y", p.y}, {"z", p.z}, {"a", p.a}, {"b", p.b}, {"c", p.c}};
}

std::vector<double> rows(const Eigen::Matrix4d& m) {
  std::vector<double> v;
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k < 4; ++k) v.push_back(m(i, k));
  return v;
}

Json pointJson(const WeldPoint& p, const ProgramPoint& pp) {
  Json o;
  o["index"] = p.index;
  o["motion"] = toString(p.motion);
  o["move"] = toString(pp.move.kind);
  o["description"] = pp.description;
  o["frame"] = rows(p.task_frame);
  o["paper_frame"] = pp.paper_frame ? Json(rows(pp.paper_frame->m)) : Json();
  o["paper_reference"] = pp.paper_frame ? Json(pp.paper_frame->reference) : Json();
  o["max_abs_diff"] = pp.paper_frame ? Json(p.paper.max_abs_diff) : Json();
  o["errata"] = p.paper.errata.empty() ? Json() : Json(p.paper.errata);
  o["target"] = detail::frameJson(p.target);
  if (p.q.rows() == 6) {
    o["q"] = std::vector<double>(p.q.data.data(), p.q.data.data() + 6);
    o["status"] = p.status;
    o["turn"] = p.turn;
    o["fk_error_m"] = p.fk_error_m;
    o["fk_error_rad"] = p.fk_error_rad;
  } else {
    o["q"] = nullptr;
  }
  return o;
}

// The values the job took as given (task/assumptions.hpp): the plots mark them as assumed.
Json assumedJson(const WeldReportInputs& in, const WeldCell& cell) {
  Assumptions a;
  a.effort_limits = effortLimitsAssumption(in.header.robot);
  a.acceleration_limits = accelerationLimitsAssumption(cell.ramp_time);
  const WeldCell d = defaultWeldCell();
  if (cell.payload == d.payload && cell.payload_cog == d.payload_cog)
    a.payload = payloadAssumption(cell.payload, cell.payload_cog, "the tip (flange) frame",
                                  "the torch, its neck, collision sensor and cable share");
  Json o = Json::object();
  for (const auto& [key, text] : a.entries()) o[key] = text;
  return o;
}

Json jointsJson(const std::vector<JointUsage>& joints) {
  Json a = Json::array();
  for (const JointUsage& u : joints)
    a.push_back({{"name", u.name},
                 {"min_q", u.min_q},
                 {"max_q", u.max_q},
                 {"lower", u.lower},
                 {"upper", u.upper},
                 {"max_abs_qd", u.max_abs_qd},
                 {"velocity_limit", u.velocity_limit},
                 {"max_abs_qdd", u.max_abs_qdd},
                 {"acceleration_limit", u.acceleration_limit},
                 {"max_abs_tau", u.max_abs_tau},
                 {"effort_limit", u.effort_limit}});
  return a;
}

// The program's cell objects and tool shapes as written (frame: robot, workpiece or flange; pose in it), and
// its allow_collision pairs: what the view draws and checks (view::weldPathFromFiles).
Json cellShapesJson(const WeldProgram& program) {
  const auto shapes = [](const std::vector<CellShape>& list) {
    static const char* const frames[] = {"robot", "workpiece", "flange"};
    Json a = Json::array();
    for (const CellShape& s : list)
      a.push_back({{"name", s.name},
                   {"shape", s.shape},
                   {"size", s.size},
                   {"mesh", s.mesh_file},
                   {"frame", frames[static_cast<int>(s.frame)]},
                   {"pose", detail::frameJson(s.pose)}});
    return a;
  };
  Json allowed = Json::array();
  for (const auto& [a, b] : program.allowed_collisions) allowed.push_back({a, b});
  return {{"objects", shapes(program.objects)},
          {"tool_shapes", shapes(program.tool_shapes)},
          {"allowed_collisions", allowed}};
}

}  // namespace

std::string weldSummaryText(const WeldReportInputs& inputs, const WeldProgram& program, const WeldCell& cell,
                            const WeldResult& r) {
  std::ostringstream o;
  framesText(o, inputs, program, cell, r);
  if (!r.solved() && r.status < 0) {
    o << "\nNOT SOLVED: " << r.result.message << "\n";
    return o.str();
  }
  pointsText(o, r);
  if (!r.solved()) {
    o << "\nNOT SOLVED: " << r.result.message << "\n";
    return o.str();
  }
  pathText(o, cell, r);
  return o.str();
}

std::string weldJson(const WeldReportInputs& inputs, const WeldProgram& program, const WeldCell& cell,
                     const WeldResult& r) {
  Json j = detail::headerJson(inputs.header);
  j["program"] = inputs.program_label;
  j["program_name"] = program.name;
  j["ok"] = r.result.ok();
  j["outcome"] = core::toString(r.result.outcome);
  j["message"] = r.solved() ? Json() : Json(r.result.message);
  j["placement"] = pose(cell.placement);
  j["tool"] = pose(cell.tool);
  j["payload_kg"] = cell.payload;
  j["home_deg"] = [&] {
    std::vector<double> v;
    for (unsigned i = 0; i < cell.home.rows(); ++i) v.push_back(cell.home(i) / kDeg);
    return v;
  }();
  j["assumed"] = assumedJson(inputs, cell);
  j["status"] = r.status;
  j["feasible_statuses"] = r.feasible_statuses;
  Json points = Json::array();
  for (const WeldPoint& p : r.points) points.push_back(pointJson(p, program.points[p.index - 1]));
  j["points"] = points;
  j["joints"] = jointsJson(r.joints);
  j["duration_s"] = r.duration;
  j["samples"] = r.samples.size();
  j["margins"] = {{"min_limit_margin_deg", r.min_limit_margin_deg},
                  {"min_abs_a5_deg", r.min_abs_a5_deg},
                  {"min_wrist_axis_distance_m", r.min_wrist_axis_distance},
                  {"max_reach_ratio", r.max_reach_ratio}};
  j["collisions"] = collisionsJson(r.collisions);
  j["cell_shapes"] = cellShapesJson(program);
  j["violations"] = r.violations;
  j["notes"] = r.notes;
  return detail::jsonText(j);
}

// A group pair as one CSV field: names with a comma, a quote or a line break are quoted (RFC 4180).
std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string out = "\"";
  for (const char ch : text) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return out + "\"";
}

std::string weldSamplesCsv(const WeldResult& r, const std::vector<std::string>& names) {
  std::ostringstream csv;
  csv << "t,segment,from,to,motion,x,y,z";
  for (const char* p : {"q_", "qd_", "qdd_", "tau_"})
    for (const auto& n : names) csv << "," << p << n;
  const PathCollisions& c = r.collisions;
  const bool checked = c.checked && c.sample_clearance.size() == r.samples.size();
  csv << (checked ? ",clearance,collision_a,collision_b\n" : "\n");
  const auto g = [](double v) { return detail::csvNumber(v, 9); };
  for (std::size_t k = 0; k < r.samples.size(); ++k) {
    const WeldSample& s = r.samples[k];
    const WeldSegment& seg = r.segments[s.segment];
    csv << g(s.t) << "," << s.segment << "," << seg.from << "," << seg.to << "," << toString(seg.motion) << ","
        << g(s.tcp.p.x()) << "," << g(s.tcp.p.y()) << "," << g(s.tcp.p.z());
    for (const KDL::JntArray* v : {&s.q, &s.qd, &s.qdd, &s.tau})
      for (unsigned i = 0; i < 6; ++i) csv << "," << g((*v)(i));
    if (checked) {
      const int pair = c.sample_collision[k];
      csv << "," << g(c.sample_clearance[k]) << ",";
      if (pair >= 0) {
        const auto& names_ab = c.pair_names[static_cast<std::size_t>(pair)];
        csv << csvField(names_ab.first) << "," << csvField(names_ab.second);
      } else {
        csv << ",";
      }
    }
    csv << "\n";
  }
  return csv.str();
}

}  // namespace kuka_kdl::task

namespace kuka_kdl::task {

namespace {

// HOME, the points, HOME: (point index, 0 for HOME; motion name; LIN speed or none; joint values).
struct Stop {
  int point = 0;
  std::string motion;
  std::optional<double> speed;
  const KDL::JntArray* q = nullptr;
  std::optional<int> status, turn;  ///< the points' configuration; none for HOME (a joint position, not a pose)
};

std::vector<Stop> stopsOf(const WeldProgram& program, const WeldCell& cell, const WeldResult& r) {
  bool solved = r.solved() && r.points.size() == program.points.size();
  for (const WeldPoint& p : r.points) solved = solved && p.q.rows() == cell.home.rows();
  if (!solved) throw std::invalid_argument("the weld job is not solved: no joint program to write");
  std::vector<Stop> stops;
  stops.push_back({0, "home", std::nullopt, &cell.home, std::nullopt, std::nullopt});
  for (std::size_t k = 0; k < r.points.size(); ++k) {
    const WeldPoint& p = r.points[k];
    const ProgramPoint& pp = program.points[k];
    const bool lin = p.motion == Motion::lin;
    stops.push_back({p.index, toString(p.motion),
                     lin ? std::optional<double>(pp.speed.value_or(program.lin_speed)) : std::nullopt, &p.q, p.status,
                     p.turn});
  }
  stops.push_back({0, "ptp", std::nullopt, &cell.home, std::nullopt, std::nullopt});
  return stops;
}

}  // namespace

std::string jointProgramCsv(const WeldProgram& program, const WeldCell& cell, const WeldResult& r,
                            const std::vector<std::string>& joint_names) {
  const std::vector<Stop> stops = stopsOf(program, cell, r);
  std::ostringstream csv;
  csv << "stop,point,motion,speed";
  for (const std::string& n : joint_names) csv << "," << csvField(n + "_deg");
  csv << ",status,turn\n";
  for (std::size_t k = 0; k < stops.size(); ++k) {
    const Stop& s = stops[k];
    csv << k << "," << s.point << "," << s.motion << "," << (s.speed ? detail::csvNumber(*s.speed, 9) : "");
    for (unsigned i = 0; i < s.q->rows(); ++i) csv << "," << detail::csvNumber((*s.q)(i) / kDeg, 9);
    csv << "," << (s.status ? std::to_string(*s.status) : "") << "," << (s.turn ? std::to_string(*s.turn) : "") << "\n";
  }
  return csv.str();
}

std::string jointProgramJson(const WeldReportInputs& inputs, const WeldProgram& program, const WeldCell& cell,
                             const WeldResult& r, const std::vector<std::string>& joint_names) {
  const std::vector<Stop> stops = stopsOf(program, cell, r);
  Json j = detail::headerJson(inputs.header);
  j["program_name"] = program.name;
  j["joint_names"] = joint_names;
  j["units"] = {{"q", "deg"}, {"speed", "m/s"}};
  j["ptp_override"] = cell.ptp_override;
  j["tool"] = pose(cell.tool);
  j["placement"] = pose(cell.placement);
  Json a = Json::array();
  for (std::size_t k = 0; k < stops.size(); ++k) {
    const Stop& s = stops[k];
    std::vector<double> q;
    for (unsigned i = 0; i < s.q->rows(); ++i) q.push_back((*s.q)(i) / kDeg);
    a.push_back({{"stop", k},
                 {"point", s.point},
                 {"motion", s.motion},
                 {"speed", s.speed ? Json(*s.speed) : Json()},
                 {"q", q},
                 {"status", s.status ? Json(*s.status) : Json()},
                 {"turn", s.turn ? Json(*s.turn) : Json()}});
  }
  j["stops"] = a;
  return detail::jsonText(j);
}

}  // namespace kuka_kdl::task
