// kuka-kdl trajectory: the KR 6 chapter's trajectory torque study and kinematic control, written as
// CSV and a summary, with plots through tools/scripts/plot_trajectory.py (python3-matplotlib).
#include "cli_common.hpp"
#include "commands.hpp"
#include "view_page.hpp"

#include <kuka_kdl/dynamics/massless.hpp>
#include <kuka_kdl/task/trajectory_report.hpp>
#include <kuka_kdl/task/trajectory_study.hpp>
#include <kuka_kdl/core/constants.hpp>
#include <kuka_kdl/core/norm.hpp>

#include <cmath>
#include <iostream>
#include <memory>

namespace kuka_kdl::cli {

namespace {

struct TrajectoryArgs {
  std::string model;
  std::string base;  // empty: base_link or the root
  std::string tip;   // empty: flange, else tool0 or the end of the serial chain (loadToolChain)
  std::string from = "1.1,-0.4,1.5";
  std::string to = "-0.2,0.3,1.7";
  std::string rpy = "0,0,0";
  double speed = 0.25;
  double dt = 0.002;
  double payload = 16;
  double gain = 20;
  std::size_t max_samples = task::StudyOptions().max_samples;
  std::string out;
  bool plot = false;
  bool json = false;
  bool degrees = false;  ///< --rpy in degrees
};

KDL::Vector vec3(const std::string& text, const std::string& what) {
  const auto v = parseNumberList(text, what);
  if (v.size() != 3) throw UsageError(what + ": expected 3 numbers");
  return KDL::Vector(v[0], v[1], v[2]);
}

bool isTrajectoryOutput(const std::string& name) {
  for (const char* n : {"trajectory.csv", "summary.txt", "summary.json", "q.png", "qd.png", "qdd.png", "tau.png",
                        "path_and_control.png", "trajectory.html"})
    if (name == n) return true;
  return false;
}

task::StudyOptions studyOptions(const TrajectoryArgs& a) {
  task::StudyOptions o;
  o.from = vec3(a.from, "--from");
  o.to = vec3(a.to, "--to");
  const KDL::Vector rpy = vec3(a.rpy, "--rpy") * (a.degrees ? core::kDeg : 1.0);
  o.orientation = KDL::Rotation::RPY(rpy.x(), rpy.y(), rpy.z());
  if (!(a.speed > 0) || !(a.dt > 0) || !(a.payload >= 0) || !(a.gain >= 0) || !std::isfinite(a.speed) ||
      !std::isfinite(a.dt) || !std::isfinite(a.payload) || !std::isfinite(a.gain))
    throw UsageError("--speed and --dt must be finite and > 0, --payload and --gain finite and >= 0");
  o.speed = a.speed;
  o.dt = a.dt;
  o.payload = a.payload;
  o.gain = a.gain;
  o.max_samples = a.max_samples;  // a longer study is refused before any work (exit 1, as a too-fine dt was)
  return o;
}

int runTrajectory(const TrajectoryArgs& a) {
  const LoadedChain loaded = loadToolChain(a.model, a.base, a.tip);
  const task::StudyOptions o = studyOptions(a);
  // The default folder's name comes from the URDF: only safe characters of it reach the path.
  const std::string dir = a.out.empty() ? "trajectory_" + safeFileName(loaded.model->name()) : a.out;
  OutputDir out(dir, a.out.empty() ? "output folder" : "--out", isTrajectoryOutput);
  if (const std::string w = dynamics::masslessWarning(loaded.chain); !w.empty())
    std::cerr << "kuka-kdl trajectory: warning: " << printable(w) << "\n";
  std::cerr << "kuka-kdl trajectory: " << fixed(std::ceil(core::norm(o.to - o.from) / o.speed / o.dt) + 1, 0)
            << " samples...\n";
  const task::StudyResult r = task::runTrajectoryStudy(loaded.chain, o);
  if (!r.result) {
    std::cerr << "kuka-kdl trajectory: " << printable(r.result.message) << "\n" << out.keptMessage() << "\n";
    return kFindings;
  }
  const task::ReportHeader header = reportHeader(loaded);
  const std::string json = task::trajectoryJson(header, o, r, dir + "/trajectory.csv");
  const std::string text = task::trajectorySummaryText(header, o, r);
  try {  // every file into the temporary folder, then swapped in for DIR
    out.write("trajectory.csv", task::trajectoryCsv(r));
    out.write("summary.json", json);
    out.write("summary.txt", text);
    // kuka-kdl view of the study just run (docs/view.md), from its result in full precision.
    writePathPage(out, "trajectory.html", "kuka-kdl trajectory", loaded, view::pathOf(r, o));
    if (a.plot) {
      runPlotScript("plot_trajectory.py", out.staging());
      for (const char* png : {"q.png", "qd.png", "qdd.png", "tau.png", "path_and_control.png"}) out.add(png);
    }
    out.commit();
  } catch (const UsageError& e) {
    throw UsageError(std::string(e.what()) + "\n" + out.keptMessage());
  }
  if (a.json)
    std::cout << json;
  else
    std::cout << text << "  written to " << dir << "/\n";
  return kOk;
}

}  // namespace

Action addTrajectoryCommand(CLI::App& app) {
  auto args = std::make_shared<TrajectoryArgs>();
  CLI::App* sub = app.add_subcommand("trajectory", "The chapter's trajectory torque study and kinematic control");
  sub->add_option("MODEL", args->model, "URDF file, '-' for stdin, or a built-in model (kr16ks, kr6)")->required();
  sub->add_option("--base", args->base, "base link of the chain; default: base_link, else the root");
  sub->add_option("--tip", args->tip,
                  "tip link (the payload is fixed to it); default: flange, else tool0 or the end of the serial chain");
  sub->add_option("--from", args->from, "path start x,y,z (m)")->capture_default_str();
  sub->add_option("--to", args->to, "path end x,y,z (m)")->capture_default_str();
  sub->add_option("--rpy", args->rpy, "fixed tip orientation roll,pitch,yaw (rad, or deg with --deg)")
      ->capture_default_str();
  sub->add_flag("--deg", args->degrees, "--rpy is in degrees");
  sub->add_option("--speed", args->speed, "tool speed (m/s)")->capture_default_str()->check(finiteNumber());
  sub->add_option("--dt", args->dt, "sample period (s)")->capture_default_str()->check(finiteNumber());
  sub->add_option("--payload", args->payload, "payload at the tip (kg)")->capture_default_str()->check(finiteNumber());
  sub->add_option("--gain", args->gain, "resolved-rate gain K (1/s)")->capture_default_str()->check(finiteNumber());
  sub->add_option("--max-samples", args->max_samples,
                  "the most path samples; a longer study (length / speed / dt) is refused before any work")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  sub->add_option("--out", args->out, "output folder (default trajectory_<robot>)");
  sub->add_flag("--plot", args->plot, "also write PNG plots (python3-matplotlib)");
  sub->add_flag("--json", args->json, "print the summary as JSON");
  return [args] { return runTrajectory(*args); };
}

}  // namespace kuka_kdl::cli
