// The text and JSON of one `ik` answer (kuka_kdl/report/ik_report.hpp), through the library's one JSON
// writer.
#include <kuka_kdl/core/constants.hpp>
#include <kuka_kdl/core/format.hpp>
#include <kuka_kdl/report/ik_report.hpp>

#include "../core/json_text.hpp"

namespace kuka_kdl::report {

std::string ikText(const IkReport& r) {
  std::string s = "solver " + r.solver + ": " + r.message + " (code " + std::to_string(r.error_code) + ")\n";
  if (!r.solved) return s;
  for (const IkSolutionRow& row : r.solutions) {
    if (row.branch >= 0) s += "branch " + std::to_string(row.branch) + "  ";
    for (std::size_t i = 0; i < row.q.size() && i < r.joint_names.size(); ++i)
      s += r.joint_names[i] + "=" + core::fixedNoNegativeZero(row.q[i] * 180 / core::kPi, 4) + " ";
    s += "deg  S=" + std::to_string(row.status) + " T=" + std::to_string(row.turn) +
         (row.in_limits ? "" : "  OUTSIDE LIMITS") + "\n";
  }
  return s;
}

std::string ikJson(const IkReport& r) {
  nlohmann::ordered_json j = core::detail::headerJson(r.model, r.robot, r.base, r.tip);
  j["solver"] = r.solver;
  j["joint_names"] = r.joint_names;
  j["target"] = core::detail::frameJson(r.target);
  j["error_code"] = r.error_code;
  j["message"] = r.message;
  if (!r.property.empty()) j["property"] = r.property;
  j["solutions"] = nlohmann::ordered_json::array();
  if (!r.solved) return core::detail::jsonText(j);
  for (const IkSolutionRow& row : r.solutions) {
    nlohmann::ordered_json s;
    s["q"] = row.q;
    s["status"] = row.status;
    s["turn"] = row.turn;
    s["in_limits"] = row.in_limits;
    if (row.branch >= 0) s["branch"] = row.branch;
    j["solutions"].push_back(s);
  }
  return core::detail::jsonText(j);
}

}  // namespace kuka_kdl::report
