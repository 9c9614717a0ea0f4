// Private to src/task: the JSON the task serialisers write (nlohmann-json is private to the library).
#pragma once

#include <kuka_kdl/task/report_header.hpp>

#include <kdl/frames.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <string>

namespace kuka_kdl::task::detail {

// model, robot, base, tip: the CLI's JSON header.
inline nlohmann::ordered_json headerJson(const ReportHeader& h) {
  nlohmann::ordered_json j;
  j["model"] = h.model;
  j["robot"] = h.robot;
  j["base"] = h.base;
  j["tip"] = h.tip;
  return j;
}

// A frame as its 4x4 homogeneous matrix, by rows.
inline nlohmann::ordered_json frameJson(const KDL::Frame& f) {
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (int i = 0; i < 3; ++i) rows.push_back({f.M(i, 0), f.M(i, 1), f.M(i, 2), f.p(i)});
  rows.push_back({0.0, 0.0, 0.0, 1.0});
  return rows;
}

// A CSV number, "%.*g" with the sign of -0 kept (the files have always written "-0"; core::general
// writes "0").
inline std::string csvNumber(double v, int significant) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", significant, v);
  return buf;
}

// Indent 2, invalid UTF-8 replaced (U+FFFD), a final newline: the CLI's JSON text.
inline std::string jsonText(const nlohmann::ordered_json& j) {
  return j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

}  // namespace kuka_kdl::task::detail
