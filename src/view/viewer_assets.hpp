// The page's template and viewer script (src/view/viewer.html, viewer.js), built into the library by
// CMake (src/view/viewer_assets.cpp.in).
#pragma once

#include <kuka_kdl/view/cell_view.hpp>

#include <string>

namespace kuka_kdl::view::detail {

const char* viewerHtml() noexcept;  ///< the template, with /*KUKA_KDL:...*/ and {{KUKA_KDL:TITLE}} slots
const char* viewerJs() noexcept;

/// The file whose bytes the page embeds for the mesh \p name (itself, or the entry its same_as names),
/// or null when none is embedded (not found, refused, or failing meshProblem).
const MeshFile* embeddedFile(const PageInputs& in, const std::string& name);

}  // namespace kuka_kdl::view::detail
