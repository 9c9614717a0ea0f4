// SRDF <disable_collisions> in and out (collision/acm.hpp).
#include <kuka_kdl/collision/acm.hpp>
#include <kuka_kdl/collision/collision_model.hpp>
#include <kuka_kdl/core/read_file.hpp>

#include <kuka_kdl/core/format.hpp>

#include <tinyxml2.h>

#include <cstring>
#include <set>

namespace kuka_kdl::collision {

std::string toSrdf(const AllowedCollisionMatrix& acm, const std::string& robot_name) {
  std::string out = "<?xml version=\"1.0\" ?>\n<!-- the allowed-collision matrix, written by kuka-kdl collisions -->\n";
  out += "<robot name=\"" + core::markupEscaped(robot_name) + "\">\n";
  for (const DisabledPair& p : acm.pairs())
    out += "  <disable_collisions link1=\"" + core::markupEscaped(p.link1) + "\" link2=\"" +
           core::markupEscaped(p.link2) + "\" reason=\"" + toString(p.reason) + "\" />\n";
  return out + "</robot>\n";
}

AllowedCollisionMatrix parseSrdf(const std::string& text, const std::string& source, const CollisionModel& model) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS)
    throw CollisionError(
        source + ": not well-formed XML (line " + std::to_string(doc.ErrorLineNum()) + ": " + doc.ErrorName() + ")",
        source);
  const tinyxml2::XMLElement* robot = doc.RootElement();
  if (robot == nullptr || std::strcmp(robot->Name(), "robot") != 0)
    throw CollisionError(source + ": the root element is not <robot>", source);
  const std::vector<std::string> groups = model.groups();
  const std::set<std::string> known(groups.begin(), groups.end());
  std::set<std::string> links;  // every link of the tree, with or without geometry
  for (const auto& [parent, child] : model.linkEdges()) links.insert({parent, child});
  AllowedCollisionMatrix acm;
  for (const tinyxml2::XMLElement* e = robot->FirstChildElement("disable_collisions"); e;
       e = e->NextSiblingElement("disable_collisions")) {
    const std::string where = source + ": <disable_collisions> (line " + std::to_string(e->GetLineNum()) + ")";
    const char* a = e->Attribute("link1");
    const char* b = e->Attribute("link2");
    if (a == nullptr || b == nullptr) throw CollisionError(where + ": link1 and link2 are required", where);
    for (const char* l : {a, b})
      if (!known.count(l) && !links.count(l))
        throw CollisionError(
            where + ": '" + core::printableText(l) + "' is not a link of robot '" + model.robotName() + "'", where);
    const char* reason = e->Attribute("reason");
    acm.disable(a, b, acmReasonFromString(reason == nullptr ? "" : reason));
  }
  return acm;
}

AllowedCollisionMatrix readSrdf(const std::string& path, const CollisionModel& model) {
  std::string text;
  const core::Result r = core::readFile(path, text, 16 * core::kMiB, "SRDF");
  if (!r) throw CollisionError(r.message, path);
  return parseSrdf(text, path, model);
}

}  // namespace kuka_kdl::collision
