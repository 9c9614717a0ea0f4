// Private to src/task (its three products share it): the report header as JSON, and the library's one
// JSON writer (src/core/json_text.hpp) under the names the task reports use.
#pragma once

#include <kuka_kdl/task/report_header.hpp>

#include "../core/json_text.hpp"

namespace kuka_kdl::task::detail {

using core::detail::csvNumber;
using core::detail::frameJson;
using core::detail::jsonText;

// model, robot, base, tip: the CLI's JSON header.
inline nlohmann::ordered_json headerJson(const ReportHeader& h) {
  nlohmann::ordered_json j;
  j["model"] = h.model;
  j["robot"] = h.robot;
  j["base"] = h.base;
  j["tip"] = h.tip;
  return j;
}

}  // namespace kuka_kdl::task::detail
