#include <kuka_kdl/task/weld_program.hpp>

#include <kuka_kdl/core/constants.hpp>
#include <kuka_kdl/core/format.hpp>
#include <kuka_kdl/core/read_file.hpp>

#include "weld_detail.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>

namespace kuka_kdl::task {

namespace {

// \p text with each NUL byte written as \0: what() is a C string, and a raw NUL would end the message
// there (leaving "" for a source that starts with one).
std::string withoutNul(const std::string& text) {
  std::string shown;
  for (const char ch : text) shown += ch == '\0' ? std::string("\\0") : std::string(1, ch);
  return shown;
}

std::string sourceLine(const std::string& source, int line) {
  return source + (line > 0 ? ":" + std::to_string(line) : std::string());
}

}  // namespace

ProgramError::ProgramError(std::string source, int line, const std::string& detail)
    : core::InputError(withoutNul(sourceLine(source, line) + ": " + detail), withoutNul(sourceLine(source, line))),
      source_(std::move(source)),
      line_(line) {}

const char* toString(MoveKind kind) noexcept {
  switch (kind) {
    case MoveKind::start:
      return "start";
    case MoveKind::cartesian:
      return "cartesian";
    case MoveKind::cylindrical:
      return "cylindrical";
    case MoveKind::spherical:
      return "spherical";
  }
  return "?";
}

const char* toString(Motion motion) noexcept {
  return motion == Motion::ptp ? "ptp" : "lin";
}

namespace {

using core::kDeg;

Eigen::Matrix4d trans(double x, double y, double z) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<3, 1>(0, 3) << x, y, z;
  return m;
}
Eigen::Matrix4d rot(const Eigen::Vector3d& axis, double deg) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<3, 3>(0, 0) = Eigen::AngleAxisd(deg * kDeg, axis).toRotationMatrix();
  return m;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

std::string fmt(double v) {
  return core::fixed(v, 4);
}

// Parses one program; every error names the line.
class Parser {
 public:
  enum class Kind { program, cell, either };  // points required, refused, or optional
  Parser(const std::string& text, std::string source, Kind kind) : text_(text), kind_(kind) {
    program_.robot.source = source;
    program_.source = std::move(source);
  }

  WeldProgram run() {
    std::istringstream in(text_);
    std::string raw;
    int line = 0;
    while (std::getline(in, raw)) {
      ++line;
      line_ = line;
      const std::string no_comment = raw.substr(0, raw.find('#'));
      const std::string content = trim(no_comment);
      if (content.empty()) continue;
      const bool indented = no_comment[0] == ' ' || no_comment[0] == '\t';
      const bool point =
          content.rfind("point", 0) == 0 && (content.size() == 5 || content[5] == ' ' || content[5] == '\t');
      if (kind_ == Kind::cell && (indented || point))
        fail("a cell file has no points (its program does: kuka-kdl weld PROGRAM --cell FILE)");
      if (indented)
        pointAttribute(content);
      else if (point)
        pointLine(content);
      else
        header(content);
    }
    if (program_.points.empty() && kind_ == Kind::program)
      fail(0, "no points (a program needs at least 'point 1 ptp start ...')");
    return program_;
  }

 private:
  [[noreturn]] void fail(int line, const std::string& what) const { throw ProgramError(program_.source, line, what); }
  [[noreturn]] void fail(const std::string& what) const { fail(line_, what); }

  double number(const std::string& token, const std::string& what) const {
    const char* begin = token.c_str();
    char* end = nullptr;
    const double v = std::strtod(begin, &end);
    if (token.empty() || end != begin + token.size()) fail(what + ": '" + token + "' is not a number");
    if (!std::isfinite(v)) fail(what + ": '" + token + "' is not finite");
    return v;
  }

  // "key (ref): value" or "key: value"
  static bool splitKey(const std::string& content, std::string& key, std::string& ref, std::string& value) {
    const auto colon = content.find(':');
    if (colon == std::string::npos) return false;
    std::string head = trim(content.substr(0, colon));
    value = trim(content.substr(colon + 1));
    ref.clear();
    const auto open = head.find('(');
    if (open != std::string::npos) {
      if (head.back() != ')') return false;
      ref = trim(head.substr(open + 1, head.size() - open - 2));
      head = trim(head.substr(0, open));
    }
    key = head;
    return !key.empty();
  }

