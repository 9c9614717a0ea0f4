// kuka-kdl reach: the reachability map of an arm (task::computeReachMap) written as CSV, a summary
// (text and JSON) and PNG slices XZ and XY through tools/scripts/plot_reach.py (python3-matplotlib).
#include "cli_common.hpp"
#include "commands.hpp"

#include <kuka_kdl/collision/collision_model.hpp>
#include <kuka_kdl/conventions/kuka_pose.hpp>
#include <kuka_kdl/task/reach_map.hpp>
#include <kuka_kdl/task/weld_stages.hpp>
#include <kuka_kdl/task/weld_program.hpp>

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>

namespace kuka_kdl::cli {

namespace {

struct ReachArgs {
  std::string model;
  std::string base, tip;
  double resolution = 0.1;
  unsigned directions = 32;
  unsigned turns = 4;
  std::string orientation;  // A,B,C (deg): one fixed orientation
  std::string region;       // xmin,ymin,zmin,xmax,ymax,zmax (m)
  std::optional<double> slice_z;
  bool wrist_centre = false;
  unsigned threads = 0;
  std::size_t max_targets = task::ReachOptions().max_targets;
  std::string out;
  bool no_plot = false;
  bool json = false;
  bool progress = false;
  bool collisions = false;
  double floor = 0;
  bool no_floor = false;
  std::string acm;
  std::string cell;  // --cell FILE.weld: its object:, tool_shape:, allow_collision: lines
  std::vector<std::string> package_paths;
};

bool isReachOutput(const std::string& name) {
  for (const char* n : {"reach.csv", "summary.txt", "summary.json", "reach_xz.png", "reach_xy.png"})
    if (name == n) return true;
  return false;
}

// A progress bar on stderr, redrawn when the percentage changes: on a terminal, or when asked.
class ProgressBar {
 public:
  explicit ProgressBar(bool forced) : on_(forced || ::isatty(STDERR_FILENO) == 1) {}
  void operator()(std::size_t done, std::size_t total) {
    if (!on_ || total == 0) return;
    const int pct = static_cast<int>(100.0 * static_cast<double>(done) / static_cast<double>(total));
    if (pct == last_) return;
    last_ = pct;
    const int filled = pct * 30 / 100;
    std::cerr << "\rkuka-kdl reach: [" << std::string(filled, '#') << std::string(30 - filled, '.') << "] " << pct
              << " % (" << done << " of " << total << " targets)" << (done == total ? "\n" : "") << std::flush;
  }

