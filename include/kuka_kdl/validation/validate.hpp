/// \file
/// \brief Validation of a URDF robot model: parse, structure, limits and inertia consistency.
///        Never throws for a defect in the model; every defect becomes a Finding.
#pragma once

#include <kuka_kdl/model/robot_model.hpp>
#include <kuka_kdl/validation/report.hpp>

#include <string>

namespace kuka_kdl::validation {

struct Options {
  std::string base = "base_link";  ///< the chain to check starts here ...
  std::string tip = "tool0";       ///< ... and ends here; empty: no chain check
};

/// \brief Validates the URDF file at \p path.
Report validateFile(const std::string& path, const Options& options = {});
/// \brief Validates URDF text; \p source names it in the report.
Report validateString(const std::string& urdf_xml, const std::string& source, const Options& options = {});
/// \brief Checks an already loaded model (structure, limits, inertias) and appends to \p report.
void checkModel(const RobotModel& model, const Options& options, Report& report);

}  // namespace kuka_kdl::validation
