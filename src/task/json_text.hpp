// Private to src/task (its three products share it): the report header as JSON, and the library's one
// JSON writer (src/core/json_text.hpp) under the names the task reports use.
#pragma once

#include <kuka_kdl/task/report_header.hpp>

#include "../core/json_text.hpp"

namespace kuka_kdl::task::detail {

using core::detail::csvNumber;
using core::detail::frameJson;
using core::detail::jsonText;

inline nlohmann::ordered_json headerJson(const ReportHeader& h) {
  return core::detail::headerJson(h.model, h.robot, h.base, h.tip);
}

}  // namespace kuka_kdl::task::detail