 private:
  bool on_;
  int last_ = -1;
};

task::ReachOptions reachOptions(const ReachArgs& a) {
  task::ReachOptions o;
  if (!(a.resolution > 0)) throw UsageError("--resolution must be > 0 m");
  o.resolution = a.resolution;
  o.directions = a.directions;
  o.turns = a.turns;
  o.threads = a.threads;
  o.max_targets = a.max_targets;
  o.point = a.wrist_centre ? task::ReachPoint::wrist_centre : task::ReachPoint::tip;
  if (!a.orientation.empty()) {
    const auto v = parseNumberList(a.orientation, "--orientation");
    if (v.size() != 3)
      throw UsageError("--orientation: expected A,B,C (deg), found " + std::to_string(v.size()) + " numbers");
    o.orientation = conventions::fromKukaXyzAbc({0, 0, 0, v[0], v[1], v[2]}).M;
  }
  if (!a.region.empty()) {
    const auto v = parseNumberList(a.region, "--region");
    if (v.size() != 6)
      throw UsageError("--region: expected xmin,ymin,zmin,xmax,ymax,zmax (m), found " + std::to_string(v.size()) +
                       " numbers");
    o.region = task::ReachBox{KDL::Vector(v[0], v[1], v[2]), KDL::Vector(v[3], v[4], v[5])};
  }
  return o;
}

// The library's option check, its message naming the option that set the field.
[[noreturn]] void throwOptionError(const core::Result& r) {
  static const std::pair<const char*, const char*> options[] = {
      {"resolution", "--resolution"},   {"directions", "--orientations"}, {"turns", "--turns"},
      {"orientation", "--orientation"}, {"region", "--region"},           {"grid", "--resolution"},
      {"max_targets", "--max-targets"}};
  for (const auto& [field, option] : options)
    if (r.where == field) throw UsageError(std::string(option) + ": " + r.message);
  throw UsageError(r.message);
}

void writeReachFiles(OutputDir& out, const ReachArgs& a, const task::ReachMap& map, const std::string& text,
                     const std::string& json) {
  try {  // every file into the temporary folder, then swapped in for DIR
    out.write("reach.csv", task::reachCsv(map));
    out.write("summary.txt", text);
    out.write("summary.json", json);
    if (!a.no_plot) {
      runPlotScript("plot_reach.py", out.staging());
      for (const char* png : {"reach_xz.png", "reach_xy.png"}) out.add(png);
    }
    out.commit();
  } catch (const UsageError& e) {
    throw UsageError(std::string(e.what()) + "\n" + out.keptMessage());
  }
}

// --cell FILE: the cell or program file's objects (in the chain's base frame: frame=robot only, the map has no
// workpiece placement), its tool shapes on the chain's tip and its allow_collision pairs (task::weldCollisionModel).
std::shared_ptr<collision::CollisionModel> withCell(const std::string& file, const LoadedChain& loaded,
                                                    const std::shared_ptr<collision::CollisionModel>& robot,
                                                    collision::AllowedCollisionMatrix& acm) {
  task::WeldProgram program;
  try {
    program = task::loadCellLines(file);  // a cell file or a program file
  } catch (const task::ProgramError& e) {
    throw UsageError(std::string("--cell: ") + e.what());
  }
  for (const task::CellShape& shape : program.objects)
    if (shape.frame != task::CellShape::Frame::robot)
      throw UsageError("--cell: " + file + ":" + std::to_string(shape.line) + ": object '" + shape.name +
                       "' is in frame=workpiece: the reach map has no workpiece placement (use frame=robot)");
  task::WeldCell cell;
  cell.collision = robot;
  cell.acm = acm;
  auto model = std::make_shared<collision::CollisionModel>();
  const core::Result r = task::weldCollisionModel(program, cell, loaded.chain.tip, *model, acm);
  if (!r) throw UsageError("--cell: " + r.where + ": " + r.message);
  return model;
}

// --collisions: the robot's collision model with a floor (a half-space at --floor, touched by the links that
// no joint moves, which are allowed to) and the matrix (adjacent links, --acm's pairs).
void addCollisions(const ReachArgs& a, const LoadedChain& loaded, task::ReachOptions& o) {
  std::shared_ptr<collision::CollisionModel> model = loadCollisionModel(loaded, a.package_paths, a.acm, o.acm);
  if (!a.no_floor) {
    // z = --floor in the chain's base frame (at the zero state, if a joint moves the base)
    const KDL::JntArray zero(static_cast<unsigned>(model->jointNames().size()));
    model->addObject("floor", collision::Geometry::halfSpace(),
                     model->linkPose(zero, loaded.chain.base) * KDL::Frame(KDL::Vector(0, 0, a.floor)));
    for (const std::string& g : model->groups())
      if (g != "floor" && model->isFixed(g)) o.acm.disable(g, "floor", collision::AcmReason::user);
  }
  for (const collision::DisabledPair& p : collision::adjacentPairs(*model).pairs())
    o.acm.disable(p.link1, p.link2, p.reason);
  if (!a.cell.empty()) model = withCell(a.cell, loaded, model, o.acm);
  o.collision = std::move(model);
}

int runReach(const ReachArgs& a) {
  const LoadedChain loaded = loadChain(a.model, a.base, a.tip);
  task::ReachOptions o = reachOptions(a);
  if (a.no_floor && !a.collisions) throw UsageError("--no-floor: only with --collisions");
  if (a.collisions) addCollisions(a, loaded, o);
  const std::string dir = a.out.empty() ? "reach_" + safeFileName(loaded.model->name()) : a.out;
  OutputDir out(dir, a.out.empty() ? "output folder" : "--out", isReachOutput);
  ProgressBar bar(a.progress);
  o.progress = [&bar](std::size_t done, std::size_t total) { bar(done, total); };
  const auto start = std::chrono::steady_clock::now();
  const task::ReachMap map = task::computeReachMap(loaded.chain, o);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!map.result) {
    if (map.result.where == "chain") throw UsageError(loaded.path + ": " + map.result.message);
    throwOptionError(map.result);
  }
  std::cerr << "kuka-kdl reach: " << map.summary.targets << " targets solved in " << fixed(seconds, 1) << " s ("
            << map.summary.threads << (map.summary.threads == 1 ? " thread, " : " threads, ")
            << ik::simdLevelName(map.summary.simd) << ")\n";
  const task::ReportHeader header{loaded.path, loaded.model->name(), loaded.chain.base, loaded.chain.tip};
  const double slice_z = a.slice_z ? *a.slice_z : map.geometry.wrist_at_zero.z();
  const std::string text = task::reachSummaryText(header, map);
  const std::string json = task::reachJson(header, map, slice_z);
  writeReachFiles(out, a, map, text, json);
  if (a.json)
    std::cout << json;
  else
    std::cout << text << "  written to " << dir << "/\n";
  if (map.summary.reachable == 0) {
    std::cerr << "kuka-kdl reach: no voxel is reachable\n";
    return kFindings;
  }
  return kOk;
}

}  // namespace

