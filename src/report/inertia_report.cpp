// kuka-kdl inertia's links, text and JSON (inertia_report.hpp).
#include <kuka_kdl/report/inertia_report.hpp>

#include <kuka_kdl/model/inertia.hpp>

#include "../core/json_text.hpp"
#include "report_json.hpp"

namespace kuka_kdl::report {

std::vector<LinkInertia> linkInertias(const mass::SolidModel& model) {
  std::vector<LinkInertia> links;
  for (const mass::LinkSolids& l : model.links) {
    LinkInertia li;
    li.name = l.name;
    li.properties = l.massProperties();
    const model::InertiaCheck c = model::checkInertia(li.properties.mass, li.properties.com, li.properties.inertia);
    li.principal_moments = c.principal_moments;
    li.from_cad = l.cad.has_value();
    li.physical = c.physical();
    links.push_back(std::move(li));
  }
  return links;
}

std::string inertiaText(const InertiaReportInputs& inputs, const mass::SolidModel& model) {
  using detail::printed;
  std::string s = "solid model " + inputs.solids + " -> " + inputs.urdf + "\n";
  s += "link          mass [kg]   com [m]                        principal moments [kg m^2]     from\n";
  for (const LinkInertia& l : linkInertias(model)) {
    const Eigen::Vector3d& c = l.properties.com;
    const Eigen::Vector3d& p = l.principal_moments;
    s += printed("%-12s %9.3f   %8.4f %8.4f %8.4f   %9.5f %9.5f %9.5f   %s%s\n", l.name.c_str(), l.properties.mass,
                 c.x(), c.y(), c.z(), p(0), p(1), p(2), l.from_cad ? "cad" : "solids",
                 l.physical ? "" : "  NOT PHYSICAL");
  }
  return s + printed("total        %9.3f   (published: %.3f, %s)\n", model.sumOfLinkMasses(), model.total_mass,
                     model.total_mass_source.c_str());
}

std::string inertiaJson(const InertiaReportInputs& inputs, const mass::SolidModel& model,
                        const mass::LinkRegeneration& regeneration) {
  nlohmann::ordered_json links = nlohmann::ordered_json::array();
  for (const LinkInertia& l : linkInertias(model)) {
    const Eigen::Vector3d& c = l.properties.com;
    links.push_back({{"name", l.name},
                     {"mass", l.properties.mass},
                     {"com", {c.x(), c.y(), c.z()}},
                     {"principal_moments", detail::values(l.principal_moments)},
                     {"source", l.from_cad ? "cad" : "solids"},
                     {"physical", l.physical}});
  }
  nlohmann::ordered_json j;
  j["urdf"] = inputs.urdf;
  j["solids"] = inputs.solids;
  j["total_mass"] = model.sumOfLinkMasses();
  j["published_total_mass"] = model.total_mass;
  j["links"] = links;
  j["changed"] = regeneration.changed;
  return core::detail::jsonText(j);
}

}  // namespace kuka_kdl::report
