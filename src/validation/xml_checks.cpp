// Checks on the URDF text itself: its bytes (encoding, comments), its attributes as the model's one
// structure pass walks them (non-finite numbers), and the findings of that pass's structure problems,
// named by element and line.
#include "checks.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace kuka_kdl::validation::detail {

namespace {

int lineAt(const std::string& xml, std::size_t pos) {
  return 1 + static_cast<int>(std::count(xml.begin(), xml.begin() + static_cast<std::ptrdiff_t>(pos), '\n'));
}

// "--" inside a comment is not well-formed XML (XML 1.0 §2.5): urdfdom and tinyxml2 accept it, but
// strict parsers (libxml2, Python's, so xacro) reject the file.
void checkComments(const std::string& xml, Report& report) {
  std::size_t pos = 0;
  while ((pos = xml.find("<!--", pos)) != std::string::npos) {
    const std::size_t end = xml.find("-->", pos + 4);
    const std::size_t body_end = end == std::string::npos ? xml.size() : end;
    const std::size_t dash = xml.find("--", pos + 4);
    if (dash < body_end) {
      const int line = lineAt(xml, dash);
      report.add("xml.comment_double_hyphen", "line " + std::to_string(line),
                 "'--' inside a comment is not well-formed XML; strict parsers (libxml2, xacro) reject the file", line);
    }
    if (end == std::string::npos) break;
    pos = end + 3;
  }
}

// Attributes that hold names or paths, not numbers.
bool textAttribute(const char* name) {
  for (const char* t : {"name", "link", "filename", "type", "joint", "reference", "version"})
    if (std::strcmp(name, t) == 0) return true;
  return false;
}

// The first whitespace-separated token of \p value that reads as a number but is not finite, or "".
std::string nonFiniteToken(const char* value) {
  const char* p = value;
  while (*p) {
    while (*p && std::isspace(static_cast<unsigned char>(*p))) ++p;
    const char* start = p;
    while (*p && !std::isspace(static_cast<unsigned char>(*p))) ++p;
    if (p == start) break;
    char* end = nullptr;
    const double v = std::strtod(start, &end);
    if (end == p && !std::isfinite(v)) return std::string(start, p);
  }
  return "";
}

}  // namespace

std::size_t firstInvalidUtf8(const std::string& s) {
  const auto* p = reinterpret_cast<const unsigned char*>(s.data());
  const std::size_t n = s.size();
  std::size_t i = 0;
  while (i < n) {
    const unsigned char c = p[i];
    if (c < 0x80) {
      ++i;
      continue;
    }
    std::size_t len = 0;
    unsigned min = 0;
    if ((c & 0xE0) == 0xC0) {
      len = 2;
      min = 0x80;
    } else if ((c & 0xF0) == 0xE0) {
      len = 3;
      min = 0x800;
    } else if ((c & 0xF8) == 0xF0) {
      len = 4;
      min = 0x10000;
    } else {
      return i;
    }
    if (i + len > n) return i;
    unsigned cp = c & (0xFF >> (len + 1));
    for (std::size_t k = 1; k < len; ++k) {
      if ((p[i + k] & 0xC0) != 0x80) return i;
      cp = (cp << 6) | (p[i + k] & 0x3F);
    }
    if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return i;  // overlong, beyond, surrogate
    i += len;
  }
  return std::string::npos;
}

void checkText(const std::string& xml, Report& report) {
  const std::size_t bad = firstInvalidUtf8(xml);
  if (bad != std::string::npos) {
    const int line = lineAt(xml, bad);
    char byte[8];
    std::snprintf(byte, sizeof byte, "0x%02X", static_cast<unsigned>(static_cast<unsigned char>(xml[bad])));
    report.add("xml.encoding", "line " + std::to_string(line),
               std::string("byte ") + byte + " at offset " + std::to_string(bad) +
                   " is not UTF-8 (XML's default encoding; ROS tools need UTF-8 names)",
               line);
  }
  checkComments(xml, report);
}

// NaN or Inf (or an overflowing literal such as 1e999) in any numeric attribute, with the link or joint
// it belongs to.
model::AttributeVisitor nonFiniteScanner(Report& report) {
  return [&report](const model::XmlAttribute& a) {
    if (textAttribute(a.name)) return;
    const std::string token = nonFiniteToken(a.value);
    if (token.empty()) return;
    const std::string tag = "<" + std::string(a.element);
    report.add("xml.non_finite", a.owner.empty() ? tag + ">" : a.owner,
               tag + " " + a.name + "=\"" + a.value + "\">: '" + token + "' is not a finite number", a.line);
  };
}

const char* findingCode(model::StructureProblem::Kind kind) noexcept {
  using Kind = model::StructureProblem::Kind;
  switch (kind) {
    case Kind::duplicate_name:
      return "structure.duplicate_name";
    case Kind::missing_link:
      return "structure.missing_link";
    case Kind::multiple_parents:
      return "structure.multiple_parents";
    case Kind::multiple_roots:
      return "structure.multiple_roots";
    case Kind::cycle:
      return "structure.cycle";
    case Kind::too_deep:
      break;  // the loader refuses the model for it: its load.invalid_value finding says so
  }
  return nullptr;
}

void reportStructure(const model::UrdfStructure& structure, Report& report) {
  if (!structure.well_formed) {
    report.add("load.xml", "", structure.xml_error, structure.xml_error_line);
    return;
  }
  for (const model::StructureProblem& p : structure.problems)
    if (const char* code = findingCode(p.kind)) report.add(code, p.element, p.message, p.line);
}

int lineOf(const model::UrdfStructure& structure, const std::string& element) {
  for (const auto& [prefix, lines] :
       {std::pair<const char*, const std::map<std::string, int>&>{"link '", structure.link_lines},
        {"joint '", structure.joint_lines}}) {
    const std::size_t n = std::strlen(prefix);
    if (element.compare(0, n, prefix) != 0) continue;
    std::size_t end = element.find("' <", n);
    if (end == std::string::npos) end = element.size() >= n + 1 && element.back() == '\'' ? element.size() - 1 : 0;
    if (end < n) return 0;
    const auto it = lines.find(element.substr(n, end - n));
    return it == lines.end() ? 0 : it->second;
  }
  return 0;
}

}  // namespace kuka_kdl::validation::detail
