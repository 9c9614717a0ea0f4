// The validator's entry points: read, check the text, parse it once (model/urdf_parse.hpp: the structure
// pass, urdfdom, the model), check the model and its chain, and give every finding the line of the
// element it names.
#include <kuka_kdl/validation/validate.hpp>

#include <kuka_kdl/model/urdf_parse.hpp>

#include "checks.hpp"

namespace kuka_kdl::validation {

namespace {

/// \p urdf: urdfdom's model of the same text, for the fidelity check (null: no text, no fidelity check).
void checkSampled(const model::RobotModel& model, const urdf::ModelInterface* urdf, const Options& options,
                  Report& report, detail::Progress& progress) {
  report.robot_name = model.name();
  detail::checkNames(model, report);
  const std::optional<model::KinematicChain> kc = detail::checkChain(model, options, report);
  detail::checkLimits(model, report);
  detail::checkInertias(model, report);
  detail::checkCollisions(model, report);
  if (!kc) return;
  if (kc->dof() == 0) {
    report.add("structure.checks_skipped", "", "the chain has no movable joint: no fidelity, IK or dynamics checks");
    return;
  }
  if (urdf && options.states > 0) detail::checkFidelity(*urdf, *kc, options, report, progress);
  detail::checkAnalyticIk(*kc, options, report, progress);
  if (!detail::kinematicsOnly(model)) detail::checkDynamics(*kc, options, report, progress);
}

// The checks of a loaded model, with the progress of the sampled ones (a check skipped counts as done).
void checkLoaded(const model::RobotModel& model, const urdf::ModelInterface* urdf, const Options& options,
                 Report& report) {
  detail::Progress progress(options.progress, detail::sampledItems(options, urdf != nullptr));
  checkSampled(model, urdf, options, report, progress);
  progress.finish();
}

}  // namespace

void checkModel(const model::RobotModel& model, const Options& options, Report& report) {
  checkLoaded(model, nullptr, options, report);
}

ValidatedModel loadValidatedString(const std::string& urdf_xml, const std::string& source, const Options& options) {
  ValidatedModel out;
  Report& report = out.report;
  report.source = source;
  detail::checkText(urdf_xml, report);
  model::ParsedUrdf parsed = model::parseUrdf(urdf_xml, source, detail::nonFiniteScanner(report));
  detail::reportStructure(parsed.structure, report);
  // Not well formed: load.xml said so already. Otherwise the reason the loader refuses the model.
  if (parsed.error && parsed.structure.well_formed)
    report.add(std::string("load.") + toString(parsed.error->code()), parsed.error->element(), parsed.error->detail());
  if (parsed.model) {
    out.model = std::move(parsed.model);
    report.loaded = true;
    checkLoaded(*out.model, parsed.urdf.get(), options, report);
  }
  for (Finding& f : report.findings)
    if (f.line == 0) f.line = detail::lineOf(parsed.structure, f.element);
  return out;
}

Report validateString(const std::string& urdf_xml, const std::string& source, const Options& options) {
  return loadValidatedString(urdf_xml, source, options).report;
}

ValidatedModel loadValidated(const std::string& path, const Options& options) {
  std::string xml;
  try {
    xml = model::readUrdfFile(path);
  } catch (const model::ModelError& e) {  // Code::io
    ValidatedModel out;
    out.report.source = path;
    out.report.io_error = true;
    out.report.add("load.io", "", e.detail());
    return out;
  }
  return loadValidatedString(xml, path, options);
}

Report validateFile(const std::string& path, const Options& options) {
  return loadValidated(path, options).report;
}

}  // namespace kuka_kdl::validation
