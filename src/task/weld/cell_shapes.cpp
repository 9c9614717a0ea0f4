// The cell shapes of a weld program file: "object:" and "tool_shape:" lines (task/weld_program.hpp).
#include <kuka_kdl/conventions/kuka_pose.hpp>
#include <kuka_kdl/core/format.hpp>
#include <kuka_kdl/task/weld_program.hpp>

#include "weld_detail.hpp"

#include <cmath>
#include <map>
#include <sstream>

namespace kuka_kdl::task {

namespace {

bool positiveNumber(const std::string& text, double& v) {
  std::string problem;
  const std::optional<double> n = core::finiteNumber(text, problem);
  if (!n || !(*n > 0)) return false;
  v = *n;
  return true;
}

// The shape's own dimensions after its kind: how many, and what they are.
std::string readSize(std::istringstream& words, CellShape& out) {
  static const std::map<std::string, std::pair<std::size_t, const char*>> dims = {
      {"box", {3, "X Y Z (m)"}},
      {"cylinder", {2, "RADIUS LENGTH (m)"}},
      {"sphere", {1, "RADIUS (m)"}},
      {"half_space", {0, ""}},
      {"mesh", {0, ""}}};
  const auto d = dims.find(out.shape);
  if (d == dims.end())
    return "unknown shape '" + core::printableText(out.shape) + "' (box, cylinder, sphere, half_space or mesh)";
  for (std::size_t i = 0; i < d->second.first; ++i) {
    std::string word;
    double v = 0;
    if (!(words >> word) || word.find('=') != std::string::npos || !positiveNumber(word, v))
      return "a " + out.shape + " needs " + d->second.second + ", each a finite number > 0";
    out.size.push_back(v);
  }
  return "";
}

}  // namespace

std::string parseCellShape(const std::string& text, bool tool, const std::string& program_dir, CellShape& out) {
  std::istringstream words(text);
  out = CellShape{};
  out.frame = tool ? CellShape::Frame::flange : CellShape::Frame::robot;
  if (!(words >> out.name >> out.shape))
    return std::string("expected '") + (tool ? "tool_shape" : "object") + ": NAME SHAPE …'";
  if (std::string problem = readSize(words, out); !problem.empty()) return problem;
  if (out.shape == "half_space" && tool) return "a half-space can only be a cell object";
  if (out.shape == "mesh") {
    if (!(words >> out.mesh_file) || out.mesh_file.find('=') != std::string::npos)
      return "a mesh needs its FILE (STL or DAE, relative to the program file)";
    if (out.mesh_file[0] != '/' && !program_dir.empty()) out.mesh_file = program_dir + "/" + out.mesh_file;
  }
  std::string rest, word;
  while (words >> word) rest += word + " ";
  std::string frame_problem;
  const std::string problem = detail::readCellPose(
      rest, out.pose,
      [&](const std::string& key, const std::string& value) {
        if (key != "frame" || tool) return false;
        if (value != "robot" && value != "workpiece")
          frame_problem = "frame must be robot (base_link) or workpiece (the program's frames), found '" +
                          core::printableText(value) + "'";
        out.frame = value == "robot" ? CellShape::Frame::robot : CellShape::Frame::workpiece;
        return true;
      },
      tool ? "" : " or frame=");
  return frame_problem.empty() ? problem : frame_problem;
}

namespace detail {

std::string readCellPose(const std::string& text, KDL::Frame& out,
                         const std::function<bool(const std::string& key, const std::string& value)>& extra,
                         const std::string& extra_names) {
  std::istringstream words(text);
  std::map<std::string, double> v;
  std::string word;
  while (words >> word) {
    const std::size_t eq = word.find('=');
    const std::string key = eq == std::string::npos ? word : word.substr(0, eq);
    const std::string value = eq == std::string::npos ? "" : word.substr(eq + 1);
    if (extra && extra(key, value)) continue;
    if (key.size() != 1 || std::string("xyzabc").find(key) == std::string::npos || v.count(key))
      return "expected x= y= z= (m) a= b= c= (deg)" + extra_names + ", each once, found '" + core::printableText(word) +
             "'";
    std::string problem;
    const std::optional<double> n = core::finiteNumber(value, problem);
    if (!n) return key + ": " + problem;
    v[key] = *n;
  }
  out = conventions::fromKukaXyzAbc({v["x"] * 1000, v["y"] * 1000, v["z"] * 1000, v["a"], v["b"], v["c"]});
  return "";
}

}  // namespace detail

}  // namespace kuka_kdl::task