  void header(const std::string& content) {
    std::string key, ref, value;
    if (!splitKey(content, key, ref, value))
      fail("expected 'point N ...', 'program: NAME' or 'lin_speed: V', found '" + content + "'");
    if (!ref.empty()) fail("'" + key + "' takes no reference in parentheses");
    if (key == "program") {
      program_.name = value;
    } else if (key == "lin_speed") {
      program_.lin_speed = number(value, "lin_speed");
      if (!(program_.lin_speed > 0)) fail("lin_speed must be positive (m/s), found " + value);
    } else if (key == "object" || key == "tool_shape") {
      CellShape shape;
      if (const std::string problem = parseCellShape(value, key == "tool_shape", programDir(), shape); !problem.empty())
        fail(key + ": " + problem);
      shape.line = line_;
      for (const auto* list : {&program_.objects, &program_.tool_shapes})
        for (const CellShape& other : *list)
          if (other.name == shape.name)
            fail(key + ": the name '" + shape.name + "' is already used on line " + std::to_string(other.line));
      (key == "object" ? program_.objects : program_.tool_shapes).push_back(shape);
    } else if (key == "allow_collision") {
      std::istringstream words(value);
      std::string a, b, extra;
      if (!(words >> a >> b) || (words >> extra) || a == b)
        fail("allow_collision: expected two different group names (links, tool shapes or objects)");
      program_.allowed_collisions.emplace_back(a, b);
    } else if (!robotLine(key, value)) {
      fail("unknown program key '" + key +
           "' (known: program, lin_speed, robot, base, tip, home, tool, placement, payload, object, tool_shape, "
           "allow_collision; point attributes are indented)");
    }
  }

  // robot:, base:, tip:, home:, tool:, placement:, payload: (CellRobot); false for another key.
  bool robotLine(const std::string& key, const std::string& value) {
    static const char* const keys[] = {"robot", "base", "tip", "home", "tool", "placement", "payload"};
    if (std::find(std::begin(keys), std::end(keys), key) == std::end(keys)) return false;
    CellRobot& r = program_.robot;
    if (const int before = r.line(key))
      fail("'" + key + "' given twice (first on line " + std::to_string(before) + ")");
    r.lines.emplace_back(key, line_);
    const auto word = [&](const char* what) {
      std::istringstream words(value);
      std::string w, extra;
      if (!(words >> w) || (words >> extra)) fail(key + ": expected one " + what + ", found '" + value + "'");
      return w;
    };
    const auto pose = [&](const std::string& text) {
      KDL::Frame f;
      if (const std::string problem = detail::readCellPose(text, f); !problem.empty()) fail(key + ": " + problem);
      return f;
    };
    if (key == "robot") {
      r.model = word("model (a built-in name or a URDF file)");
      const bool file = r.model.find_first_of("/.") != std::string::npos;
      if (file && r.model[0] != '/') r.model = programDir() + "/" + r.model;
    } else if (key == "base") {
      r.base = word("link name");
    } else if (key == "tip") {
      r.tip = word("link name");
    } else if (key == "home") {
      std::istringstream words(value);
      std::string w;
      while (words >> w) r.home_deg.push_back(number(w, "home axis " + std::to_string(r.home_deg.size() + 1)));
      if (r.home_deg.empty()) fail("home: expected the axis values A1 … An (deg)");
    } else if (key == "tool") {
      r.tool = pose(value);
    } else if (key == "placement") {
      r.placement = pose(value);
    } else {  // payload: KG [x= y= z=]
      std::istringstream words(value);
      std::string mass, rest, w;
      words >> mass;
      while (words >> w) rest += w + " ";
      r.payload = number(mass, "payload (kg)");
      if (!(*r.payload >= 0)) fail("payload must be a mass >= 0 (kg), found " + mass);
      KDL::Frame cog;
      const auto turn = [&](const std::string& k, const std::string&) {
        if (k == "a" || k == "b" || k == "c") fail("payload: the centre of mass is a point: x= y= z= (m) only");
        return false;
      };
      if (const std::string problem = detail::readCellPose(rest, cog, turn); !problem.empty())
        fail("payload: " + problem + " (the centre of mass: x= y= z= in m, in the tip frame)");
      r.payload_cog = cog.p;
    }
    return true;
  }

