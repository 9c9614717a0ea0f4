/// \file
/// \brief The outcome of a job or a study (kuka_kdl::core): one Result with a code, a message and where.
///
/// The project's outcome conventions, one per layer (docs/architecture.md):
///   - solvers (KDL interface): KDL-style int codes, E_* and W_* (ChainIkSolverPos::strError);
///   - jobs and studies (task::runWeldJob, task::runTrajectoryStudy, file reads): a Result;
///   - validation: a validation::Report of findings;
///   - exceptions: only the loaders of input files throw (core::InputError and its subclasses, "the first
///     problem, with its file and element"), and programming errors (std::logic_error).
#pragma once

#include <string>
#include <utility>

namespace kuka_kdl::core {

enum class Outcome {
  ok,               ///< done as asked
  invalid_input,    ///< an argument, a cell field, a program or a model is unusable (where names it)
  no_solution,      ///< well-formed, but not solvable (a point out of reach or out of the limits)
  limits_exceeded,  ///< done, but a joint limit (position, speed, acceleration, torque) is exceeded
  io_error,         ///< a file could not be read or written
};

/// "ok", "invalid_input", "no_solution", "limits_exceeded", "io_error" (also the JSON spelling).
const char* toString(Outcome outcome) noexcept;

struct Result {
  Outcome outcome = Outcome::ok;
  std::string message;  ///< empty when ok; otherwise one sentence saying what is wrong
  std::string where;    ///< the argument, cell field, file, element or program point it concerns (may be empty)

  bool ok() const noexcept { return outcome == Outcome::ok; }
  explicit operator bool() const noexcept { return ok(); }

  static Result success() { return {}; }
  static Result failure(Outcome outcome, std::string message, std::string where = "") {
    return Result{outcome, std::move(message), std::move(where)};
  }
};

}  // namespace kuka_kdl::core
