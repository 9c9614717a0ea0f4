// The page of kuka-kdl view, weld --out (weld_cell.html) and trajectory --out (trajectory.html): the
// meshes read under the rules of docs/view.md ("Meshes"), three.js, and the page's size cap.
#include "view_page.hpp"

#include "data_dirs.hpp"

#include <kuka_kdl/core/constants.hpp>
#include <kuka_kdl/model/mesh_path.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>

namespace kuka_kdl::cli {

namespace {
namespace fs = std::filesystem;

constexpr std::size_t kMeshCap = 64 * kMiB;  // one mesh file

std::string mib(std::uintmax_t bytes) {
  return std::to_string((bytes + kMiB - 1) / kMiB) + " MiB";
}

// One mesh file read for the page, once per real path (later spellings refer to the first).
struct MeshReader {
  const model::MeshSearch& roots;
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
  m.format = dot == std::string::npos || dot == 0 ? "" : asciiLower(file.substr(dot + 1));
  if (m.format.empty()) {
    m.note = "has no file extension: only STL and DAE are drawn";
    return m;
  }
  if (m.format != "stl" && m.format != "dae") {
    m.note = view::meshProblem(m.format, "");
    return m;
  }
  const model::MeshPlace place = model::meshPlace(name, roots);
  for (const fs::path& candidate : place.candidates) {
    std::error_code ec;
    const fs::path real = fs::canonical(candidate, ec);
    if (ec) continue;
    const bool out = std::none_of(place.roots.begin(), place.roots.end(),
                                  [&](const fs::path& root) { return model::insideFolder(real, root); });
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
  m.format = asciiLower(name.substr(name.rfind('.') + 1));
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

// The package roots: the --package-path folders, then those of $ROS_PACKAGE_PATH (entries that are not
// folders left out, as ROS does), in that order.
std::vector<std::string> packageRoots(const PageOptions& options) {
  std::vector<std::string> roots = options.package_paths;
  for (const std::string& p : model::rosPackagePath()) roots.push_back(p);
  return roots;
}

}  // namespace

ThreeJs readThreeJs() {
  const std::string dir = threeDir();
  return {readThreeFile(dir + "/three.min.js"), readThreeFile(dir + "/examples/js/controls/OrbitControls.js")};
}

PageTooLarge::PageTooLarge(std::uintmax_t bytes, const PageOptions& options)
    : UsageError("the page would be " + mib(bytes) + ", over the " + mib(options.max_page_bytes) + " cap on a page" +
                 (options.cap_option.empty() ? "" : " (" + options.cap_option + " MIB raises it)") +
                 "; nothing written") {}

std::string viewPage(const LoadedChain& loaded, const std::vector<double>& joints,
                     const std::optional<view::PathView>& path, const validation::Report* report, const ThreeJs& three,
                     const PageOptions& options, const std::optional<view::StateCollisionsView>& state_collisions) {
  view::PageInputs in;
  in.state_collisions = state_collisions;
  in.model = loaded.model.get();
  in.chain = &loaded.chain;
  in.joints = joints;
  in.path = path;
  in.report = report;
  if (loaded.path != "-") {  // the model's own ASSUMED notes (stdin cannot be read twice)
    try {
      in.assumed = model::assumedValues(readInput(loaded.path, kUrdfCap, "MODEL"));
    } catch (const UsageError&) {
      // the model was read a moment ago: a file gone since leaves the page without the notes
    }
  }
  model::MeshSearch roots;
  try {
    roots = model::meshSearch(loaded.path, packageRoots(options));
  } catch (const std::invalid_argument& e) {
    throw UsageError("--package-path " + std::string(e.what()));
  }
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
                   const view::PathView& path) {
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
    out.write(file, viewPage(loaded, {}, path, nullptr, *three, options));
  } catch (const PageTooLarge& e) {
    std::cerr << who << ": " << file << " not written: " << printable(e.what()) << "\n";
  }
}

}  // namespace kuka_kdl::cli
