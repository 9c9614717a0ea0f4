#include <kuka_kdl/validation/report.hpp>

#include <nlohmann/json.hpp>

namespace kuka_kdl::validation {

const char* toString(Severity s) noexcept {
  switch (s) {
    case Severity::info:
      return "info";
    case Severity::warning:
      return "warning";
    case Severity::error:
      return "error";
  }
  return "unknown";
}

void Report::add(Severity severity, std::string code, std::string element, std::string message) {
  findings.push_back(Finding{severity, std::move(code), std::move(element), std::move(message)});
}

std::size_t Report::count(Severity severity) const noexcept {
  std::size_t n = 0;
  for (const auto& f : findings) n += f.severity == severity;
  return n;
}

bool Report::valid(bool strict) const noexcept {
  return !io_error && loaded && count(Severity::error) == 0 && (!strict || count(Severity::warning) == 0);
}

std::string Report::toJson(bool strict, int indent) const {
  nlohmann::ordered_json j;
  j["source"] = source;
  j["robot"] = robot_name;
  j["loaded"] = loaded;
  j["valid"] = valid(strict);
  j["strict"] = strict;
  j["counts"] = {
      {"error", count(Severity::error)}, {"warning", count(Severity::warning)}, {"info", count(Severity::info)}};
  j["findings"] = nlohmann::ordered_json::array();
  for (const auto& f : findings)
    j["findings"].push_back(
        {{"severity", toString(f.severity)}, {"code", f.code}, {"element", f.element}, {"message", f.message}});
  // Replace invalid UTF-8 (e.g. from a binary file's names) instead of throwing.
  return j.dump(indent, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

}  // namespace kuka_kdl::validation
