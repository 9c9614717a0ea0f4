// kuka-kdl inertia: computes every link's <inertial> (and primitive visual/collision geometry) from
// the declared solid model, and checks or rewrites the URDF's <link> elements.
#include "cli_common.hpp"
#include "commands.hpp"

#include <kuka_kdl/mass/urdf_links.hpp>
#include <kuka_kdl/model/inertia.hpp>

#include <Eigen/Eigenvalues>

#include <cstdio>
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

  nlohmann::ordered_json links = nlohmann::ordered_json::array();
  for (const auto& l : model.links) {
    const mass::MassProperties mp = l.massProperties();
    const model::InertiaCheck c = model::checkInertia(mp.mass, mp.com, mp.inertia);
    links.push_back({{"name", l.name},
                     {"mass", mp.mass},
                     {"com", {mp.com.x(), mp.com.y(), mp.com.z()}},
                     {"principal_moments", {c.principal_moments(0), c.principal_moments(1), c.principal_moments(2)}},
                     {"source", l.cad ? "cad" : "solids"},
                     {"physical", c.physical()}});
  }
  if (a.json) {
    nlohmann::ordered_json j;
    j["urdf"] = urdf_path;
    j["solids"] = solids_path;
    j["total_mass"] = model.sumOfLinkMasses();
    j["published_total_mass"] = model.total_mass;
    j["links"] = links;
    j["changed"] = regen.changed;
    std::cout << jsonText(j);
  } else {
    std::cout << "solid model " << solids_path << " -> " << urdf_path << "\n";
    std::cout << "link          mass [kg]   com [m]                        principal moments [kg m^2]     from\n";
    for (const auto& l : links) {
      std::cout << formatted("%-12s %9.3f   %8.4f %8.4f %8.4f   %9.5f %9.5f %9.5f   %s%s\n", l["name"].get<std::string>().c_str(),
                  l["mass"].get<double>(), l["com"][0].get<double>(), l["com"][1].get<double>(),
                  l["com"][2].get<double>(), l["principal_moments"][0].get<double>(),
                  l["principal_moments"][1].get<double>(), l["principal_moments"][2].get<double>(),
                  l["source"].get<std::string>().c_str(), l["physical"].get<bool>() ? "" : "  NOT PHYSICAL");
    }
    std::cout << formatted("total        %9.3f   (published: %.3f, %s)\n", model.sumOfLinkMasses(),
                           model.total_mass, model.total_mass_source.c_str());
  }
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
