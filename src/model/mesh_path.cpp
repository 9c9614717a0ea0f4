// Mesh names -> files (model/mesh_path.hpp): the rules of docs/view.md ("Meshes").
#include <kuka_kdl/model/mesh_path.hpp>

#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <system_error>

namespace kuka_kdl::model {

namespace fs = std::filesystem;

namespace {

std::optional<fs::path> canonicalDirectory(const fs::path& p) {
  std::error_code ec;
  const fs::path c = fs::canonical(p, ec);
  if (ec || !fs::is_directory(c, ec)) return std::nullopt;
  return c;
}

// The folders package://PKG/ may mean (meshPlace).
std::vector<fs::path> packageFolders(const std::string& pkg, const MeshSearch& s) {
  std::vector<fs::path> out;
  fs::path p = s.model_dir;
  for (int up = 0; up < 3 && !pkg.empty(); ++up, p = p.parent_path()) {
    if (p.filename() == pkg) {
      out.push_back(p);
      break;
    }
    if (p == p.parent_path()) break;
  }
  for (const fs::path& root : s.package_paths) {
    if (const std::optional<fs::path> d = canonicalDirectory(root / pkg); d && !pkg.empty())
      out.push_back(*d);
    else if (root.filename() == pkg)
      out.push_back(root);
  }
  return out;
}

}  // namespace

MeshSearch meshSearch(const std::string& urdf_path, const std::vector<std::string>& package_paths) {
  MeshSearch s;
  const std::size_t slash = urdf_path.rfind('/');
  const std::string dir = urdf_path == "-" || slash == std::string::npos ? "." : urdf_path.substr(0, slash + 1);
  s.model_dir = canonicalDirectory(dir).value_or(fs::path(dir));
  for (const std::string& p : package_paths) {
    const std::optional<fs::path> c = canonicalDirectory(p);
    if (!c) throw std::invalid_argument("'" + p + "': not a folder");
    s.package_paths.push_back(*c);
  }
  return s;
}

std::vector<std::string> rosPackagePath() {
  std::vector<std::string> out;
  const char* env = std::getenv("ROS_PACKAGE_PATH");
  const std::string text = env == nullptr ? "" : env;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const std::size_t end = std::min(text.find(':', begin), text.size());
    const std::string entry = text.substr(begin, end - begin);
    if (!entry.empty() && canonicalDirectory(entry)) out.push_back(entry);
    begin = end + 1;
  }
  return out;
}

MeshPlace meshPlace(const std::string& name, const MeshSearch& s) {
  MeshPlace m;
  m.roots = s.package_paths;
  m.roots.push_back(s.model_dir);
  if (name.rfind("package://", 0) == 0) {
    const std::size_t slash = name.find('/', 10);
    const std::string pkg = name.substr(10, slash == std::string::npos ? std::string::npos : slash - 10);
    const std::string rest = slash == std::string::npos ? "" : name.substr(slash + 1);
    for (const fs::path& folder : packageFolders(pkg, s)) {
      m.candidates.push_back(folder / rest);
      m.roots.push_back(folder);
    }
    std::string where;
    for (const fs::path& c : m.candidates) where += (where.empty() ? "" : ", ") + c.lexically_normal().string();
    m.not_found = m.candidates.empty()
                      ? "is not found: no folder for package '" + pkg +
                            "' (looked for as the URDF's folder or one or two above it named so, then as DIR/PKG or "
                            "DIR itself for each --package-path DIR and each $ROS_PACKAGE_PATH entry)"
                      : "is not found in package '" + pkg + "' (looked for: " + where + ")";
    return m;
  }
  m.candidates.push_back(name.rfind("file://", 0) == 0 ? fs::path(name.substr(7)) : s.model_dir / name);
  m.not_found = "is not found beside the URDF";
  return m;
}

bool insideFolder(const fs::path& file, const fs::path& root) {
  const std::string f = file.string(), d = root.string();
  return f.size() > d.size() && f.compare(0, d.size(), d) == 0 && (d.back() == '/' || f[d.size()] == '/');
}

fs::path firstExisting(const MeshPlace& place) {
  for (const fs::path& candidate : place.candidates) {
    std::error_code ec;
    const fs::path real = fs::canonical(candidate, ec);
    if (!ec) return real;
  }
  return {};
}

}  // namespace kuka_kdl::model
