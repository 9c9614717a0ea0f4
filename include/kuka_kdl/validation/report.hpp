/// \file
/// \brief Findings about a robot model: what a validator returns instead of throwing.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace kuka_kdl::validation {

enum class Severity { info, warning, error };

const char* toString(Severity s) noexcept;

/// \brief One finding. \c code is stable (the table in codes.hpp, documented in docs/validator.md);
///        \c element names the link or joint ("joint 'a3'"), or is empty for the whole model.
struct Finding {
  Severity severity = Severity::error;
  std::string code;
  std::string element;
  std::string message;
  int line = 0;  ///< 1-based line of the element (or of the XML error) in the source; 0 if unknown
};

/// \brief All findings about one model.
struct Report {
  std::string source;      ///< file path, "-" for stdin
  std::string robot_name;  ///< empty if the model could not be parsed
  bool loaded = false;     ///< the model was parsed and converted to a KDL tree
  bool io_error = false;   ///< the source could not be read at all (the CLI exits 2)
  std::vector<Finding> findings;
  /// Measured figures (names and units in docs/validator.md, e.g. "fidelity.fk_max_position_error" in m).
  std::map<std::string, double> metrics;

  /// Adds a finding with an explicit severity.
  void add(Severity severity, std::string code, std::string element, std::string message, int line = 0);
  /// Adds a finding with the severity that the code table (codes.hpp) gives \p code (error if unknown).
  void add(const std::string& code, std::string element, std::string message, int line = 0);
  std::size_t count(Severity severity) const noexcept;
  bool has(const std::string& code) const noexcept;
  /// No errors, and with \p strict no warnings either.
  bool valid(bool strict = false) const noexcept;
  /// The report as JSON text (fields in docs/validator.md: source, robot, loaded, valid, strict, counts,
  /// findings[] with severity, code, element, message, line; metrics).
  std::string toJson(bool strict = false, int indent = 2) const;
};

}  // namespace kuka_kdl::validation
