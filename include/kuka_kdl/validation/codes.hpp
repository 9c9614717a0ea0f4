/// \file
/// \brief The one table of the validator's finding codes: it gives each code its severity, and the
///        table in docs/validator.md and the tests follow it.
#pragma once

#include <kuka_kdl/validation/report.hpp>

#include <vector>

namespace kuka_kdl::validation {

struct CodeInfo {
  const char* code;   ///< stable, "area.name"
  Severity severity;  ///< the severity every finding with this code has
  const char* meaning;
};

/// \brief Every code the validator can emit, in the order of docs/validator.md's table.
const std::vector<CodeInfo>& codeTable();
/// \brief The entry of \p code, or nullptr.
const CodeInfo* findCode(const std::string& code) noexcept;

}  // namespace kuka_kdl::validation
