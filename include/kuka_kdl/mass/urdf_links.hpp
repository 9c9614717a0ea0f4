/// \file
/// \brief Writes the <link> elements of a URDF from a solid model: <inertial> from the mass
///        properties, <visual>/<collision> from the positive primitives. Joints are never touched.
#pragma once

#include <kuka_kdl/mass/solid_model.hpp>

#include <string>
#include <vector>

namespace kuka_kdl::mass {

/// \brief The <link> element for \p link, indented by \p indent spaces (deterministic text).
std::string renderLinkElement(const LinkSolids& link, int indent = 2);

/// \brief The result of regenerating the links of a URDF document.
struct LinkRegeneration {
  std::string text;                  ///< the whole document with the links replaced
  std::vector<std::string> changed;  ///< links whose element text changed
};

/// \brief Replaces, in URDF text \p urdf_text, every <link> element named in \p model by its
///        rendering; everything else (joints, comments, materials) is kept byte for byte.
/// \throws SolidModelError if a link of \p model is missing from the URDF, or its element cannot be
///         delimited.
LinkRegeneration regenerateLinks(const std::string& urdf_text, const SolidModel& model);

}  // namespace kuka_kdl::mass
