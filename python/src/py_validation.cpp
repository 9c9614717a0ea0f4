// kuka_kdl._kuka_kdl._validation: the URDF validator (validation::validateFile, validateString) with the
// GIL released, its Report as a read-only object, and the code table. The Pythonic layer (the path-or-text
// rule, Finding and Report objects) is python/kuka_kdl/validation.py.
#include "bindings.hpp"

#include <kuka_kdl/validation/codes.hpp>
#include <kuka_kdl/validation/validate.hpp>

#include <pybind11/stl.h>

#include <climits>
#include <cstdint>
#include <memory>

namespace kuka_kdl::python {

namespace {

using namespace pybind11::literals;

using ReportPtr = std::shared_ptr<validation::Report>;

validation::Options toOptions(const std::string& base, const std::string& tip, bool chain_checks, py::handle states,
                              py::handle seed) {
  validation::Options o;
  o.base = base;
  o.tip = tip;
  o.chain_checks = chain_checks;
  o.states = intArgument<int>(states, "validate: states", 0, INT_MAX);
  o.seed = intArgument<std::uint64_t>(seed, "validate: seed", 0, UINT64_MAX);
  o.progress = pythonProgress();  // Ctrl-C stops the validation (KeyboardInterrupt)
  return o;
}

ReportPtr validateFile(const std::string& path, const std::string& base, const std::string& tip, bool chain_checks,
                       py::handle states, py::handle seed) {
  const validation::Options o = toOptions(base, tip, chain_checks, states, seed);
  py::gil_scoped_release release;
  return std::make_shared<validation::Report>(validation::validateFile(path, o));
}

ReportPtr validateString(const std::string& text, const std::string& source, const std::string& base,
                         const std::string& tip, bool chain_checks, py::handle states, py::handle seed) {
  const validation::Options o = toOptions(base, tip, chain_checks, states, seed);
  py::gil_scoped_release release;
  return std::make_shared<validation::Report>(validation::validateString(text, source, o));
}

// (severity, code, element, line, message) of every finding, in the report's order.
py::list findings(const validation::Report& r) {
  py::list l;
  for (const auto& f : r.findings)
    l.append(py::make_tuple(validation::toString(f.severity), messageText(f.code), messageText(f.element), f.line,
                            messageText(f.message)));
  return l;
}

py::dict counts(const validation::Report& r) {
  using validation::Severity;
  return py::dict("error"_a = r.count(Severity::error), "warning"_a = r.count(Severity::warning),
                  "info"_a = r.count(Severity::info));
}

py::list codeTable() {
  py::list l;
  for (const auto& c : validation::codeTable())
    l.append(py::make_tuple(c.code, validation::toString(c.severity), c.meaning));
  return l;
}

}  // namespace

void bindValidation(py::module_& m) {
  py::module_ v = m.def_submodule("_validation", "The C++ side of kuka_kdl.validation (use that module).");
  py::class_<validation::Report, std::shared_ptr<validation::Report>>(v, "Report", "validation::Report (read-only)")
      .def_property_readonly("source", [](const validation::Report& r) { return messageText(r.source); })
      .def_property_readonly("robot_name", [](const validation::Report& r) { return messageText(r.robot_name); })
      .def_property_readonly("loaded", [](const validation::Report& r) { return r.loaded; })
      .def_property_readonly("io_error", [](const validation::Report& r) { return r.io_error; })
      .def_property_readonly("findings", &findings)
      .def_property_readonly("metrics",
                             [](const validation::Report& r) {
                               py::dict d;
                               for (const auto& [name, value] : r.metrics) d[messageText(name)] = value;
                               return d;
                             })
      .def_property_readonly("counts", &counts)
      .def(
          "valid", [](const validation::Report& r, bool strict) { return r.valid(strict); }, "strict"_a = false)
      .def(
          "to_json",
          [](const validation::Report& r, bool strict, py::handle indent) {
            return messageText(r.toJson(strict, intArgument<int>(indent, "Report.to_json: indent", -1, 64)));
          },
          "strict"_a = false, "indent"_a = 2);
  v.def("validate_file", &validateFile, "path"_a, "base"_a, "tip"_a, "chain_checks"_a, "states"_a, "seed"_a);
  v.def("validate_string", &validateString, "text"_a, "source"_a, "base"_a, "tip"_a, "chain_checks"_a, "states"_a,
        "seed"_a);
  v.def("codes", &codeTable, "(code, severity, meaning) of every code the validator emits, in the table's order.");
}

}  // namespace kuka_kdl::python
