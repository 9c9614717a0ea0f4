/// \file
/// \brief Where a URDF's mesh file is on disk: a name as written in <mesh filename=…> (relative to the
///        URDF, file://, or package://PKG/…) resolved against the URDF's folder and package folders.
///
/// Shared by the 3-D page (which embeds meshes) and the collision model (which reads their triangles):
/// one set of rules, written down in docs/view.md ("Meshes").
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace kuka_kdl::model {

/// \brief The folders meshes may be read from (canonical paths where they exist).
struct MeshSearch {
  std::filesystem::path model_dir;                   ///< the URDF's folder (the current one for "-")
  std::vector<std::filesystem::path> package_paths;  ///< the package roots, in search order
};

/// \brief The search folders of a URDF at \p urdf_path ("-" for stdin) with the package roots \p package_paths
///        (e.g. --package-path options, then the entries of ROS_PACKAGE_PATH).
/// \throws std::invalid_argument "'ROOT': not a folder" for a package root that is not a folder.
MeshSearch meshSearch(const std::string& urdf_path, const std::vector<std::string>& package_paths);

/// \brief The package roots in the environment variable ROS_PACKAGE_PATH (':'-separated; empty entries and
///        entries that are not folders left out), in order.
std::vector<std::string> rosPackagePath();

/// \brief A mesh name's candidate files, in order, and the folders it is allowed to be in.
struct MeshPlace {
  std::vector<std::filesystem::path> candidates;  ///< the first that exists is the mesh
  std::vector<std::filesystem::path> roots;       ///< the file must lie inside one of these
  std::string not_found;  ///< the note when no candidate exists ("is not found …", with where it was looked for)
};

/// \brief Where mesh \p name may be. package://PKG/REST: REST in the URDF's folder or one of the two above it
///        when that folder is named PKG (a ROS package's urdf/ or urdf/robots/), and per package root ROOT in
///        ROOT/PKG, or in ROOT itself when named PKG. file://PATH: PATH. Anything else: relative to the URDF.
MeshPlace meshPlace(const std::string& name, const MeshSearch& search);

/// \brief True if \p file (canonical) lies strictly inside folder \p root (canonical).
bool insideFolder(const std::filesystem::path& file, const std::filesystem::path& root);

/// \brief The first candidate of \p place that exists, as a canonical path, or empty if none does.
std::filesystem::path firstExisting(const MeshPlace& place);

}  // namespace kuka_kdl::model