  std::string programDir() const {
    const std::size_t slash = program_.source.rfind('/');
    return slash == std::string::npos ? "." : program_.source.substr(0, slash);
  }

  void pointLine(const std::string& content) {
    std::istringstream words(content);
    std::string word, index_text, motion_text, kind_text;
    words >> word >> index_text >> motion_text >> kind_text;
    if (kind_text.empty()) fail("expected 'point N ptp|lin MOVE [name=value ...]', found '" + content + "'");
    ProgramPoint p;
    p.line = line_;
    const double index = number(index_text, "point number");
    const int expected = static_cast<int>(program_.points.size()) + 1;
    if (index != expected)
      fail("point number " + index_text + " out of sequence: expected " + std::to_string(expected));
    p.index = expected;
    if (motion_text == "ptp")
      p.motion = Motion::ptp;
    else if (motion_text == "lin")
      p.motion = Motion::lin;
    else
      fail("unknown motion '" + motion_text + "' (expected ptp or lin)");
    static const std::map<std::string, std::pair<MoveKind, std::vector<std::string>>> kinds = {
        {"start", {MoveKind::start, {"x", "y", "z"}}},
        {"cartesian", {MoveKind::cartesian, {"x", "y", "z"}}},
        {"cylindrical", {MoveKind::cylindrical, {"l", "alpha", "r"}}},
        {"spherical", {MoveKind::spherical, {"gamma", "beta", "r"}}},
    };
    const auto kind = kinds.find(kind_text);
    if (kind == kinds.end())
      fail("unknown move '" + kind_text + "' (expected start, cartesian, cylindrical or spherical)");
    p.move.kind = kind->second.first;
    if (p.index == 1 && p.motion == Motion::lin) fail("point 1 is reached from HOME by a ptp move, not lin");
    if ((p.move.kind == MoveKind::start) != (p.index == 1))
      fail(p.index == 1 ? "point 1 must be a 'start' move (the absolute start frame)"
                        : "only point 1 may be a 'start' move");
    std::map<std::string, bool> seen;
    while (words >> word) {
      const auto eq = word.find('=');
      if (eq == std::string::npos || eq == 0) fail("expected name=value, found '" + word + "'");
      const std::string name = word.substr(0, eq);
      const auto& allowed = kind->second.second;
      if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail("a " + kind_text + " move has no parameter '" + name + "' (it has " + list + ")");
      }
      if (seen[name]) fail("parameter '" + name + "' given twice");
      seen[name] = true;
      const double v = number(word.substr(eq + 1), "parameter '" + name + "'");
      Move& m = p.move;
      double* slot = name == "x"       ? &m.x
                     : name == "y"     ? &m.y
                     : name == "z"     ? &m.z
                     : name == "l"     ? &m.l
                     : name == "alpha" ? &m.alpha
                     : name == "gamma" ? &m.gamma
                     : name == "beta"  ? &m.beta
                                       : &m.r;
      *slot = v;
    }
    program_.points.push_back(p);
  }

  PrintedMatrix matrix(const std::string& value, const std::string& ref, const std::string& key) const {
    PrintedMatrix pm;
    pm.reference = ref;
    pm.line = line_;
    std::vector<std::vector<double>> rows;
    std::istringstream row_texts(value);
    std::string row_text;
    while (std::getline(row_texts, row_text, '/')) {
      std::istringstream cells(row_text);
      std::vector<double> row;
      std::string cell;
      while (cells >> cell) row.push_back(number(cell, key + " row " + std::to_string(rows.size() + 1)));
      if (row.size() != 4)
        fail(key + " row " + std::to_string(rows.size() + 1) + " has " + std::to_string(row.size()) +
             " numbers, not 4 (rows are separated by '/')");
      rows.push_back(row);
    }
    if (rows.size() != 3 && rows.size() != 4) fail(key + " has " + std::to_string(rows.size()) + " rows, not 3 or 4");
    for (int i = 0; i < static_cast<int>(rows.size()); ++i)
      for (int j = 0; j < 4; ++j) pm.m(i, j) = rows[i][j];
    if (rows.size() == 4 && !(pm.m.row(3) == Eigen::RowVector4d(0, 0, 0, 1)))
      fail(key + " row 4 must be 0 0 0 1 (a homogeneous transform)");
    pm.m.row(3) << 0, 0, 0, 1;
    return pm;
  }

