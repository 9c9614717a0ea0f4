// The text and JSON of one collision state and of a matrix (collision/collision_report.hpp).
#include <kuka_kdl/collision/collision_report.hpp>
#include <kuka_kdl/core/constants.hpp>
#include <kuka_kdl/core/format.hpp>

#include "../core/json_text.hpp"

#include <sstream>

namespace kuka_kdl::collision {

namespace {

using Json = nlohmann::ordered_json;

Json point(const KDL::Vector& v) {
  return {v.x(), v.y(), v.z()};
}

std::string pointText(const KDL::Vector& v) {
  return "(" + core::fixedNoNegativeZero(v.x(), 4) + ", " + core::fixedNoNegativeZero(v.y(), 4) + ", " +
         core::fixedNoNegativeZero(v.z(), 4) + ") m";
}

Json byReason(const AllowedCollisionMatrix& acm) {
  Json j = Json::object();
  for (const AcmReason r :
       {AcmReason::adjacent, AcmReason::default_state, AcmReason::always, AcmReason::never, AcmReason::user})
    j[toString(r)] = acm.count(r);
  return j;
}

}  // namespace

std::size_t checkedPairCount(const CollisionModel& model, const AllowedCollisionMatrix& acm) {
  const std::vector<std::string> g = model.groups();
  std::size_t n = 0;
  for (std::size_t i = 0; i < g.size(); ++i)
    for (std::size_t j = i + 1; j < g.size(); ++j)
      n += !(model.isObject(g[i]) && model.isObject(g[j])) && !acm.allowed(g[i], g[j]) ? 1 : 0;
  return n;
}

std::string stateText(const CollisionModel& model, const KDL::JntArray& q, const AllowedCollisionMatrix& acm,
                      const StateCheck& check, const StateReportInputs& in) {
  std::ostringstream out;
  out << "model: " << core::printableText(in.model) << " (robot " << core::printableText(model.robotName()) << ")\n";
  out << "state (" << (in.degrees ? "deg" : "rad") << "):";
  for (unsigned i = 0; i < q.rows(); ++i)
    out << " " << core::printableText(model.jointNames()[i]) << "="
        << core::fixedNoNegativeZero(in.degrees ? q(i) / core::kDeg : q(i), in.degrees ? 3 : 6);
  out << "\ngroups: " << model.groups().size() << ", bodies: " << model.bodies().size()
      << ", pairs checked: " << checkedPairCount(model, acm) << " (matrix: " << in.acm_source << ", " << acm.size()
      << " pairs disabled)\n";
  out << "in_collision: " << (check.in_collision ? "yes" : "no") << "\n";
  if (check.first_collision)
    out << "first collision: " << check.first_collision->group_a << " - " << check.first_collision->group_b << " at "
        << pointText(check.first_collision->point_a) << "\n";
  if (!check.closest) {
    out << "min_distance: none (no pair is checked)\n";
    return out.str();
  }
  const PairDistance& c = *check.closest;
  out << "min_distance: " << core::fixedNoNegativeZero(c.distance, 6) << " m (" << c.group_a << " - " << c.group_b
      << (c.distance < 0 ? ", penetration depth " + core::fixedNoNegativeZero(-c.distance, 6) + " m" : "") << ")\n";
  out << "closest points: " << c.group_a << " " << pointText(c.point_a) << ", " << c.group_b << " "
      << pointText(c.point_b) << "\n";
  return out.str();
}

std::string stateJson(const CollisionModel& model, const KDL::JntArray& q, const AllowedCollisionMatrix& acm,
                      const StateCheck& check, const StateReportInputs& in) {
  Json j;
  j["model"] = in.model;
  j["robot"] = model.robotName();
  Json values = Json::array();
  for (unsigned i = 0; i < q.rows(); ++i) values.push_back(q(i));
  j["joints"] = {{"names", model.jointNames()}, {"values", values}};
  Json pairs = Json::array();
  for (const DisabledPair& p : acm.pairs())
    pairs.push_back({{"link1", p.link1}, {"link2", p.link2}, {"reason", toString(p.reason)}});
  j["acm"] = {{"source", in.acm_source}, {"disabled", acm.size()}, {"by_reason", byReason(acm)}, {"pairs", pairs}};
  j["pairs_checked"] = checkedPairCount(model, acm);
  j["in_collision"] = check.in_collision;
  j["first_collision"] = nullptr;
  if (const auto& f = check.first_collision)
    j["first_collision"] = {
        {"group_a", f->group_a}, {"group_b", f->group_b}, {"depth", -f->distance}, {"point", point(f->point_a)}};
  j["min_distance"] = nullptr;
  j["closest"] = nullptr;
  if (const auto& c = check.closest) {
    j["min_distance"] = c->distance;
    j["closest"] = {{"group_a", c->group_a},
                    {"group_b", c->group_b},
                    {"distance", c->distance},
                    {"point_a", point(c->point_a)},
                    {"point_b", point(c->point_b)}};
  }
  return core::detail::jsonText(j);
}

std::string acmJson(const AllowedCollisionMatrix& acm, const std::string& robot_name) {
  Json pairs = Json::array();
  for (const DisabledPair& p : acm.pairs())
    pairs.push_back({{"link1", p.link1}, {"link2", p.link2}, {"reason", toString(p.reason)}});
  return core::detail::jsonText({{"robot", robot_name}, {"by_reason", byReason(acm)}, {"disabled", pairs}});
}

}  // namespace kuka_kdl::collision
