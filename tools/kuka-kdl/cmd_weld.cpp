// kuka-kdl weld: the KR-16KS welding paper's 11-point program (or any program in that format) checked
// against the paper, placed in the cell, solved, timed, written as CSV, plots, summary and KRL.
#include "cli_common.hpp"
#include "commands.hpp"
#include "view_page.hpp"

#include <kuka_kdl/collision/acm.hpp>
#include <kuka_kdl/collision/collision_model.hpp>
#include <kuka_kdl/conventions/kuka_pose.hpp>
#include <kuka_kdl/dynamics/massless.hpp>
#include <kuka_kdl/task/krl.hpp>
#include <kuka_kdl/task/placement_search.hpp>
#include <kuka_kdl/task/weld_job.hpp>
#include <kuka_kdl/task/weld_report.hpp>
#include <kuka_kdl/task/weld_stages.hpp>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>

namespace kuka_kdl::cli {

namespace {

struct WeldArgs {
  std::string program;  // empty: the built-in paper program
  std::string cell;     // --cell FILE: the cell lines of FILE instead of the program's
  std::string robot;    // empty: the cell's robot:, else kr16ks
  std::string base, tip, home;
  bool degrees = false;  // --home in degrees
  std::string placement, tool;
  std::optional<double> payload;  // none: the cell's default
  int status = -1;
  double dt = 0.01;
  std::size_t max_samples = task::WeldCell{}.max_samples;  // the path's samples (duration / dt) at most
  double ptp_override = 1;
  std::string out;
  std::string krl_name = "weld_paper";
  bool json = false;
  bool no_plot = false;
  bool search_placement = false;
  unsigned threads = 0;  // --search-placement: 0 = all cores
  bool no_collisions = false;
  std::string acm;  // --acm FILE.srdf
  std::vector<std::string> package_paths;
  bool krl_name_given = false;
  std::string grid_x, grid_y, grid_z, grid_a;  // --grid-x MIN,MAX ...
  std::optional<double> grid_step, grid_a_step, max_reach_ratio, min_wrist_distance;
};

KDL::Frame kukaFrame(const std::string& text, const std::string& what) {
  const auto v = parseNumberList(text, what);
  if (v.size() != 6)
    throw UsageError(what + ": expected X,Y,Z,A,B,C (mm, deg), found " + std::to_string(v.size()) + " numbers");
  return conventions::fromKukaXyzAbc({v[0], v[1], v[2], v[3], v[4], v[5]});
}

// The names a weld run writes into --out DIR (the KRL module under any --krl-name).
bool isWeldOutput(const std::string& name) {
  static const char* const fixed_names[] = {
      "weld_path.csv",    "summary.txt",        "summary.json",   "weld_joints.png",  "weld_speeds.png",
      "weld_torques.png", "weld_tool_path.png", "weld_cell.html", "weld_program.csv", "weld_program.json"};
  for (const char* n : fixed_names)
    if (name == n) return true;
  const std::size_t dot = name.rfind('.');
  if (dot == std::string::npos) return false;
  const std::string stem = name.substr(0, dot), ext = name.substr(dot);
  return (ext == ".src" || ext == ".dat") && task::isValidKrlName(stem);
}

// The program, its label, and with --cell the cell file's lines in place of the program's.
std::pair<task::WeldProgram, std::string> weldProgram(const WeldArgs& a) {
  try {
    task::WeldProgram program = a.program.empty()
                                    ? task::paperProgram()
                                    : task::parseProgram(readInput(a.program, kProgramCap, "PROGRAM"), a.program);
    const std::string label = a.program.empty() ? "built-in: programs/kr16ks_welding_paper.weld" : a.program;
    if (a.cell.empty()) return {program, label};
    const task::WeldProgram cell = task::parseCellFile(readInput(a.cell, kProgramCap, "--cell"), a.cell);
    return {task::withCell(std::move(program), cell), label + ", cell " + a.cell};
  } catch (const task::ProgramError& e) {
    throw UsageError(e.what());
  }
}

// "FILE:LINE: " of the program or cell line that set \p key (for messages about its value), else "".
std::string cellLine(const task::WeldProgram& program, const std::string& key) {
  const int line = program.robot.line(key);
  return line > 0 ? printable(program.robot.source) + ":" + std::to_string(line) + ": " : "";
}

// The library's cell validation, its message naming the option that set the field ("--dt must be in (0, 1] s").
void checkCell(const task::WeldCell& cell) {
  const core::Result r = task::validateWeldCell(
      cell, {{"payload", "--payload"}, {"dt", "--dt"}, {"ptp_override", "--ptp-override"}, {"status", "--status"}});
  if (!r) throw UsageError(r.message);
}

// HOME inside the chain's limits (validateWeldJob's check), said before the job as a usage error naming where
// HOME came from: --home, the cell's home: line, or the default.
void checkHome(const WeldArgs& a, const task::WeldProgram& program, const LoadedChain& loaded,
               const task::WeldCell& cell) {
  const core::Result r = task::validateWeldJob(loaded.chain, program, cell);
  if (r || r.where != "cell.home") return;
  const std::string origin = !a.home.empty()                   ? "--home: "
                             : !program.robot.home_deg.empty() ? cellLine(program, "home")
                                                               : "the default HOME: ";
  throw UsageError(origin + r.message);
}

// The chain: --robot, else the cell's robot:, else kr16ks; its ends --base/--tip, else the cell's, else
// loadToolChain (flange when the model has it).
LoadedChain weldChain(const WeldArgs& a, const task::WeldProgram& program) {
  const task::CellRobot& r = program.robot;
  const std::string robot = !a.robot.empty() ? a.robot : !r.model.empty() ? r.model : "kr16ks";
  const std::string base = !a.base.empty() ? a.base : r.base, tip = !a.tip.empty() ? a.tip : r.tip;
  return loadToolChain(robot, base, tip);
}

task::WeldCell weldCell(const WeldArgs& a, const task::WeldProgram& program, const LoadedChain& loaded) {
  task::WeldCell cell = task::defaultWeldCell(loaded.chain);
  if (const core::Result r = task::applyCellRobot(program.robot, loaded.chain, cell); !r) throw UsageError(r.message);
  if (!a.home.empty()) cell.home = parseJointValues(a.home, "--home", loaded.chain.dof(), a.degrees);
  if (!a.placement.empty()) cell.placement = kukaFrame(a.placement, "--placement");
  if (!a.tool.empty()) cell.tool = kukaFrame(a.tool, "--tool");
  if (a.payload) cell.payload = *a.payload;
  cell.dt = a.dt;
  cell.max_samples = a.max_samples;
  cell.ptp_override = a.ptp_override;
  cell.status = a.status;
  checkCell(cell);
  cell.ptp_override = std::round(a.ptp_override * 100) / 100;  // whole percent, as $VEL_AXIS holds it
  return cell;
}

// "placements 40 % (32130 of 80325)" on one stderr line, rewritten in place (only when stderr is a terminal).
void showProgress(long done, long total) {
  std::cerr << "\rkuka-kdl weld: placements " << 100 * done / std::max(1L, total) << " % (" << done << " of " << total
            << ")" << (done == total ? "\n" : "") << std::flush;
}

// MIN,MAX of a --grid-* option.
void gridRange(const std::string& text, const char* what, double& lo, double& hi) {
  if (text.empty()) return;
  const std::vector<double> v = parseNumberList(text, what);
  if (v.size() != 2 || !(v[0] <= v[1]))
    throw UsageError(std::string(what) + ": expected MIN,MAX with MIN <= MAX, found '" + printable(text) + "'");
  lo = v[0];
  hi = v[1];
}

task::PlacementGrid placementGrid(const WeldArgs& a) {
  task::PlacementGrid grid;
  gridRange(a.grid_x, "--grid-x", grid.x_min, grid.x_max);
  gridRange(a.grid_y, "--grid-y", grid.y_min, grid.y_max);
  gridRange(a.grid_z, "--grid-z", grid.z_min, grid.z_max);
  gridRange(a.grid_a, "--grid-a", grid.a_min, grid.a_max);
  for (const auto& [value, field, what] :
       {std::tuple{a.grid_step, &grid.step, "--grid-step"}, std::tuple{a.grid_a_step, &grid.a_step, "--grid-a-step"}})
    if (value) {
      if (!(*value > 0)) throw UsageError(std::string(what) + " must be > 0");
      *field = *value;
    }
  if (a.max_reach_ratio) {
    if (!(*a.max_reach_ratio > 0 && *a.max_reach_ratio <= 1)) throw UsageError("--max-reach-ratio must be in (0, 1]");
    grid.max_reach_ratio = *a.max_reach_ratio;
  }
  if (a.min_wrist_distance) {
    if (!(*a.min_wrist_distance >= 0)) throw UsageError("--min-wrist-distance must be >= 0 (m)");
    grid.min_wrist_axis_distance = *a.min_wrist_distance;
  }
  grid.threads = a.threads;
  return grid;
}

int searchPlacement(const LoadedChain& loaded, const task::WeldProgram& program, const task::WeldCell& cell,
                    const WeldArgs& a) {
  task::PlacementGrid grid = placementGrid(a);
  const unsigned threads = a.threads;
  if (isatty(STDERR_FILENO)) grid.progress = showProgress;
  std::cerr << "kuka-kdl weld: searching the placement grid (X " << grid.x_min << ".." << grid.x_max << ", Y "
            << grid.y_min << ".." << grid.y_max << ", Z " << grid.z_min << ".." << grid.z_max << " mm step "
            << grid.step << ", A " << grid.a_min << ".." << grid.a_max << " deg step " << grid.a_step << ") on "
            << (threads == 0 ? "all cores" : std::to_string(threads) + " threads") << "...\n";
  const task::PlacementSearchResult s = task::searchPlacement(loaded.chain, program, cell, grid);
  if (s.result.outcome == core::Outcome::invalid_input) throw UsageError(s.result.message);
  std::string reasons;
  for (const auto& [why, n] : s.rejected) reasons += (reasons.empty() ? "" : ", ") + std::to_string(n) + " " + why;
  if (!s.found()) {
    std::cout << "no placement of the grid solves the job within the limits and the margins (" << s.evaluated
              << " evaluated; rejected: " << reasons << ")\n";
    if (s.best_rejected) {
      const conventions::KukaXyzAbc p = conventions::toKukaXyzAbc(s.best_rejected->placement);
      std::cout << "  nearest: --placement " << fixed(p.x, 0) << "," << fixed(p.y, 0) << "," << fixed(p.z, 0) << ","
                << fixed(p.a, 0) << ",0,0 (" << s.best_rejected->reason << "): " << printable(s.best_rejected->detail)
                << "\n";
    }
    return kFindings;
  }
  const conventions::KukaXyzAbc p = conventions::toKukaXyzAbc(s.placement);
  std::cout << "best placement: --placement " << fixed(p.x, 0) << "," << fixed(p.y, 0) << "," << fixed(p.z, 0) << ","
            << fixed(p.a, 0) << "," << fixed(p.b, 0) << "," << fixed(p.c, 0) << "\n"
            << "  score " << fixed(s.score, 1) << " deg = min(axis-limit margin "
            << fixed(s.job.min_limit_margin_deg, 1) << " deg, |A5| " << fixed(s.job.min_abs_a5_deg, 1)
            << " deg); wrist >= " << fixed(s.job.min_wrist_axis_distance, 3)
            << " m from A1; reach <= " << fixed(100 * s.job.max_reach_ratio, 1) << " %; Status " << s.job.status
            << "\n  " << s.accepted << " of " << s.evaluated
            << " placements accepted (reach <= " << fixed(100 * grid.max_reach_ratio, 0)
            << " %, wrist >= " << fixed(grid.min_wrist_axis_distance, 2) << " m from A1, every limit respected)\n"
            << "  rejected: " << reasons << "\n"
            << (cell.collision
                    ? "  collisions: the accepted placements run with the collision check in score order until one "
                      "is free; those below it are not checked\n"
                    : "  collisions: not checked (--no-collisions)\n");
  return kOk;
}

// Every file of a solved job into the staging folder, then swapped in for DIR; the names written.
std::vector<std::string> writeWeldFiles(OutputDir& out, const WeldArgs& a, const LoadedChain& loaded,
                                        const task::WeldReportInputs& inputs, const task::WeldProgram& program,
                                        const task::WeldCell& cell, const task::WeldResult& r, const std::string& text,
                                        const std::string& json) {
  try {
    out.write("weld_path.csv", task::weldSamplesCsv(r, loaded.chain.jointNames()));
    if (task::krlProblem(loaded.chain.chain).empty()) {
      const task::KrlModule krl = task::writeKrl(a.krl_name, program, cell, r);
      out.write(krl.name + ".src", krl.src);
      out.write(krl.name + ".dat", krl.dat);
    } else {  // any other arm: the joint-space program
      const std::vector<std::string> names = loaded.chain.jointNames();
      out.write("weld_program.csv", task::jointProgramCsv(program, cell, r, names));
      out.write("weld_program.json", task::jointProgramJson(inputs, program, cell, r, names));
    }
    out.write("summary.txt", text);
    out.write("summary.json", json);
    // kuka-kdl view of the job just run (docs/view.md), from its result in full precision.
    writePathPage(out, "weld_cell.html", "kuka-kdl weld", loaded, view::pathOf(r, program, cell, inputs.program_label));
    if (!a.no_plot) {
      runPlotScript("plot_weld.py", out.staging());
      for (const char* png : {"weld_joints.png", "weld_speeds.png", "weld_torques.png", "weld_tool_path.png"})
        out.add(png);
    }
    out.commit();
  } catch (const UsageError& e) {
    throw UsageError(std::string(e.what()) + "\n" + out.keptMessage());
  }
  return out.written();
}

int runWeld(const WeldArgs& a) {
  const auto [program, label] = weldProgram(a);
  if (!task::isValidKrlName(a.krl_name)) throw UsageError("--krl-name " + task::krlNameProblem(a.krl_name));
  const LoadedChain loaded = weldChain(a, program);
  if (const std::string why = task::krlProblem(loaded.chain.chain); a.krl_name_given && !why.empty())
    throw UsageError("--krl-name: " + why + "; --out writes the joint-space program (weld_program.csv, .json)");
  if (!a.search_placement && (!a.grid_x.empty() || !a.grid_y.empty() || !a.grid_z.empty() || !a.grid_a.empty() ||
                              a.grid_step || a.grid_a_step || a.max_reach_ratio || a.min_wrist_distance))
    throw UsageError("--grid-*, --max-reach-ratio and --min-wrist-distance are for --search-placement");
  task::WeldCell cell = weldCell(a, program, loaded);
  checkHome(a, program, loaded, cell);
  if (const std::string w = dynamics::masslessWarning(loaded.chain); !w.empty())  // torques without the arm's
    std::cerr << "kuka-kdl weld: warning: " << printable(w) << "\n";
  if (a.no_collisions && (!a.acm.empty() || !a.package_paths.empty()))
    throw UsageError("--no-collisions: not with --acm or --package-path (they are for the collision check)");
  if (!a.no_collisions) cell.collision = loadCollisionModel(loaded, a.package_paths, a.acm, cell.acm);
  if (a.search_placement) return searchPlacement(loaded, program, cell, a);
  // The folder is checked (and a fresh one made beside it) before the job runs; it replaces DIR only
  // when every file of this run is written.
  std::unique_ptr<OutputDir> out;
  if (!a.out.empty()) out = std::make_unique<OutputDir>(a.out, "--out", isWeldOutput);
  const task::WeldResult r = task::runWeldJob(loaded.chain, program, cell);
  const task::WeldReportInputs inputs{reportHeader(loaded), label};
  const std::string text = task::weldSummaryText(inputs, program, cell, r);
  const std::string json = task::weldJson(inputs, program, cell, r);
  std::vector<std::string> written;
  if (out && r.solved()) written = writeWeldFiles(*out, a, loaded, inputs, program, cell, r, text, json);
  if (a.json) {
    std::cout << json;
  } else {
    std::cout << text;
    if (!written.empty()) {
      std::cout << "\nwritten:";
      for (const std::string& w : written) std::cout << " " << w;
      std::cout << "\n";
    }
  }
  if (out && !r.solved())
    std::cerr << "kuka-kdl weld: not solved: " << printable(r.result.message) << "\n" << out->keptMessage() << "\n";
  return r.result.ok() ? kOk : kFindings;
}

}  // namespace

Action addWeldCommand(CLI::App& app) {
  auto args = std::make_shared<WeldArgs>();
  CLI::App* sub = app.add_subcommand(
      "weld", "The welding paper's 11-point program (or PROGRAM): frames checked, solved, timed, exported");
  sub->add_option("PROGRAM", args->program, "weld program file ('-' for stdin); default: the built-in paper program");
  sub->add_option("--cell", args->cell,
                  "cell file: robot, base, tip, home, tool, placement, payload, objects and tool shapes in the "
                  "program format (docs/welding.md), instead of the program's own cell lines");
  sub->add_option("--robot", args->robot,
                  "URDF file or built-in model (kr16ks, kr6); default: the cell's robot:, else kr16ks");
  sub->add_option("--base", args->base, "the chain's base link; default: the cell's base:, else base_link or the root");
  sub->add_option("--tip", args->tip,
                  "the chain's tip link, which carries the tool; default: the cell's tip:, else flange, else tool0 "
                  "or the end of the serial chain");
  sub->add_option("--home", args->home,
                  "HOME, the job's start and end, as q1,...,qn (rad, or deg with --deg); default: the cell's "
                  "home:, else KUKA's 0,-90,90,0,0,0 deg on a KUKA arm, else 0 (or mid-range) per axis");
  sub->add_flag("--deg", args->degrees, "--home is in degrees");
  sub->add_option("--placement", args->placement,
                  "workpiece (task) frame in the base as KUKA BASE X,Y,Z,A,B,C (mm, deg); default: the cell's "
                  "placement:, else docs/welding.md");
  sub->add_option("--tool", args->tool,
                  "torch TCP in the tip frame as KUKA TOOL X,Y,Z,A,B,C (mm, deg); default: the cell's tool:, else "
                  "the 22 deg torch");
  sub->add_option("--payload", args->payload, "torch mass at the tip (kg); default: the cell's payload:, else 4")
      ->check(finiteNumber());
  sub->add_option("--status", args->status, "KUKA Status for every point (0..7); default: the one with most margin")
      ->check(CLI::Range(0, 7));
  sub->add_option("--dt", args->dt, "path sample period (s)")->capture_default_str()->check(finiteNumber());
  sub->add_option("--max-samples", args->max_samples,
                  "the most path samples (duration / dt) the job may take; more is refused with the estimate")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t{1}, std::size_t{1} << 40));
  sub->add_option("--ptp-override", args->ptp_override, "PTP speed as a fraction of the axis limits (whole percent)")
      ->capture_default_str()
      ->check(finiteNumber());
  sub->add_option("--out", args->out,
                  "write weld_path.csv, summary.txt/.json, plots, weld_cell.html and the KRL module here");
  sub->add_option("--krl-name", args->krl_name,
                  "KRL module name (NAME.src, NAME.dat); KUKA arms only (other arms get weld_program.csv, .json)")
      ->capture_default_str()
      ->each([args](const std::string&) { args->krl_name_given = true; });
  sub->add_flag("--no-plot", args->no_plot, "with --out: skip the PNG plots (python3-matplotlib)");
  sub->add_flag("--json", args->json, "print the result as JSON");
  sub->add_flag("--no-collisions", args->no_collisions,
                "do not check the path for collisions (the robot's links, the torch's shapes and the program's "
                "objects); not with --acm or --package-path");
  sub->add_option("--acm", args->acm,
                  "SRDF whose <disable_collisions> robot pairs are not checked (default: only "
                  "adjacent links and the program's allow_collision pairs are not)");
  sub->add_option("--package-path", args->package_paths,
                  "a folder package://NAME/ collision meshes are looked for in; repeatable, before $ROS_PACKAGE_PATH");
  sub->add_flag("--search-placement", args->search_placement,
                "search the grid (docs/welding.md) of workpiece placements for the largest margins");
  sub->add_option("--grid-x", args->grid_x, "with --search-placement: X range MIN,MAX (mm); default 700,1700");
  sub->add_option("--grid-y", args->grid_y, "with --search-placement: Y range MIN,MAX (mm); default -2100,-900");
  sub->add_option("--grid-z", args->grid_z, "with --search-placement: Z range MIN,MAX (mm); default -1300,-500");
  sub->add_option("--grid-step", args->grid_step, "with --search-placement: X, Y, Z step (mm); default 50")
      ->check(finiteNumber());
  sub->add_option("--grid-a", args->grid_a, "with --search-placement: A range MIN,MAX (deg); default 0,120");
  sub->add_option("--grid-a-step", args->grid_a_step, "with --search-placement: A step (deg); default 15")
      ->check(finiteNumber());
  sub->add_option("--max-reach-ratio", args->max_reach_ratio,
                  "with --search-placement: reject placements that stretch the arm beyond this (default 0.85)")
      ->check(finiteNumber());
  sub->add_option("--min-wrist-distance", args->min_wrist_distance,
                  "with --search-placement: reject placements with the wrist centre nearer the A1 axis (m; "
                  "default 0.3)")
      ->check(finiteNumber());
  CLI::Option* threads =
      sub->add_option("--threads", args->threads, "with --search-placement: worker threads (0 = all cores)")
          ->capture_default_str()
          ->check(CLI::Range(0u, 256u));
  threads->needs(sub->get_option("--search-placement"));
  return [args] { return runWeld(*args); };
}

}  // namespace kuka_kdl::cli