Action addReachCommand(CLI::App& app) {
  auto args = std::make_shared<ReachArgs>();
  CLI::App* sub = app.add_subcommand(
      "reach", "Reachability map: per voxel the fraction of tool orientations reached and the best manipulability");
  sub->add_option("MODEL", args->model, "URDF file, '-' for stdin, or a built-in model (kr16ks, kr6)")->required();
  sub->add_option("--base", args->base, "base link of the chain (default base_link or the root)");
  sub->add_option("--tip", args->tip, "tip link whose origin and orientation are sampled (default tool0 or the end)");
  sub->add_option("--resolution", args->resolution, "voxel edge (m)")->capture_default_str()->check(finiteNumber());
  sub->add_option("--orientations", args->directions, "tool z-axis directions on a Fibonacci sphere")
      ->capture_default_str()
      ->check(CLI::Range(1u, 100000u));
  sub->add_option("--turns", args->turns, "turns about each direction (360 deg / N steps)")
      ->capture_default_str()
      ->check(CLI::Range(1u, 3600u));
  sub->add_option("--orientation", args->orientation,
                  "one fixed tip orientation A,B,C (deg, KUKA: Rz(A)·Ry(B)·Rx(C)) instead of the sampling")
      ->excludes("--orientations")
      ->excludes("--turns");
  sub->add_option("--region", args->region, "only the box xmin,ymin,zmin,xmax,ymax,zmax (m, chain base frame)");
  sub->add_flag("--wrist-centre", args->wrist_centre, "voxel centres are wrist centres (KUKA's envelope drawings)");
  sub->add_option("--slice-z", args->slice_z, "height of the XY slice (m); default: the wrist centre at all axes 0")
      ->check(finiteNumber());
  CLI::Option* collisions = sub->add_flag(
      "--collisions", args->collisions,
      "count a solution only if its state is collision-free: self-collision (not adjacent links) and a floor");
  sub->add_option("--floor", args->floor,
                  "with --collisions: the floor's height in the chain's base frame (m); the links no joint moves may "
                  "touch it")
      ->capture_default_str()
      ->check(finiteNumber())
      ->needs(collisions);
  sub->add_flag("--no-floor", args->no_floor, "with --collisions: self-collision only (no floor)");
  sub->add_option("--acm", args->acm, "with --collisions: an SRDF whose <disable_collisions> pairs are not checked")
      ->needs(collisions);
  sub->add_option(
         "--cell", args->cell,
         "with --collisions: a weld cell or program file whose object: (frame=robot), tool_shape: (on the chain's "
         "tip) and allow_collision: lines are checked too")
      ->needs(collisions);
  sub->add_option("--package-path", args->package_paths,
                  "with --collisions: a folder package://NAME/ collision meshes are looked for in; repeatable")
      ->needs(collisions);
  sub->add_option("--threads", args->threads, "worker threads (0 = all cores)")
      ->capture_default_str()
      ->check(CLI::Range(0u, 1024u));
  sub->add_option("--max-targets", args->max_targets,
                  "the most IK targets (voxels x orientations) to solve; a larger map is refused before any work")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  sub->add_option("--out", args->out, "output folder (default reach_<robot>)");
  sub->add_flag("--no-plot", args->no_plot, "skip the PNG slices (python3-matplotlib)");
  sub->add_flag("--json", args->json, "print the summary as JSON");
  sub->add_flag("--progress", args->progress, "show the progress bar also when stderr is not a terminal");
  return [args] { return runReach(*args); };
}

}  // namespace kuka_kdl::cli
