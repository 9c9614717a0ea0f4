// The page's template and viewer script (src/view/viewer.html, viewer.js), built into the library by
// CMake (src/view/viewer_assets.cpp.in).
#pragma once

namespace kuka_kdl::view::detail {

const char* viewerHtml() noexcept;  ///< the template, with /*KUKA_KDL:...*/ and {{KUKA_KDL:TITLE}} slots
const char* viewerJs() noexcept;

}  // namespace kuka_kdl::view::detail
