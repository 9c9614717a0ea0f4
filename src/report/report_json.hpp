// Private to src/report: what its renderers share, the JSON header of a chain's report, vectors as JSON
// arrays and printf-style table lines (the library's one JSON writer is src/core/json_text.hpp).
#pragma once

#include <kuka_kdl/task/report_header.hpp>

#include "../core/json_text.hpp"

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <cstdarg>
#include <cstdio>
#include <string>
#include <vector>

namespace kuka_kdl::report::detail {

// model, robot, base, tip: every chain report's JSON starts with them.
inline nlohmann::ordered_json headerJson(const task::ReportHeader& h) {
  return core::detail::headerJson(h.model, h.robot, h.base, h.tip);
}

inline std::vector<double> values(const Eigen::VectorXd& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

// printf-style text of any length (table lines with names from the user's files).
inline std::string printed(const char* format, ...) __attribute__((format(printf, 1, 2)));
inline std::string printed(const char* format, ...) {
  std::va_list args, again;
  va_start(args, format);
  va_copy(again, args);
  const int n = std::vsnprintf(nullptr, 0, format, args);
  va_end(args);
  std::string out(n > 0 ? static_cast<std::size_t>(n) : 0, '\0');
  if (n > 0) std::vsnprintf(out.data(), out.size() + 1, format, again);
  va_end(again);
  return out;
}

}  // namespace kuka_kdl::report::detail
