#include <kuka_kdl/mass/urdf_links.hpp>

#include <kuka_kdl/core/format.hpp>

#include <Eigen/Geometry>

#include <cctype>
#include <cmath>
#include <sstream>

namespace kuka_kdl::mass {

namespace {

// The URDF's number text: core::general with 9 significant digits, and a value below 1e-15 in magnitude
// (round-off of a zero) written as "0".
std::string num(double v) {
  return std::abs(v) < 1e-15 ? "0" : core::general(v, 9);
}

std::string triple(const Eigen::Vector3d& v) {
  return num(v.x()) + " " + num(v.y()) + " " + num(v.z());
}

std::string geometry(const Solid& s) {
  switch (s.shape) {
    case Solid::Shape::box:
      return "<box size=\"" + triple(s.size) + "\"/>";
    case Solid::Shape::cylinder:
    case Solid::Shape::tube:  // drawn as its outer cylinder
      return "<cylinder radius=\"" + num(s.radius) + "\" length=\"" + num(s.length) + "\"/>";
    case Solid::Shape::sphere:
      return "<sphere radius=\"" + num(s.radius) + "\"/>";
  }
  return {};
}

std::size_t findLinkStart(const std::string& text, const std::string& name) {
  for (const char q : {'"', '\''}) {
    const std::string needle = std::string("<link name=") + q + name + q;
    std::size_t pos = 0;
    while ((pos = text.find(needle, pos)) != std::string::npos) {
      const char next = text[pos + needle.size()];
      if (next == '>' || next == '/' || std::isspace(static_cast<unsigned char>(next))) return pos;
      pos += needle.size();
    }
  }
  return std::string::npos;
}

}  // namespace

std::string renderLinkElement(const LinkSolids& link, int indent) {
  const std::string& material = link.material;
  const std::string i0(static_cast<std::size_t>(indent), ' ');
  const std::string i1 = i0 + "  ", i2 = i1 + "  ";
  const MassProperties mp = link.massProperties();
  const Eigen::Matrix3d& I = mp.inertia;
  std::ostringstream o;
  o << i0 << "<link name=\"" << link.name << "\">\n";
  o << i1 << "<!-- generated from urdf/solids by kuka-kdl inertia (write mode): edit the solid model, not this -->\n";
  o << i1 << "<inertial>\n";
  o << i2 << "<origin xyz=\"" << triple(mp.com) << "\" rpy=\"0 0 0\"/>\n";
  o << i2 << "<mass value=\"" << num(mp.mass) << "\"/>\n";
  o << i2 << "<inertia ixx=\"" << num(I(0, 0)) << "\" ixy=\"" << num(I(0, 1)) << "\" ixz=\"" << num(I(0, 2))
    << "\" iyy=\"" << num(I(1, 1)) << "\" iyz=\"" << num(I(1, 2)) << "\" izz=\"" << num(I(2, 2)) << "\"/>\n";
  o << i1 << "</inertial>\n";
  for (const char* tag : {"visual", "collision"}) {
    for (const Solid& s : link.solids) {
      if (s.sign < 0) continue;
      o << i1 << "<" << tag << ">\n";
      o << i2 << "<origin xyz=\"" << triple(s.xyz) << "\" rpy=\"" << triple(s.rpy) << "\"/>\n";
      o << i2 << "<geometry>" << geometry(s) << "</geometry>\n";
      if (std::string(tag) == "visual" && !material.empty()) o << i2 << "<material name=\"" << material << "\"/>\n";
      o << i1 << "</" << tag << ">\n";
    }
  }
  o << i0 << "</link>";
  return o.str();
}

LinkRegeneration regenerateLinks(const std::string& urdf_text, const SolidModel& model) {
  LinkRegeneration out;
  out.text = urdf_text;
  for (const LinkSolids& link : model.links) {
    const std::size_t start = findLinkStart(out.text, link.name);
    if (start == std::string::npos)
      throw SolidModelError(model.source + ": link '" + link.name + "' has no <link> element in the URDF",
                            model.source + ": link '" + link.name + "'");
    const std::size_t open_end = out.text.find('>', start);
    if (open_end == std::string::npos)
      throw SolidModelError(model.source + ": link '" + link.name + "': unterminated <link> tag in the URDF",
                            model.source + ": link '" + link.name + "'");
    std::size_t end;
    if (out.text[open_end - 1] == '/') {
      end = open_end + 1;  // <link name="x"/>
    } else {
      const std::size_t close = out.text.find("</link>", open_end);
      if (close == std::string::npos)
        throw SolidModelError(model.source + ": link '" + link.name + "': no </link> in the URDF",
                              model.source + ": link '" + link.name + "'");
      end = close + 7;
    }
    const std::size_t line_start = out.text.rfind('\n', start);
    const int indent = static_cast<int>(start - (line_start == std::string::npos ? 0 : line_start + 1));
    const std::string rendered = renderLinkElement(link, indent);
    // The rendering starts with its own indentation; the URDF text already has it before `start`.
    const std::string replacement = rendered.substr(static_cast<std::size_t>(indent));
    if (out.text.compare(start, end - start, replacement) != 0) out.changed.push_back(link.name);
    out.text.replace(start, end - start, replacement);
  }
  return out;
}

}  // namespace kuka_kdl::mass
