// kuka-kdl view: one self-contained HTML page with the arm, its frames, joint sliders, and optionally
// a weld job's or a trajectory study's path and the validator's findings (docs/view.md).
#include "commands.hpp"
#include "safe_io.hpp"
#include "view_page.hpp"

#include <kuka_kdl/collision/collision_model.hpp>
#include <kuka_kdl/core/constants.hpp>
#include <kuka_kdl/validation/validate.hpp>

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <iostream>
#include <memory>

namespace kuka_kdl::cli {

namespace {

struct ViewArgs {
  std::string model;
  std::string base, tip;  // empty: the path's (summary.json) or loadChain's defaults
  std::string joints;
  bool degrees = false;
  std::string weld, trajectory;  // --weld DIR, --trajectory DIR
  bool validate = false;
  int states = 1000;
  std::string out;
  PageOptions page;
  std::size_t max_page_mib = PageOptions().max_page_bytes / kMiB;
};

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

std::vector<double> initialJoints(const ViewArgs& a, const KinematicChain& kc) {
  if (a.joints.empty()) return {};
  const KDL::JntArray q = parseJointValues(a.joints, "--joints", kc.dof(), a.degrees);
  warnJointUnits("kuka-kdl view", "--joints", model::UnitCheck(kc), q, a.degrees);
  return std::vector<double>(q.data.data(), q.data.data() + q.rows());
}

// The chain ends a path was computed on (summary.json's base and tip), unless given.
void pathChainEnds(const std::string& summary, ViewArgs& a) {
  const nlohmann::json j = nlohmann::json::parse(summary, nullptr, false);
  if (!j.is_object()) return;  // weldPathFromFiles says what is wrong
  if (a.base.empty() && j.contains("base") && j["base"].is_string()) a.base = j["base"].get<std::string>();
  if (a.tip.empty() && j.contains("tip") && j["tip"].is_string()) a.tip = j["tip"].get<std::string>();
}

std::optional<view::PathView> readPath(ViewArgs& a) {
  if (a.weld.empty() && a.trajectory.empty()) return std::nullopt;
  const bool weld = !a.weld.empty();
  const std::string& dir = weld ? a.weld : a.trajectory;
  const std::string summary = readInput(dir + "/summary.json", kUrdfCap, weld ? "--weld" : "--trajectory");
  const std::string csv =
      readInput(dir + (weld ? "/weld_path.csv" : "/trajectory.csv"), kUrdfCap, weld ? "--weld" : "--trajectory");
  pathChainEnds(summary, a);
  try {
    return weld ? view::weldPathFromFiles(summary, csv, dir) : view::trajectoryPathFromFiles(summary, csv, dir);
  } catch (const view::ViewInputError& e) {
    throw UsageError(e.what());
  }
}

// The collision check of the --joints state (the page shows it while the sliders are there); a model whose
// collision geometry cannot be read gives a note on stderr and no check.
std::optional<view::StateCollisionsView> jointsCollisions(const ViewArgs& a, const LoadedChain& loaded,
                                                          const std::vector<double>& q,
                                                          const std::optional<view::PathView>& path) {
  if (q.empty()) return std::nullopt;
  try {
    collision::MeshOptions meshes;
    meshes.urdf_path = loaded.path;
    meshes.package_paths = a.page.package_paths;
    const collision::CollisionModel model = collision::CollisionModel::fromModel(*loaded.model, meshes);
    return view::stateCollisions(model, loaded.chain, q, path ? &*path : nullptr);
  } catch (const std::exception& e) {  // CollisionError (a mesh), invalid_argument (a shape, a name)
    std::cerr << "kuka-kdl view: collisions at --joints not checked: " << printable(e.what()) << "\n";
    return std::nullopt;
  }
}

int runView(ViewArgs a) {
  if (!endsWith(asciiLower(a.out), ".html") && !endsWith(asciiLower(a.out), ".htm"))
    throw UsageError("--out '" + a.out + "': give a file name ending in .html");
  if (a.validate && a.model == "-") throw UsageError("--validate reads the model twice: give MODEL as a file, not '-'");
  a.page.max_page_bytes = a.max_page_mib * kMiB;
  const ThreeJs three = readThreeJs();  // before any work: a missing libjs-three is said first
  const std::optional<view::PathView> path = readPath(a);
  const LoadedChain loaded = loadChain(a.model, a.base, a.tip);
  if (path && !path->samples.empty() && path->samples.front().q.size() != loaded.chain.dof())
    throw UsageError("the path has " + std::to_string(path->samples.front().q.size()) + " joints, the chain '" +
                     loaded.chain.base + "' -> '" + loaded.chain.tip + "' " + std::to_string(loaded.chain.dof()));
  std::optional<validation::Report> report;
  if (a.validate) {
    validation::Options options;
    options.base = loaded.chain.base;
    options.tip = loaded.chain.tip;
    options.states = a.states;
    report = validation::validateString(readInput(loaded.path, kUrdfCap, "MODEL"), loaded.path, options);
  }
  const std::vector<double> q = initialJoints(a, loaded.chain);
  const std::string page =
      viewPage(loaded, q, path, report ? &*report : nullptr, three, a.page, jointsCollisions(a, loaded, q, path));
  writeFileAtomically(a.out, page);
  std::cout << "written: " << a.out << " (" << page.size() / 1024 << " KiB)";
  if (report)
    std::cout << "; validator: " << (report->valid() ? "valid" : "INVALID") << " ("
              << report->count(validation::Severity::error) << " errors, "
              << report->count(validation::Severity::warning) << " warnings)";
  std::cout << "\n";
  return report && !report->valid() ? kFindings : kOk;
}

}  // namespace

Action addViewCommand(CLI::App& app) {
  auto args = std::make_shared<ViewArgs>();
  CLI::App* sub = app.add_subcommand(
      "view", "One self-contained HTML page: the arm in 3-D with joint sliders, a weld path, the validator's findings");
  sub->add_option("MODEL", args->model, "URDF file, '-' for stdin, or a built-in model (kr16ks, kr6)")->required();
  sub->add_option("--base", args->base, "base link of the chain (default: the path's, else base_link or the root)");
  sub->add_option("--tip", args->tip, "tip link of the chain (default: the path's, else tool0 or the serial end)");
  sub->add_option("--joints,-q", args->joints, "initial joint values q1,...,qn (rad, or deg with --deg)");
  sub->add_flag("--deg", args->degrees, "joint values are in degrees");
  CLI::Option* weld = sub->add_option("--weld", args->weld, "a folder written by kuka-kdl weld --out");
  CLI::Option* trajectory =
      sub->add_option("--trajectory", args->trajectory, "a folder written by kuka-kdl trajectory --out");
  weld->excludes(trajectory);
  sub->add_flag("--validate", args->validate, "run the validator and show its findings (exit 1 if it finds errors)");
  sub->add_option("--states", args->states, "with --validate: the validator's random states")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000000));
  sub->add_option("--package-path", args->page.package_paths,
                  "a folder meshes may be read from, and where package://PKG/ names are looked for (as DIR/PKG, "
                  "or DIR itself when named PKG), before $ROS_PACKAGE_PATH; repeatable")
      ->allow_extra_args(false);
  sub->add_flag("--allow-outside-mesh", args->page.allow_outside_mesh,
                "embed mesh files outside the model's folder and the package folders too (each named in the page)");
  sub->add_option("--max-page-size", args->max_page_mib, "the cap on the page's size (MiB)")
      ->capture_default_str()
      ->check(CLI::Range(1, 65536));
  sub->add_option("--out", args->out, "the HTML file to write")->required();
  return [args] { return runView(*args); };
}

}  // namespace kuka_kdl::cli
