// The page of kuka-kdl view, shared with kuka-kdl weld --out (weld_cell.html).
#pragma once

#include "cli_common.hpp"

#include <kuka_kdl/validation/report.hpp>
#include <kuka_kdl/view/cell_view.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace kuka_kdl::cli {

/// three.min.js and OrbitControls.js (examples/js/controls/OrbitControls.js) of Debian's libjs-three: in
/// $KUKA_KDL_THREE_DIR if set, else the copy installed with the tool (share/kuka_kdl/three), else
/// /usr/share/javascript/three.
struct ThreeJs {
  std::string three, orbit_controls;
};

/// \throws UsageError naming the missing file and the package (libjs-three).
ThreeJs readThreeJs();

/// Where the page's meshes may come from, and its size cap (docs/view.md, "Meshes").
struct PageOptions {
  std::vector<std::string> package_paths;      ///< --package-path: more allowed folders, and package roots
  bool allow_outside_mesh = false;             ///< --allow-outside-mesh: embed (and name) files outside them too
  std::size_t max_page_bytes = 256 * kMiB;     ///< --max-page-size
  std::string cap_option = "--max-page-size";  ///< the option that raises the cap, for the message; empty: none
};

/// The page would exceed PageOptions::max_page_bytes: the message gives the size, the cap and the option.
class PageTooLarge : public UsageError {
 public:
  PageTooLarge(std::uintmax_t bytes, const PageOptions& options);
};

/// The page of \p loaded's chain with the optional path and findings. Its meshes (STL, and DAE with
/// three.js' ColladaLoader.js) are embedded only when they pass view::meshProblem and their real path
/// (symbolic links resolved) is in the URDF's folder, a package folder or a --package-path root, unless
/// \p options allows outside files; each file once; refused ones are noted in the page's panel.
/// \throws UsageError (a bad --package-path), PageTooLarge, before anything is written.
std::string viewPage(const LoadedChain& loaded, const std::vector<double>& joints,
                     const std::optional<view::PathView>& path, const validation::Report* report, const ThreeJs& three,
                     const PageOptions& options = PageOptions(),
                     const std::optional<view::StateCollisionsView>& state_collisions = std::nullopt);

/// The page of a job's output (kuka-kdl weld's weld_cell.html, kuka-kdl trajectory's trajectory.html) as
/// \p file into \p out, showing \p path (view::pathOf the job's result); skipped with a note on stderr
/// ("<who>: <file> not written: ...") when three.js is not installed or the page would be too large.
/// \throws UsageError.
void writePathPage(OutputDir& out, const std::string& file, const std::string& who, const LoadedChain& loaded,
                   const view::PathView& path);

}  // namespace kuka_kdl::cli
