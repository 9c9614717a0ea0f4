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
#include <filesystem>
#include <map>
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

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

namespace fs = std::filesystem;

constexpr std::size_t kMeshCap = 64 * kMiB;  // one mesh file

std::string mib(std::uintmax_t bytes) {
  return std::to_string((bytes + kMiB - 1) / kMiB) + " MiB";
}

// The folders a mesh may be read from (canonical): the URDF's (the current folder for stdin), the
// --package-path roots, and per package name the folders package://PKG/ resolves to.
struct MeshRoots {
  fs::path model_dir;
  std::vector<fs::path> package_paths;
};

std::optional<fs::path> canonicalDirectory(const fs::path& p) {
  std::error_code ec;
  const fs::path c = fs::canonical(p, ec);
  if (ec || !fs::is_directory(c, ec)) return std::nullopt;
  return c;
}

MeshRoots meshRoots(const std::string& urdf_path, const std::vector<std::string>& package_paths) {
  MeshRoots r;
  const std::size_t slash = urdf_path.rfind('/');
  const std::string dir = urdf_path == "-" || slash == std::string::npos ? "." : urdf_path.substr(0, slash + 1);
  r.model_dir = canonicalDirectory(dir).value_or(fs::path(dir));
  for (const std::string& p : package_paths) {
    const std::optional<fs::path> c = canonicalDirectory(p);
    if (!c) throw UsageError("--package-path '" + p + "': not a folder");
    r.package_paths.push_back(*c);
  }
  return r;
}

// package://PKG/: the URDF's folder or one of the two above it when named PKG (a ROS package's urdf/ or
// urdf/robots/ folder), and per --package-path ROOT, ROOT/PKG, or ROOT itself when named PKG.
std::vector<fs::path> packageFolders(const std::string& pkg, const MeshRoots& r) {
  std::vector<fs::path> out;
  fs::path p = r.model_dir;
  for (int up = 0; up < 3 && !pkg.empty(); ++up, p = p.parent_path()) {
    if (p.filename() == pkg) {
      out.push_back(p);
      break;
    }
    if (p == p.parent_path()) break;
  }
  for (const fs::path& root : r.package_paths) {
    if (const std::optional<fs::path> d = canonicalDirectory(root / pkg); d && !pkg.empty())
      out.push_back(*d);
    else if (root.filename() == pkg)
      out.push_back(root);
  }
  return out;
}

bool inside(const fs::path& file, const fs::path& root) {
  const std::string f = file.string(), d = root.string();
  return f.size() > d.size() && f.compare(0, d.size(), d) == 0 && (d.back() == '/' || f[d.size()] == '/');
}

// A mesh name's candidate paths on disk and the roots it may be in.
struct MeshPlace {
  std::vector<fs::path> candidates, roots;
  std::string not_found;  // the note when no candidate exists
};

MeshPlace meshPlace(const std::string& name, const MeshRoots& r) {
  MeshPlace m;
  m.roots = r.package_paths;
  m.roots.push_back(r.model_dir);
  if (name.rfind("package://", 0) == 0) {
    const std::size_t slash = name.find('/', 10);
    const std::string pkg = name.substr(10, slash == std::string::npos ? std::string::npos : slash - 10);
    const std::string rest = slash == std::string::npos ? "" : name.substr(slash + 1);
    for (const fs::path& folder : packageFolders(pkg, r)) {
      m.candidates.push_back(folder / rest);
      m.roots.push_back(folder);
    }
    m.not_found = m.candidates.empty() ? "is not drawn: no folder for package '" + pkg +
                                             "' (the URDF's folder or one or two above it named so, or --package-path)"
                                       : "is not found in package '" + pkg + "'";
    return m;
  }
  m.candidates.push_back(name.rfind("file://", 0) == 0 ? fs::path(name.substr(7)) : r.model_dir / name);
  m.not_found = "is not found beside the URDF";
  return m;
}

// One mesh file read for the page, once per real path (later spellings refer to the first).
struct MeshReader {
  const MeshRoots& roots;
  const PageOptions& options;
  std::map<std::string, std::string> first_name;  // real path -> the first mesh name that read it
  std::uintmax_t embedded = 0;                    // bytes embedded so far

  view::MeshFile read(const std::string& name);
  view::MeshFile readReal(const std::string& name, const fs::path& real, bool outside);
};

