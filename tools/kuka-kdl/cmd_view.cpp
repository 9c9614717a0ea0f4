// kuka-kdl view: one self-contained HTML page with the arm, its frames, joint sliders, and optionally
// a weld job's or a trajectory study's path and the validator's findings (docs/view.md).
#include "commands.hpp"
#include "data_dirs.hpp"
#include "view_page.hpp"

#include <kuka_kdl/core/constants.hpp>
#include <kuka_kdl/validation/validate.hpp>

#include <algorithm>
#include <cctype>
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
};

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

std::string directoryOf(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  return slash == std::string::npos ? "." : path.substr(0, slash);
}

// Where a URDF mesh name may be on disk: file:// as is, package://PKG/REST as REST beside the URDF or in
// a parent folder (a ROS package's urdf/ folder next to its meshes/), a relative name beside the URDF.
std::vector<std::string> meshCandidates(const std::string& name, const std::string& urdf_path) {
  const std::string dir = urdf_path == "-" ? "." : directoryOf(urdf_path);
  if (name.rfind("file://", 0) == 0) return {name.substr(7)};
  if (name.rfind("package://", 0) == 0) {
    const std::size_t slash = name.find('/', 10);
    const std::string rest = slash == std::string::npos ? "" : name.substr(slash + 1);
    return {dir + "/" + rest, dir + "/../" + rest, dir + "/../../" + rest};
  }
  if (!name.empty() && name[0] == '/') return {name};
  return {dir + "/" + name};
}

view::MeshFile readMesh(const std::string& name, const std::string& urdf_path) {
  view::MeshFile m;
  const std::string ext = lower(name.substr(std::min(name.size(), name.rfind('.') + 1)));
  m.format = ext;
  if (m.format != "stl" && m.format != "dae") {
    m.note = "." + ext + " meshes are not drawn (only STL and DAE)";
    return m;
  }
  for (const std::string& path : meshCandidates(name, urdf_path)) {
    if (!core::nonRegularReason(path).empty()) continue;
    try {
      m.bytes = readInput(path, 64 * kMiB, "mesh");
      return m;
    } catch (const UsageError&) {
      continue;  // not found there (or unreadable): the next candidate
    }
  }
  m.note = "not found beside the URDF";
  return m;
}

// $KUKA_KDL_THREE_DIR, else the copy installed with the tool (three/ in its data), else Debian's libjs-three.
std::string threeDir() {
  const char* env = std::getenv("KUKA_KDL_THREE_DIR");
  if (env != nullptr && *env != '\0') return env;
  if (const std::optional<std::string> bundled = findDataFile("three/three.min.js"))
    return bundled->substr(0, bundled->size() - std::string("/three.min.js").size());
  return "/usr/share/javascript/three";
}

std::string readThreeFile(const std::string& path) {
  try {
    return readInput(path, 64 * kMiB, "three.js");
  } catch (const UsageError& e) {
    throw UsageError(std::string(e.what()) +
                     " (install Debian's libjs-three, or set KUKA_KDL_THREE_DIR to a folder with three.min.js and "
                     "examples/js/controls/OrbitControls.js)");
  }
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

int runView(ViewArgs a) {
  if (!endsWith(lower(a.out), ".html") && !endsWith(lower(a.out), ".htm"))
    throw UsageError("--out '" + a.out + "': give a file name ending in .html");
  if (a.validate && a.model == "-") throw UsageError("--validate reads the model twice: give MODEL as a file, not '-'");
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
  const std::string page = viewPage(loaded, initialJoints(a, loaded.chain), path, report ? &*report : nullptr, three);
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

ThreeJs readThreeJs() {
  const std::string dir = threeDir();
  return {readThreeFile(dir + "/three.min.js"), readThreeFile(dir + "/examples/js/controls/OrbitControls.js")};
}

// three.js' ColladaLoader when the page has a DAE mesh to draw; without it those meshes are noted.
void addColladaLoader(view::PageInputs& in) {
  bool dae = false;
  for (const auto& [name, file] : in.meshes) dae = dae || (file.format == "dae" && !file.bytes.empty());
  if (!dae) return;
  const std::string path = threeDir() + "/examples/js/loaders/ColladaLoader.js";
  try {
    in.collada_loader_js = readInput(path, 64 * kMiB, "three.js");
  } catch (const UsageError&) {
    for (auto& [name, file] : in.meshes)
      if (file.format == "dae") {
        file.bytes.clear();
        file.note = "not drawn: " + path + " (libjs-three) not found";
      }
  }
}

std::string viewPage(const LoadedChain& loaded, const std::vector<double>& joints,
                     const std::optional<view::PathView>& path, const validation::Report* report,
                     const ThreeJs& three) {
  view::PageInputs in;
  in.model = loaded.model.get();
  in.chain = &loaded.chain;
  in.joints = joints;
  in.path = path;
  in.report = report;
  for (const std::string& name : view::meshFilenames(*loaded.model)) in.meshes[name] = readMesh(name, loaded.path);
  addColladaLoader(in);
  in.three_js = three.three;
  in.orbit_controls_js = three.orbit_controls;
  return view::buildPage(in);
}

void writePathPage(OutputDir& out, const std::string& file, const std::string& who, const LoadedChain& loaded,
                   const std::function<view::PathView()>& path) {
  std::optional<ThreeJs> three;
  try {
    three = readThreeJs();
  } catch (const UsageError& e) {
    std::cerr << who << ": " << file << " not written: " << printable(e.what()) << "\n";
    return;
  }
  try {
    out.write(file, viewPage(loaded, {}, path(), nullptr, *three));
  } catch (const view::ViewInputError& e) {
    throw UsageError(file + ": " + e.what());
  }
}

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
  sub->add_option("--out", args->out, "the HTML file to write")->required();
  return [args] { return runView(*args); };
}

}  // namespace kuka_kdl::cli
