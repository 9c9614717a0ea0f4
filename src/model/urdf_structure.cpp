// The one structure checker (model/urdf_parse.hpp): one tinyxml2 parse of the URDF text, the lines of
// its links and joints, and the problems of its tree, for the loader and the validator alike.
#include <kuka_kdl/model/urdf_parse.hpp>

#include "parse_count.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <cstring>
#include <set>

namespace kuka_kdl::model {

namespace {

using Kind = StructureProblem::Kind;

std::string linkElement(const std::string& name) {
  return "link '" + name + "'";
}
std::string jointElement(const std::string& name) {
  return "joint '" + name + "'";
}

struct JointXml {
  std::string name, parent, child;
  int line = 0;
};

// The links and joints of <robot>, each name once (a second definition is a problem), in document order.
struct Definitions {
  std::vector<std::pair<std::string, int>> links;  // name, line
  std::vector<JointXml> joints;
};

// The tree that the named, defined links and joints make: the first parent of each link wins.
struct Tree {
  std::map<std::string, std::string> parent_of;  // child link -> parent link
  std::map<std::string, std::vector<std::string>> children;
};

void visitAttributes(const tinyxml2::XMLElement& e, const std::string& owner, const AttributeVisitor& visit) {
  // Element depth is bounded by tinyxml2 (500), so the recursion is too.
  for (const tinyxml2::XMLAttribute* a = e.FirstAttribute(); a; a = a->Next())
    visit(XmlAttribute{e.Name(), a->Name(), a->Value(), e.GetLineNum(), owner});
  for (const tinyxml2::XMLElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement())
    visitAttributes(*c, owner, visit);
}

void visitDocument(const tinyxml2::XMLElement& robot, const AttributeVisitor& visit) {
  for (const tinyxml2::XMLElement* e = robot.FirstChildElement(); e; e = e->NextSiblingElement()) {
    const char* name = e->Attribute("name");
    const bool is_link = std::strcmp(e->Name(), "link") == 0, is_joint = std::strcmp(e->Name(), "joint") == 0;
    const std::string owner = name && is_link ? linkElement(name) : name && is_joint ? jointElement(name) : "";
    visitAttributes(*e, owner, visit);
  }
}

Definitions collectDefinitions(const tinyxml2::XMLElement& robot, UrdfStructure& s) {
  Definitions d;
  for (const tinyxml2::XMLElement* e = robot.FirstChildElement(); e; e = e->NextSiblingElement()) {
    const bool is_link = std::strcmp(e->Name(), "link") == 0, is_joint = std::strcmp(e->Name(), "joint") == 0;
    if (!is_link && !is_joint) continue;
    const char* name = e->Attribute("name");
    if (!name) continue;  // urdfdom names this one
    auto& lines = is_link ? s.link_lines : s.joint_lines;
    if (!lines.emplace(name, e->GetLineNum()).second) {
      s.problems.push_back({Kind::duplicate_name, is_link ? linkElement(name) : jointElement(name),
                            "defined twice (first at line " + std::to_string(lines[name]) + ")", e->GetLineNum()});
      continue;
    }
    if (is_link) {
      d.links.emplace_back(name, e->GetLineNum());
      continue;
    }
    JointXml j{name, "", "", e->GetLineNum()};
    const tinyxml2::XMLElement* p = e->FirstChildElement("parent");
    const tinyxml2::XMLElement* c = e->FirstChildElement("child");
    if (p && p->Attribute("link")) j.parent = p->Attribute("link");
    if (c && c->Attribute("link")) j.child = c->Attribute("link");
    d.joints.push_back(j);
  }
  return d;
}

Tree buildTree(const Definitions& d, UrdfStructure& s) {
  Tree t;
  for (const JointXml& j : d.joints) {
    bool ok = true;
    for (const auto& [role, link] :
         {std::pair<const char*, const std::string&>{"parent", j.parent}, {"child", j.child}})
      if (link.empty()) {
        s.problems.push_back(
            {Kind::missing_link, jointElement(j.name), std::string("has no <") + role + " link=\"...\">"});
        ok = false;
      } else if (!s.link_lines.count(link)) {
        s.problems.push_back(
            {Kind::missing_link, jointElement(j.name), std::string(role) + " link '" + link + "' is not defined"});
        ok = false;
      }
    if (!ok) continue;
    if (t.parent_of.count(j.child)) {
      s.problems.push_back({Kind::multiple_parents, linkElement(j.child),
                            "is the child of joint '" + j.name + "' and of another joint (a link has one parent)",
                            j.line});
      continue;
    }
    t.parent_of[j.child] = j.parent;
    t.children[j.parent].push_back(j.child);
  }
  return t;
}

// Roots, and the size of each root's tree: the largest is the robot, the others are the culprits.
void checkRoots(const Definitions& d, const Tree& t, UrdfStructure& s) {
  std::vector<std::pair<std::string, std::size_t>> roots;
  std::set<std::string> reached;
  for (const auto& link : d.links) {
    if (t.parent_of.count(link.first)) continue;
    std::size_t size = 0;
    std::vector<std::string> stack{link.first};
    while (!stack.empty()) {
      const std::string l = stack.back();
      stack.pop_back();
      if (!reached.insert(l).second) continue;
      ++size;
      const auto c = t.children.find(l);
      if (c != t.children.end()) stack.insert(stack.end(), c->second.begin(), c->second.end());
    }
    roots.emplace_back(link.first, size);
  }
  if (roots.size() < 2) return;
  const auto main =
      std::max_element(roots.begin(), roots.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
  for (const auto& r : roots)
    if (&r != &*main)
      s.problems.push_back({Kind::multiple_roots, linkElement(r.first),
                            "has no parent joint: a second root beside '" + main->first + "' (" +
                                std::to_string(r.second) + " link(s) not connected to it)"});
}

// Walks up from each link (document order) to a root, giving each link its depth below it (0 for a
// root): a walk that comes back to a link of its own is a cycle; a link deeper than kMaxTreeDepth is
// refused (KDL::Tree copies itself recursively), once. Stops at the first cycle, so that a tree too deep
// early in the document does not hide a cycle later (the validator reports both).
void checkCyclesAndDepth(const Definitions& d, const Tree& t, UrdfStructure& s) {
  const auto problem = [&s](Kind kind, const std::string& link, const std::string& message) {
    const auto line = s.link_lines.find(link);
    s.problems.push_back({kind, linkElement(link), message, line == s.link_lines.end() ? 0 : line->second});
  };
  std::map<std::string, long> depth;  // -1: on the current walk
  bool too_deep = false;
  for (const auto& link : d.links) {
    std::vector<std::string> walk;  // `link` and the links above it whose depth is not known yet, upwards
    std::string l = link.first;
    long base = 0;  // the depth of the link where the walk ends
    while (true) {
      const auto known = depth.find(l);
      if (known != depth.end()) {
        if (known->second < 0) return problem(Kind::cycle, l, "is on a cycle of joints: no root leads to it");
        base = known->second;
        break;
      }
      const auto up = t.parent_of.find(l);
      if (up == t.parent_of.end()) {  // a root
        depth[l] = 0;
        break;
      }
      depth[l] = -1;
      walk.push_back(l);
      l = up->second;
    }
    for (auto it = walk.rbegin(); it != walk.rend(); ++it) {
      depth[*it] = ++base;
      if (static_cast<std::size_t>(base) > RobotModel::kMaxTreeDepth && !too_deep) {
        too_deep = true;
        problem(Kind::too_deep, *it,
                "the tree is more than " + std::to_string(RobotModel::kMaxTreeDepth) +
                    " links deep (kuka_kdl refuses deeper trees: KDL copies a tree recursively)");
      }
    }
  }
}

}  // namespace

const char* toString(StructureProblem::Kind kind) noexcept {
  switch (kind) {
    case Kind::duplicate_name:
      return "duplicate_name";
    case Kind::missing_link:
      return "missing_link";
    case Kind::multiple_parents:
      return "multiple_parents";
    case Kind::multiple_roots:
      return "multiple_roots";
    case Kind::cycle:
      return "cycle";
    case Kind::too_deep:
      return "too_deep";
  }
  return "unknown";
}

UrdfStructure checkStructure(const std::string& xml, const AttributeVisitor& visit) {
  UrdfStructure s;
  detail::countXmlParse();
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS) {
    s.xml_error = "not well-formed XML at line " + std::to_string(doc.ErrorLineNum()) + ": " + doc.ErrorStr();
    s.xml_error_line = doc.ErrorLineNum();
    return s;
  }
  const tinyxml2::XMLElement* robot = doc.RootElement();
  if (!robot || std::strcmp(robot->Name(), "robot") != 0) {
    s.xml_error = "the document element is not <robot>";
    s.xml_error_line = robot ? robot->GetLineNum() : 0;
    return s;
  }
  s.well_formed = true;
  if (visit) visitDocument(*robot, visit);
  const Definitions d = collectDefinitions(*robot, s);
  const Tree t = buildTree(d, s);
  if (d.links.empty()) return s;  // urdfdom says "no links"
  checkRoots(d, t, s);
  checkCyclesAndDepth(d, t, s);
  return s;
}

}  // namespace kuka_kdl::model
