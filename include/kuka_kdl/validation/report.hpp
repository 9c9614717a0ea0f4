/// \file
/// \brief Findings about a robot model: what a validator returns instead of throwing.
#pragma once

#include <string>
#include <vector>

namespace kuka_kdl::validation {

enum class Severity { info, warning, error };

const char* toString(Severity s) noexcept;

/// \brief One finding. \c code is stable (documented in the README); \c element names the link or
///        joint ("joint 'a3'"), or is empty for the whole model.
struct Finding {
  Severity severity = Severity::error;
  std::string code;
  std::string element;
  std::string message;
};

/// \brief All findings about one model.
struct Report {
  std::string source;      ///< file path, "-" for stdin
  std::string robot_name;  ///< empty if the model could not be parsed
  bool loaded = false;     ///< the model was parsed and converted to a KDL tree
  bool io_error = false;   ///< the source could not be read at all (the CLI exits 2)
  std::vector<Finding> findings;

  void add(Severity severity, std::string code, std::string element, std::string message);
  std::size_t count(Severity severity) const noexcept;
  /// No errors, and with \p strict no warnings either.
  bool valid(bool strict = false) const noexcept;
  /// The report as JSON text (fields: source, robot, loaded, valid, counts, findings[]).
  std::string toJson(bool strict = false, int indent = 2) const;
};

}  // namespace kuka_kdl::validation
