// The page of kuka-kdl view, shared with kuka-kdl weld --out (weld_cell.html).
#pragma once

#include "cli_common.hpp"

#include <kuka_kdl/validation/report.hpp>
#include <kuka_kdl/view/cell_view.hpp>

#include <functional>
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

/// The page of \p loaded's chain with the optional path and findings; meshes read from beside the URDF
/// (relative, file:// and package:// names; STL, and DAE with three.js' ColladaLoader.js).
std::string viewPage(const LoadedChain& loaded, const std::vector<double>& joints,
                     const std::optional<view::PathView>& path, const validation::Report* report, const ThreeJs& three);

/// The page of a job's output (kuka-kdl weld's weld_cell.html, kuka-kdl trajectory's trajectory.html) as
/// \p file into \p out, its path read back by \p path from the files just written; skipped with a note on
/// stderr ("<who>: <file> not written: ...") when three.js is not installed. \throws UsageError.
void writePathPage(OutputDir& out, const std::string& file, const std::string& who, const LoadedChain& loaded,
                   const std::function<view::PathView()>& path);

}  // namespace kuka_kdl::cli