  void pointAttribute(const std::string& content) {
    if (program_.points.empty()) fail("indented line before the first 'point'");
    ProgramPoint& p = program_.points.back();
    std::string key, ref, value;
    if (!splitKey(content, key, ref, value))
      fail("expected 'key: value' or 'key (reference): value', found '" + content + "'");
    const auto once = [&](bool present) {
      if (present) fail("'" + key + "' given twice for point " + std::to_string(p.index));
    };
    if (key == "description") {
      once(!p.description.empty());
      p.description = value;
    } else if (key == "speed") {
      once(p.speed.has_value());
      p.speed = number(value, "speed");
      if (!(*p.speed > 0)) fail("speed must be positive (m/s), found " + value);
      if (p.motion != Motion::lin) fail("speed applies to lin moves only (ptp moves run at the axis limits)");
    } else if (key == "paper_move") {
      once(p.paper_move.has_value());
      if (p.move.kind == MoveKind::start) fail("point 1 has no move matrix; give its paper_frame");
      p.paper_move = matrix(value, ref, key);
    } else if (key == "paper_frame") {
      once(p.paper_frame.has_value());
      p.paper_frame = matrix(value, ref, key);
    } else if (key == "erratum") {
      once(!p.erratum.empty());
      if (value.empty()) fail("empty erratum");
      p.erratum = value;
    } else {
      fail("unknown point attribute '" + key + "' (known: description, speed, paper_move, paper_frame, erratum)");
    }
  }

  const std::string& text_;
  Kind kind_;
  WeldProgram program_;
  int line_ = 0;
};

double maxAbs(const Eigen::Matrix4d& a, const Eigen::Matrix4d& b, int* row = nullptr, int* col = nullptr) {
  double worst = 0;
  if (row) *row = *col = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 4; ++j) {
      const double d = std::abs(a(i, j) - b(i, j));
      if (d > worst) {
        worst = d;
        if (row) *row = i, *col = j;
      }
    }
  return worst;
}

std::string eqName(const PrintedMatrix& m, int index, const char* what) {
  return m.reference.empty() ? std::string(what) + " of point " + std::to_string(index) : m.reference;
}

}  // namespace

Eigen::Matrix4d moveMatrix(const Move& m) {
  switch (m.kind) {
    case MoveKind::start:
    case MoveKind::cartesian:
      return trans(m.x, m.y, m.z);
    case MoveKind::cylindrical:
      return trans(0, 0, m.l) * rot(Eigen::Vector3d::UnitZ(), m.alpha) * trans(m.r, 0, 0);
    case MoveKind::spherical:
      return rot(Eigen::Vector3d::UnitZ(), m.gamma) * rot(Eigen::Vector3d::UnitY(), m.beta) * trans(0, 0, m.r);
  }
  return Eigen::Matrix4d::Identity();
}

int CellRobot::line(const std::string& key) const {
  for (const auto& [k, l] : lines)
    if (k == key) return l;
  return 0;
}

WeldProgram parseProgram(const std::string& text, const std::string& source) {
  return Parser(text, source, Parser::Kind::program).run();
}

WeldProgram parseCellFile(const std::string& text, const std::string& source) {
  return Parser(text, source, Parser::Kind::cell).run();
}

namespace {

std::string readProgramFile(const std::string& path, const char* what) {
  std::string text;  // the bare reason from core::readFile: ProgramError names the path
  if (const core::Result r = core::readFile(path, text, core::kProgramCap, ""); !r)
    throw ProgramError(path, 0, std::string("cannot open the ") + what + ": " + r.message);
  return text;
}

}  // namespace

WeldProgram loadProgram(const std::string& path) {
  return parseProgram(readProgramFile(path, "program file"), path);
}

WeldProgram loadCellFile(const std::string& path) {
  return parseCellFile(readProgramFile(path, "cell file"), path);
}

WeldProgram loadCellLines(const std::string& path) {
  return Parser(readProgramFile(path, "cell file"), path, Parser::Kind::either).run();
}

WeldProgram withCell(WeldProgram program, const WeldProgram& cell) {
  program.objects = cell.objects;
  program.tool_shapes = cell.tool_shapes;
  program.allowed_collisions = cell.allowed_collisions;
  program.robot = cell.robot;
  return program;
}

