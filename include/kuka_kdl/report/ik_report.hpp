/// \file
/// \brief The text and JSON of one inverse-kinematics answer (`kuka-kdl ik` without --batch): the
///        target, the code and its message, and the solutions with their KUKA Status and Turn.
#pragma once

#include <kdl/frames.hpp>

#include <string>
#include <vector>

namespace kuka_kdl::report {

/// \brief One solution as reported.
struct IkSolutionRow {
  std::vector<double> q;  ///< rad, chain joint order
  int status = -1;        ///< KUKA Status, -1: none (no closed form classifies it)
  int turn = -1;          ///< KUKA Turn, -1: none (not a 6-joint chain)
  bool in_limits = false;
  int branch = -1;  ///< the closed form's branch index (all branches asked for), -1: not reported
};

/// \brief What `ik` answers for one target.
struct IkReport {
  std::string model, robot, base, tip;  ///< the model's source, its robot name, the chain's ends
  std::string solver;                   ///< the solver's name as asked for
  std::vector<std::string> joint_names;
  KDL::Frame target;
  int error_code = 0;
  std::string message;   ///< the solver's text of error_code
  std::string property;  ///< a solver that refused the chain: the property it lacks (may be empty)
  bool solved = false;   ///< false: the solutions are not reported (JSON: "solutions": [])
  std::vector<IkSolutionRow> solutions;
};

/// \brief "solver NAME: MESSAGE (code N)", then one line per solution when solved ("branch B  " with a
///        branch, each joint NAME=degrees to 4 decimals, "deg  S=… T=…", "  OUTSIDE LIMITS").
std::string ikText(const IkReport& r);
/// \brief The JSON object (indent 2, a final newline): model, robot, base, tip, solver, joint_names,
///        target (4x4, row-major), error_code, message, property (if any), solutions ({q, status, turn,
///        in_limits, branch (if any)}).
std::string ikJson(const IkReport& r);

}  // namespace kuka_kdl::report
