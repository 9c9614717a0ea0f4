/// \file
/// \brief Validation of a URDF robot model: XML, structure, joints, limits, inertias, KDL fidelity,
///        analytic IK and dynamics. Never throws for a defect in the model; every defect becomes a
///        Finding, with the link or joint it is about and its line.
#pragma once

#include <kuka_kdl/model/robot_model.hpp>
#include <kuka_kdl/validation/report.hpp>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

namespace kuka_kdl::validation {

struct Options {
  /// The chain to check starts here; empty: "base_link" if the model has it, else the root link
  /// (model::RobotModel::defaultChainEnds).
  std::string base;
  /// ... and ends here; empty: "tool0" if the model has it, else the leaf that ends the serial chain
  /// below the base; where the tree branches there, an info finding names the candidate tips and
  /// the chain checks are skipped.
  std::string tip;
  bool chain_checks = true;  ///< false: structure, limits and inertias only (no chain, FK, IK, dynamics)
  /// Random dynamics states (RNE vs Lagrange–Euler) and FK fidelity configurations; the IK round
  /// trips are 10·states. 0 skips these sampled checks.
  int states = 10000;
  std::uint64_t seed = 20261212;  ///< of the random configurations (the report is deterministic)
  /// Called on the calling thread with the sampled work done so far and its total (states and round
  /// trips), between blocks of at most about 50 ms of work; may be empty. An exception from it stops the
  /// validation: validateFile, validateString and checkModel rethrow it (Python's Ctrl-C).
  std::function<void(std::size_t done, std::size_t total)> progress;
};

/// A model without any inertial data (no moving link has a mass: most published kinematic models) is a
/// kinematics-only model: it is valid, with one warning (inertia.kinematics_only) that the dynamics
/// checks were skipped; a model where some moving links have a mass and others do not is an error
/// (inertia.massless_moving_link).
///
/// \brief Validates the URDF file at \p path.
Report validateFile(const std::string& path, const Options& options = {});
/// \brief Validates URDF text; \p source names it in the report.
Report validateString(const std::string& urdf_xml, const std::string& source, const Options& options = {});
/// \brief Checks an already loaded model (structure, limits, inertias, and the chain checks that need
///        no URDF text: analytic IK and dynamics) and appends to \p report.
void checkModel(const model::RobotModel& model, const Options& options, Report& report);

/// \brief A model together with the findings about it.
struct ValidatedModel {
  std::optional<model::RobotModel> model;  ///< empty if the model could not be loaded at all
  Report report;

  /// The model loaded and has no errors (with \p strict: no warnings either): safe to use.
  bool usable(bool strict = false) const noexcept { return model.has_value() && report.valid(strict); }
};

/// \brief Loads and validates in one call, so that an application can refuse a bad model before it
///        moves a robot. Never throws for a defect in the model or an unreadable file.
ValidatedModel loadValidated(const std::string& path, const Options& options = {});
/// \brief The same for URDF text; \p source names it in the report.
ValidatedModel loadValidatedString(const std::string& urdf_xml, const std::string& source, const Options& options = {});

}  // namespace kuka_kdl::validation