WeldProgram paperProgram() {
  return parseProgram(paperProgramText(), "programs/kr16ks_welding_paper.weld");
}

std::vector<Eigen::Matrix4d> composeFrames(const WeldProgram& program) {
  std::vector<Eigen::Matrix4d> frames;
  frames.reserve(program.points.size());
  for (const ProgramPoint& p : program.points)
    frames.push_back(frames.empty() ? moveMatrix(p.move) : Eigen::Matrix4d(frames.back() * moveMatrix(p.move)));
  return frames;
}

std::vector<PaperCheck> checkAgainstPaper(const WeldProgram& program, double tolerance) {
  const std::vector<Eigen::Matrix4d> frames = composeFrames(program);
  std::vector<PaperCheck> checks;
  for (std::size_t k = 0; k < program.points.size(); ++k) {
    const ProgramPoint& p = program.points[k];
    PaperCheck c;
    c.index = p.index;
    const Eigen::Matrix4d exact_move = moveMatrix(p.move);
    if (p.paper_move) c.move_diff = maxAbs(exact_move, p.paper_move->m, &c.move_worst_row, &c.move_worst_col);
    if (!p.paper_frame) {
      checks.push_back(c);
      continue;
    }
    const Eigen::Matrix4d& printed = p.paper_frame->m;
    c.has_paper_frame = true;
    c.max_abs_diff = maxAbs(frames[k], printed, &c.worst_row, &c.worst_col);
    c.worst_printed = printed(c.worst_row, c.worst_col);
    c.worst_correct = frames[k](c.worst_row, c.worst_col);
    c.agrees = c.max_abs_diff <= tolerance;
    const Eigen::Matrix4d move = p.paper_move ? p.paper_move->m : exact_move;
    const ProgramPoint* prev = k > 0 ? &program.points[k - 1] : nullptr;
    const Eigen::Matrix4d before = !prev               ? Eigen::Matrix4d::Identity()
                                   : prev->paper_frame ? prev->paper_frame->m
                                                       : frames[k - 1];
    c.own_product_diff = maxAbs(before * move, printed);
    const Eigen::Matrix3d r = printed.block<3, 3>(0, 0);
    c.orthonormality = (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
    const PaperCheck* prev_check = k > 0 ? &checks[k - 1] : nullptr;
    const bool prev_wrong = prev_check && prev_check->has_paper_frame && !prev_check->agrees;
    if (!c.agrees && prev_wrong)
      c.inherited_from = prev_check->inherited_from ? prev_check->inherited_from : prev_check->index;
    if (!c.agrees) {
      const std::string eq = eqName(*p.paper_frame, p.index, "the printed frame");
      std::string e = eq + " differs from the recomputed frame by " + fmt(c.max_abs_diff) + " (row " +
                      std::to_string(c.worst_row + 1) + ", column " + std::to_string(c.worst_col + 1) + ": printed " +
                      fmt(c.worst_printed) + ", correct " + fmt(c.worst_correct) + ")";
      if (c.move_diff > tolerance)
        e += "; its move matrix " + eqName(*p.paper_move, p.index, "") + " is wrong by " + fmt(c.move_diff) + " (row " +
             std::to_string(c.move_worst_row + 1) + ", column " + std::to_string(c.move_worst_col + 1) + ": printed " +
             fmt(p.paper_move->m(c.move_worst_row, c.move_worst_col)) + ", correct " +
             fmt(exact_move(c.move_worst_row, c.move_worst_col)) + ")";
      if (c.own_product_diff > tolerance)
        e += "; it is not the product of the paper's own factors (off by " + fmt(c.own_product_diff) +
             "): an arithmetic slip at this point";
      if (c.inherited_from)
        e +=
            "; it starts from the wrong frame of point " + std::to_string(k) +
            (c.inherited_from == static_cast<int>(k) ? std::string()
                                                     : " (wrong since point " + std::to_string(c.inherited_from) + ")");
      if (c.orthonormality > 10 * tolerance)
        e += "; its rotation is not orthonormal (max |R'R - I| = " + fmt(c.orthonormality) +
             "): no rigid motion has this matrix";
      if (!p.erratum.empty()) e += ". Why: " + p.erratum;
      c.errata = e;
    }
    checks.push_back(c);
  }
  return checks;
}

}  // namespace kuka_kdl::task