view::MeshFile MeshReader::read(const std::string& name) {
  view::MeshFile m;
  const std::string file = name.substr(name.rfind('/') == std::string::npos ? 0 : name.rfind('/') + 1);
  const std::size_t dot = file.rfind('.');
  m.format = dot == std::string::npos || dot == 0 ? "" : lower(file.substr(dot + 1));
  if (m.format.empty()) {
    m.note = "has no file extension: only STL and DAE are drawn";
    return m;
  }
  if (m.format != "stl" && m.format != "dae") {
    m.note = view::meshProblem(m.format, "");
    return m;
  }
  const MeshPlace place = meshPlace(name, roots);
  for (const fs::path& candidate : place.candidates) {
    std::error_code ec;
    const fs::path real = fs::canonical(candidate, ec);
    if (ec) continue;
    const bool out =
        std::none_of(place.roots.begin(), place.roots.end(), [&](const fs::path& root) { return inside(real, root); });
    if (out && !options.allow_outside_mesh) {
      m.note = "is outside the model's folder and the package folders: not embedded (--allow-outside-mesh embeds it)";
      return m;
    }
    const auto seen = first_name.find(real.string());
    if (seen != first_name.end()) {
      m.same_as = seen->second;
      return m;
    }
    first_name.emplace(real.string(), name);
    return readReal(name, real, out);
  }
  m.note = place.not_found;
  return m;
}

view::MeshFile MeshReader::readReal(const std::string& name, const fs::path& real, bool outside) {
  view::MeshFile m;
  m.format = lower(name.substr(name.rfind('.') + 1));
  const std::string reason = nonRegularReason(real.string());
  std::error_code ec;
  const std::uintmax_t size = reason.empty() ? fs::file_size(real, ec) : 0;
  if (!reason.empty() || ec) {
    m.note = reason.empty() ? "cannot be read (" + ec.message() + ")" : reason;
    return m;
  }
  if (size > kMeshCap) {
    m.note = "is " + mib(size) + ", over the " + mib(kMeshCap) + " mesh cap";
    return m;
  }
  try {
    m.bytes = readInput(real.string(), kMeshCap, "mesh");
  } catch (const UsageError& e) {
    m.note = "cannot be read (" + std::string(e.what()) + ")";
    return m;
  }
  m.note = view::meshProblem(m.format, m.bytes);
  if (!m.note.empty()) {
    m.bytes.clear();
    return m;
  }
  embedded += size;
  if ((embedded + 2) / 3 * 4 > options.max_page_bytes) throw PageTooLarge((embedded + 2) / 3 * 4, options);
  if (outside) m.outside = real.string();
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
  const std::string page =
      viewPage(loaded, initialJoints(a, loaded.chain), path, report ? &*report : nullptr, three, a.page);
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

PageTooLarge::PageTooLarge(std::uintmax_t bytes, const PageOptions& options)
    : UsageError("the page would be " + mib(bytes) + ", over the " + mib(options.max_page_bytes) + " cap on a page" +
                 (options.cap_option.empty() ? "" : " (" + options.cap_option + " MIB raises it)") +
                 "; nothing written") {}

std::string viewPage(const LoadedChain& loaded, const std::vector<double>& joints,
                     const std::optional<view::PathView>& path, const validation::Report* report,
                     const ThreeJs& three, const PageOptions& options) {
  view::PageInputs in;
  in.model = loaded.model.get();
  in.chain = &loaded.chain;
  in.joints = joints;
  in.path = path;
  in.report = report;
  const MeshRoots roots = meshRoots(loaded.path, options.package_paths);
  MeshReader reader{roots, options, {}, 0};
  for (const std::string& name : view::meshFilenames(*loaded.model)) in.meshes[name] = reader.read(name);
  addColladaLoader(in);
  in.three_js = three.three;
  in.orbit_controls_js = three.orbit_controls;
  std::string page;
  try {
    page = view::buildPage(in);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  if (page.size() > options.max_page_bytes) throw PageTooLarge(page.size(), options);
  return page;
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
  PageOptions options;
  options.cap_option.clear();  // weld and trajectory have no option for it: the page is left out
  try {
    out.write(file, viewPage(loaded, {}, path(), nullptr, *three, options));
  } catch (const view::ViewInputError& e) {
    throw UsageError(file + ": " + e.what());
  } catch (const PageTooLarge& e) {
    std::cerr << who << ": " << file << " not written: " << printable(e.what()) << "\n";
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
  sub->add_option("--package-path", args->page.package_paths,
                  "a folder meshes may be read from, and where package://PKG/ names are looked for (as DIR/PKG, "
                  "or DIR itself when named PKG); repeatable")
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
