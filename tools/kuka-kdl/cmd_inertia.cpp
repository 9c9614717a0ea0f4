// kuka-kdl inertia: computes every link's <inertial> (and primitive visual/collision geometry) from
// the declared solid model, and checks or rewrites the URDF's <link> elements.
#include "cli_common.hpp"
#include "commands.hpp"

#include <kuka_kdl/mass/urdf_links.hpp>
#include <kuka_kdl/report/inertia_report.hpp>

#include <iostream>
#include <memory>

namespace kuka_kdl::cli {

namespace {

struct InertiaArgs {
  std::string urdf;
  std::string solids;
  bool write = false;
  bool check = false;
  bool json = false;
};

std::string defaultSolidsPath(const std::string& urdf) {
  const std::size_t slash = urdf.rfind('/');
  const std::string dir = slash == std::string::npos ? "." : urdf.substr(0, slash);
  std::string stem = slash == std::string::npos ? urdf : urdf.substr(slash + 1);
  if (stem.size() > 5 && stem.compare(stem.size() - 5, 5, ".urdf") == 0) stem.resize(stem.size() - 5);
  return dir + "/solids/" + stem + ".json";
}

int runInertia(const InertiaArgs& a) {
  if (a.write && a.check) throw UsageError("--write and --check exclude each other");
  const std::string urdf_path = resolveModel(a.urdf);
  if (urdf_path == "-") throw UsageError("URDF: the file to check or rewrite cannot be stdin");
  const std::string solids_path = a.solids.empty() ? defaultSolidsPath(urdf_path) : a.solids;
  mass::SolidModel model;
  mass::LinkRegeneration regen;
  const std::string text = readInput(urdf_path, kUrdfCap, "URDF");
  const std::string solids = readInput(solids_path, kSolidsCap, "--solids");
  try {
    model = mass::SolidModel::fromString(solids, solids_path);
    regen = mass::regenerateLinks(text, model);
  } catch (const mass::SolidModelError& e) {
    throw UsageError(e.what());
  }

  const report::InertiaReportInputs files{urdf_path, solids_path};
  std::cout << (a.json ? report::inertiaJson(files, model, regen) : report::inertiaText(files, model));
  if (a.write) {
    if (!regen.changed.empty()) writeFileAtomically(urdf_path, regen.text);
    std::cerr << "kuka-kdl inertia: " << regen.changed.size() << " link(s) rewritten in " << urdf_path << "\n";
    return kOk;
  }
  if (!regen.changed.empty()) {
    for (const auto& n : regen.changed)
      std::cerr << "kuka-kdl inertia: link '" << n << "' in " << urdf_path << " differs from " << solids_path << "\n";
    return a.check ? kFindings : kOk;
  }
  return kOk;
}

}  // namespace

Action addInertiaCommand(CLI::App& app) {
  auto args = std::make_shared<InertiaArgs>();
  CLI::App* sub = app.add_subcommand("inertia", "Link inertias from the solid model: show, --check or --write");
  sub->add_option("URDF", args->urdf, "URDF file or built-in model name")->required();
  sub->add_option("--solids", args->solids, "solid model (default: solids/<name>.json beside the URDF)");
  sub->add_flag("--write", args->write, "rewrite the URDF's <link> elements from the solid model");
  sub->add_flag("--check", args->check, "exit 1 if the URDF's <link> elements differ from the solid model");
  sub->add_flag("--json", args->json, "print JSON");
  return [args] { return runInertia(*args); };
}

}  // namespace kuka_kdl::cli
