// The trajectory study's result as text, JSON and CSV (trajectory_report.hpp).
#include <kuka_kdl/core/constants.hpp>
#include <kuka_kdl/core/format.hpp>
#include <kuka_kdl/task/assumptions.hpp>
#include <kuka_kdl/task/trajectory_report.hpp>

#include "../json_text.hpp"

#include <sstream>
#include <vector>

namespace kuka_kdl::task {

namespace {

// The chapter's reported maxima (§5): about 1250 N·m and 12.7 rpm at joint 2.
constexpr int kChapterMaxTorque = 1250;  // N·m
constexpr double kChapterJoint2Rpm = 12.7;

std::string num(double v, int decimals) {
  return core::fixedNoNegativeZero(v, decimals);
}

std::size_t worstTorqueJoint(const StudyResult& r) {
  std::size_t worst = 0;
  for (std::size_t i = 1; i < 6; ++i)
    if (r.max_abs_tau[i] > r.max_abs_tau[worst]) worst = i;
  return worst;
}

double joint2Rpm(const StudyResult& r) {
  return r.max_abs_qd[1] * 60 / core::kTwoPi;
}

}  // namespace

Assumptions trajectoryAssumptions(const ReportHeader& header, const StudyOptions& o) {
  Assumptions a;
  a.effort_limits = effortLimitsAssumption(header.robot);
  const StudyOptions defaults;
  if (o.payload == defaults.payload && o.payload_cog == defaults.payload_cog)
    a.payload = payloadAssumption(o.payload, o.payload_cog, "the tip frame",
                                  "the chapter's 16 kg, at a centre of mass it does not give");
  return a;  // the study checks no acceleration limits: none assumed
}

std::string trajectorySummaryText(const ReportHeader& header, const StudyOptions& o, const StudyResult& r) {
  const std::size_t worst = worstTorqueJoint(r);
  std::ostringstream text;
  using core::printableText;  // names from the user's files: one line each, no control characters
  text << "trajectory study: " << printableText(header.robot) << ", " << r.samples.size() << " samples, "
       << core::general(o.speed) << " m/s, payload " << core::general(o.payload) << " kg\n";
  for (std::size_t i = 0; i < 6; ++i)
    text << "  " << printableText(r.joint_names[i]) << ": max |tau| " << num(r.max_abs_tau[i], 1) << " N·m, max |qd| "
         << num(r.max_abs_qd[i] * 180 / core::kPi, 1) << " deg/s (limit "
         << num(r.velocity_limit[i] * 180 / core::kPi, 0) << ")"
         << (r.max_abs_qd[i] > r.velocity_limit[i] ? "  OVER THE LIMIT" : "") << "\n";
  text << "  largest torque " << num(r.max_abs_tau[worst], 1) << " N·m at " << printableText(r.joint_names[worst])
       << " (chapter: about 1250 N·m); joint 2 up to " << num(joint2Rpm(r), 2) << " rpm (chapter: 12.7 rpm)\n";
  text << "  RNE vs Lagrange-Euler: max relative difference " << core::general(r.max_rel_diff_le) << "\n";
  text << "  smallest manipulability " << core::general(r.min_manipulability)
       << "; resolved-rate control (K = " << core::general(o.gain) << "/s) ends "
       << num(1000 * r.final_control_error, 6) << " mm off the path\n";
  return text.str();
}

std::string trajectoryJson(const ReportHeader& header, const StudyOptions& o, const StudyResult& r,
                           const std::string& csv_path) {
  const std::size_t worst = worstTorqueJoint(r);
  std::vector<std::string> over;
  for (std::size_t i = 0; i < 6; ++i)
    if (r.max_abs_qd[i] > r.velocity_limit[i]) over.push_back(r.joint_names[i]);
  nlohmann::ordered_json j = detail::headerJson(header);
  j["from"] = {o.from.x(), o.from.y(), o.from.z()};
  j["to"] = {o.to.x(), o.to.y(), o.to.z()};
  j["speed"] = o.speed;
  j["payload_kg"] = o.payload;
  j["samples"] = r.samples.size();
  j["max_abs_tau"] = r.max_abs_tau;
  j["max_abs_qd"] = r.max_abs_qd;
  j["velocity_limit"] = r.velocity_limit;
  j["effort_limit"] = r.effort_limit;
  j["joints_over_speed_limit"] = over;
  j["max_rel_diff_rne_lagrange"] = r.max_rel_diff_le;
  j["min_manipulability"] = r.min_manipulability;
  j["final_control_error_m"] = r.final_control_error;
  j["chapter"] = {{"max_torque_nm", kChapterMaxTorque}, {"max_speed_joint2_rpm", kChapterJoint2Rpm}};
  j["ours"] = {{"max_torque_nm", r.max_abs_tau[worst]},
               {"max_torque_joint", r.joint_names[worst]},
               {"max_speed_joint2_rpm", joint2Rpm(r)}};
  j["assumed"] = nlohmann::ordered_json::object();
  for (const auto& [key, why] : trajectoryAssumptions(header, o).entries()) j["assumed"][key] = why;
  j["csv"] = csv_path;
  return detail::jsonText(j);
}

std::string trajectoryCsv(const StudyResult& r) {
  std::ostringstream csv;
  csv << "t,x,y,z";
  for (const char* p : {"q_", "qd_", "qdd_", "tau_", "tau_le_"})
    for (const auto& n : r.joint_names) csv << "," << p << n;
  csv << ",manipulability,control_error\n";
  const auto g = [](double v) { return detail::csvNumber(v, 10); };
  for (const auto& s : r.samples) {
    csv << g(s.t) << "," << g(s.desired.p.x()) << "," << g(s.desired.p.y()) << "," << g(s.desired.p.z());
    for (const KDL::JntArray* v : {&s.q, &s.qd, &s.qdd, &s.tau, &s.tau_le})
      for (unsigned i = 0; i < 6; ++i) csv << "," << g((*v)(i));
    csv << "," << g(s.manipulability) << "," << g(s.control_error) << "\n";
  }
  return csv.str();
}

}  // namespace kuka_kdl::task
