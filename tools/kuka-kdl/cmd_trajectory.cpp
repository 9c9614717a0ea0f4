// kuka-kdl trajectory: the KR 6 chapter's trajectory torque study and kinematic control, written as
// CSV and a summary, with plots through tools/scripts/plot_trajectory.py (python3-matplotlib).
#include "cli_common.hpp"
#include "commands.hpp"

#include <kuka_kdl/dynamics/trajectory_study.hpp>
#include <kuka_kdl/core/norm.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

namespace kuka_kdl::cli {

namespace {

struct TrajectoryArgs {
  std::string model;
  std::string base = "base_link";
  std::string tip = "flange";
  std::string from = "1.1,-0.4,1.5";
  std::string to = "-0.2,0.3,1.7";
  std::string rpy = "0,0,0";
  double speed = 0.25;
  double dt = 0.002;
  double payload = 16;
  double gain = 20;
  std::string out;
  bool plot = false;
  bool json = false;
};

KDL::Vector vec3(const std::string& text, const std::string& what) {
  const auto v = parseNumberList(text, what);
  if (v.size() != 3) throw UsageError(what + ": expected 3 numbers");
  return KDL::Vector(v[0], v[1], v[2]);
}

bool isTrajectoryOutput(const std::string& name) {
  for (const char* n : {"trajectory.csv", "summary.txt", "summary.json", "q.png", "qd.png", "qdd.png", "tau.png",
                        "path_and_control.png"})
    if (name == n) return true;
  return false;
}

int runTrajectory(const TrajectoryArgs& a) {
  const LoadedChain loaded = loadChain(a.model, a.base, a.tip);
  dynamics::StudyOptions o;
  o.from = vec3(a.from, "--from");
  o.to = vec3(a.to, "--to");
  const KDL::Vector rpy = vec3(a.rpy, "--rpy");
  o.orientation = KDL::Rotation::RPY(rpy.x(), rpy.y(), rpy.z());
  if (!(a.speed > 0) || !(a.dt > 0) || !(a.payload >= 0) || !(a.gain >= 0) || !std::isfinite(a.speed) ||
      !std::isfinite(a.dt) || !std::isfinite(a.payload) || !std::isfinite(a.gain))
    throw UsageError("--speed and --dt must be finite and > 0, --payload and --gain finite and >= 0");
  o.speed = a.speed;
  o.dt = a.dt;
  o.payload = a.payload;
  o.gain = a.gain;
  // The default folder's name comes from the URDF: only safe characters of it reach the path.
  const std::string dir = a.out.empty() ? "trajectory_" + safeFileName(loaded.model->name()) : a.out;
  OutputDir out(dir, a.out.empty() ? "output folder" : "--out", isTrajectoryOutput);
  std::cerr << "kuka-kdl trajectory: " << fixed(std::ceil(core::norm(o.to - o.from) / o.speed / o.dt) + 1, 0)
            << " samples...\n";
  const dynamics::StudyResult r = dynamics::runTrajectoryStudy(loaded.chain, o);
  if (!r.ok) {
    std::cerr << "kuka-kdl trajectory: " << printable(r.message) << "\n" << out.keptMessage() << "\n";
    return kFindings;
  }
  std::ostringstream csv;
  csv << "t,x,y,z";
  for (const char* p : {"q_", "qd_", "qdd_", "tau_", "tau_le_"})
    for (const auto& n : r.joint_names) csv << "," << p << n;
  csv << ",manipulability,control_error\n";
  char buf[64];
  const auto num = [&](double v) {
    std::snprintf(buf, sizeof buf, "%.10g", v);
    return std::string(buf);
  };
  for (const auto& s : r.samples) {
    csv << num(s.t) << "," << num(s.desired.p.x()) << "," << num(s.desired.p.y()) << "," << num(s.desired.p.z());
    for (const KDL::JntArray* v : {&s.q, &s.qd, &s.qdd, &s.tau, &s.tau_le})
      for (unsigned i = 0; i < 6; ++i) csv << "," << num((*v)(i));
    csv << "," << num(s.manipulability) << "," << num(s.control_error) << "\n";
  }

  // The chapter's reported maxima (§5): about 1250 N·m and 12.7 rpm at joint 2.
  std::size_t worst_tau = 0;
  for (std::size_t i = 1; i < 6; ++i)
    if (r.max_abs_tau[i] > r.max_abs_tau[worst_tau]) worst_tau = i;
  const double rpm_a2 = r.max_abs_qd[1] * 60 / (2 * M_PI);
  std::vector<std::string> over;
  for (std::size_t i = 0; i < 6; ++i)
    if (r.max_abs_qd[i] > r.velocity_limit[i]) over.push_back(r.joint_names[i]);
  nlohmann::ordered_json j = jsonHeader(loaded);
  j["from"] = {o.from.x(), o.from.y(), o.from.z()};
  j["to"] = {o.to.x(), o.to.y(), o.to.z()};
  j["speed"] = o.speed;
  j["payload_kg"] = o.payload;
  j["samples"] = r.samples.size();
  j["max_abs_tau"] = r.max_abs_tau;
  j["max_abs_qd"] = r.max_abs_qd;
  j["velocity_limit"] = r.velocity_limit;
  j["joints_over_speed_limit"] = over;
  j["max_rel_diff_rne_lagrange"] = r.max_rel_diff_le;
  j["min_manipulability"] = r.min_manipulability;
  j["final_control_error_m"] = r.final_control_error;
  j["chapter"] = {{"max_torque_nm", 1250}, {"max_speed_joint2_rpm", 12.7}};
  j["ours"] = {{"max_torque_nm", r.max_abs_tau[worst_tau]},
               {"max_torque_joint", r.joint_names[worst_tau]},
               {"max_speed_joint2_rpm", rpm_a2}};
  j["csv"] = dir + "/trajectory.csv";
  std::ostringstream text;
  text << "trajectory study: " << loaded.model->name() << ", " << r.samples.size() << " samples, " << o.speed
       << " m/s, payload " << o.payload << " kg\n";
  for (std::size_t i = 0; i < 6; ++i)
    text << "  " << r.joint_names[i] << ": max |tau| " << fixed(r.max_abs_tau[i], 1) << " N·m, max |qd| "
         << fixed(r.max_abs_qd[i] * 180 / M_PI, 1) << " deg/s (limit " << fixed(r.velocity_limit[i] * 180 / M_PI, 0)
         << ")" << (r.max_abs_qd[i] > r.velocity_limit[i] ? "  OVER THE LIMIT" : "") << "\n";
  text << "  largest torque " << fixed(r.max_abs_tau[worst_tau], 1) << " N·m at " << r.joint_names[worst_tau]
       << " (chapter: about 1250 N·m); joint 2 up to " << fixed(rpm_a2, 2) << " rpm (chapter: 12.7 rpm)\n";
  text << "  RNE vs Lagrange-Euler: max relative difference " << r.max_rel_diff_le << "\n";
  text << "  smallest manipulability " << r.min_manipulability << "; resolved-rate control (K = " << o.gain
       << "/s) ends " << fixed(1000 * r.final_control_error, 6) << " mm off the path\n";
  try {  // every file into the temporary folder, then swapped in for DIR
    out.write("trajectory.csv", csv.str());
    out.write("summary.json", jsonText(j));
    out.write("summary.txt", text.str());
    if (a.plot) {
      runPlotScript("plot_trajectory.py", out.staging());
      for (const char* png : {"q.png", "qd.png", "qdd.png", "tau.png", "path_and_control.png"}) out.add(png);
    }
    out.commit();
  } catch (const UsageError& e) {
    throw UsageError(std::string(e.what()) + "\n" + out.keptMessage());
  }
  if (a.json)
    std::cout << jsonText(j);
  else
    std::cout << text.str() << "  written to " << dir << "/\n";
  return kOk;
}

}  // namespace

Action addTrajectoryCommand(CLI::App& app) {
  auto args = std::make_shared<TrajectoryArgs>();
  CLI::App* sub = app.add_subcommand("trajectory", "The chapter's trajectory torque study and kinematic control");
  sub->add_option("MODEL", args->model, "URDF file, '-' for stdin, or a built-in model (kr16ks, kr6)")->required();
  sub->add_option("--base", args->base, "base link of the chain")->capture_default_str();
  sub->add_option("--tip", args->tip, "tip link (the payload is fixed to it)")->capture_default_str();
  sub->add_option("--from", args->from, "path start x,y,z (m)")->capture_default_str();
  sub->add_option("--to", args->to, "path end x,y,z (m)")->capture_default_str();
  sub->add_option("--rpy", args->rpy, "fixed tip orientation roll,pitch,yaw (rad)")->capture_default_str();
  sub->add_option("--speed", args->speed, "tool speed (m/s)")->capture_default_str()->check(finiteNumber());
  sub->add_option("--dt", args->dt, "sample period (s)")->capture_default_str()->check(finiteNumber());
  sub->add_option("--payload", args->payload, "payload at the tip (kg)")->capture_default_str()->check(finiteNumber());
  sub->add_option("--gain", args->gain, "resolved-rate gain K (1/s)")->capture_default_str()->check(finiteNumber());
  sub->add_option("--out", args->out, "output folder (default trajectory_<robot>)");
  sub->add_flag("--plot", args->plot, "also write PNG plots (python3-matplotlib)");
  sub->add_flag("--json", args->json, "print the summary as JSON");
  return [args] { return runTrajectory(*args); };
}

}  // namespace kuka_kdl::cli
