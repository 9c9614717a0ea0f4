/// \file
/// \brief Every link's mass, centre of mass and principal moments from a solid model, checked as a
///        physical body, and their text and JSON as `kuka-kdl inertia` prints them (kuka_kdl::report).
///        Nothing here prints.
#pragma once

#include <kuka_kdl/mass/solid_model.hpp>
#include <kuka_kdl/mass/urdf_links.hpp>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace kuka_kdl::report {

/// \brief One link of a solid model.
struct LinkInertia {
  std::string name;
  mass::MassProperties properties;  ///< mass (kg), centre of mass (m), inertia about it (kg·m²)
  Eigen::Vector3d principal_moments = Eigen::Vector3d::Zero();  ///< ascending (kg·m²)
  bool from_cad = false;  ///< the inertial comes from a CAD mass report, else from the solids
  bool physical = false;  ///< model::checkInertia's verdict
};

/// \brief The links of \p model in its order.
std::vector<LinkInertia> linkInertias(const mass::SolidModel& model);

/// \brief Which files the report is about, as the caller names them.
struct InertiaReportInputs {
  std::string urdf;    ///< the URDF checked or rewritten
  std::string solids;  ///< the solid model
};

/// \brief The text of `kuka-kdl inertia`: the files, a table of every link (mass, centre of mass,
///        principal moments, "cad" or "solids", "NOT PHYSICAL" if so) and the total mass beside the
///        published one. Lines end in "\n".
std::string inertiaText(const InertiaReportInputs& inputs, const mass::SolidModel& model);

/// \brief The JSON of `kuka-kdl inertia --json` (indent 2, a final "\n"): urdf, solids, total_mass,
///        published_total_mass, links [{name, mass, com, principal_moments, source, physical}], changed
///        (the links whose URDF element differs from the model's, \p regeneration).
std::string inertiaJson(const InertiaReportInputs& inputs, const mass::SolidModel& model,
                        const mass::LinkRegeneration& regeneration);

}  // namespace kuka_kdl::report
