// Private to the library (any src/ area may include it; never the CLI or the bindings): the one JSON and
// CSV number writer of every report (nlohmann-json is private to the library).
#pragma once

#include <kdl/frames.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <string>

namespace kuka_kdl::core::detail {

// model, robot, base, tip: the header every chain report's JSON starts with (task::ReportHeader's fields).
inline nlohmann::ordered_json headerJson(const std::string& model, const std::string& robot, const std::string& base,
                                         const std::string& tip) {
  return {{"model", model}, {"robot", robot}, {"base", base}, {"tip", tip}};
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

// Indent 2, invalid UTF-8 replaced (U+FFFD), a final newline: the JSON text of every report.
inline std::string jsonText(const nlohmann::ordered_json& j) {
  return j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

}  // namespace kuka_kdl::core::detail
