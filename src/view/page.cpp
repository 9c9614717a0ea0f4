// The page: the template with three.js, OrbitControls, the scene, the meshes and the viewer inlined.
#include <kuka_kdl/core/format.hpp>
#include <kuka_kdl/view/cell_view.hpp>

#include "viewer_assets.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <map>
#include <stdexcept>

namespace kuka_kdl::view {

namespace {

// JSON text made safe inside <script>...</script>: every '<' written as \u003c (so no "<!--", "<script"
// or "</script" can occur, whatever the data), U+2028 and U+2029 as \u2028, \u2029 (line terminators
// in older JavaScript). Outside strings JSON has none of these characters, so the text means the same.
std::string jsonScriptSafe(const std::string& json) {
  std::string out;
  out.reserve(json.size() + json.size() / 64);
  for (std::size_t i = 0; i < json.size(); ++i) {
    const char c = json[i];
    if (c == '<') {
      out += "\\u003c";
    } else if (c == '\xE2' && i + 2 < json.size() && json[i + 1] == '\x80' &&
               (json[i + 2] == '\xA8' || json[i + 2] == '\xA9')) {
      out += json[i + 2] == '\xA8' ? "\\u2028" : "\\u2029";
      i += 2;
    } else {
      out += c;
    }
  }
  return out;
}

bool hasAt(const std::string& text, std::size_t i, const char* word) {
  for (std::size_t k = 0; word[k] != '\0'; ++k)
    if (i + k >= text.size() || std::tolower(static_cast<unsigned char>(text[i + k])) != word[k]) return false;
  return true;
}

// Script code (three.js, the viewer) inlined in <script>...</script>: "</" written as "<\/" (the same in
// JavaScript strings, regular expressions and comments), and code with "<!--" or "<script" (which would
// switch the HTML parser into the script's escaped states, where "</script>" no longer ends it) refused.
std::string codeScriptSafe(const std::string& code, const char* what) {
  std::string out;
  out.reserve(code.size());
  for (std::size_t i = 0; i < code.size(); ++i) {
    if (hasAt(code, i, "<!--") || hasAt(code, i, "<script"))
      throw std::invalid_argument(std::string("view: ") + what + " holds '" +
                                  code.substr(i, code[i + 1] == '!' ? 4 : 7) +
                                  "', which cannot be inlined in the page");
    out += code[i];
    if (code[i] == '<' && i + 1 < code.size() && code[i + 1] == '/') out += '\\';
  }
  return out;
}

std::string base64(const std::string& bytes) {
  static const char* const digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const auto at = [&](std::size_t k) { return k < bytes.size() ? static_cast<unsigned char>(bytes[k]) : 0u; };
    const unsigned v = at(i) << 16 | at(i + 1) << 8 | at(i + 2);
    out += digits[v >> 18 & 63];
    out += digits[v >> 12 & 63];
    out += i + 1 < bytes.size() ? digits[v >> 6 & 63] : '=';
    out += i + 2 < bytes.size() ? digits[v & 63] : '=';
  }
  return out;
}

using Json = nlohmann::json;

std::string jsonText(const Json& j) {
  return j.dump(-1, ' ', false, Json::error_handler_t::replace);
}

// window.KUKA_MESH_DATA: each embedded file once (base64); window.KUKA_MESHES: every mesh name drawn from
// a file to the index of its data, so that many spellings of one file share one copy.
std::string meshesScript(const PageInputs& in) {
  std::string data = "window.KUKA_MESH_DATA = [";
  Json names = Json::object();
  std::map<const MeshFile*, std::size_t> index;
  for (const auto& [name, file] : in.meshes) {
    const MeshFile* f = detail::embeddedFile(in, name);
    if (f == nullptr) continue;
    auto [it, added] = index.emplace(f, index.size());
    if (added) data += std::string(it->second == 0 ? "" : ",") + "\"" + base64(f->bytes) + "\"";
    names[name] = it->second;
  }
  return data + "];\nwindow.KUKA_MESHES = " + jsonScriptSafe(jsonText(names)) + ";";
}

void fill(std::string& page, const std::string& slot, const std::string& text) {
  const std::size_t at = page.find(slot);
  if (at == std::string::npos) throw std::logic_error("view: the page template has no " + slot);
  page.replace(at, slot.size(), text);
}

}  // namespace

// A cheap structural check: a binary STL (80-byte header, triangle count, 50 bytes a triangle, the
// size exact), an ASCII STL ("solid" first, facets with vertices) or XML whose root element is COLLADA.
std::string meshProblem(const std::string& format, const std::string& bytes) {
  if (format == "stl") {
    if (bytes.size() >= 84) {
      std::uint32_t n = 0;
      for (int k = 3; k >= 0; --k) n = n << 8 | static_cast<unsigned char>(bytes[80 + static_cast<std::size_t>(k)]);
      if (bytes.size() == 84 + 50 * static_cast<std::uint64_t>(n)) return "";
    }
    const std::size_t start = bytes.find_first_not_of(" \t\r\n");
    if (start != std::string::npos && bytes.compare(start, 5, "solid") == 0 &&
        bytes.find("facet") != std::string::npos && bytes.find("vertex") != std::string::npos)
      return "";
    return "is not an STL file (neither a binary STL of the size its triangle count gives nor an ASCII STL with "
           "facets)";
  }
  if (format == "dae") {
    std::size_t i = bytes.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
    for (;;) {  // the prolog: the XML declaration, processing instructions, comments, a doctype
      i = std::min(bytes.size(), bytes.find_first_not_of(" \t\r\n", i));
      const char* close = hasAt(bytes, i, "<?")     ? "?>"
                          : hasAt(bytes, i, "<!--") ? "-->"
                          : hasAt(bytes, i, "<!")   ? ">"
                                                    : nullptr;
      if (close == nullptr) break;
      const std::size_t end = bytes.find(close, i + 2);
      i = end == std::string::npos ? bytes.size() : end + std::strlen(close);
    }
    const std::size_t last = bytes.find_last_not_of(" \t\r\n");
    const bool root = bytes.compare(i, 8, "<COLLADA") == 0 && i + 8 < bytes.size() &&
                      std::strchr(" \t\r\n>", bytes[i + 8]) != nullptr;
    if (root && last != std::string::npos && last >= 9 && bytes.compare(last - 9, 10, "</COLLADA>") == 0) return "";
    return "is not a COLLADA file (XML whose root element is COLLADA)";
  }
  return "is a ." + format + " file: only STL and DAE are drawn";
}

namespace detail {

const MeshFile* embeddedFile(const PageInputs& in, const std::string& name) {
  const auto it = in.meshes.find(name);
  if (it == in.meshes.end()) return nullptr;
  const MeshFile* f = &it->second;
  if (!f->same_as.empty()) {
    const auto target = in.meshes.find(f->same_as);
    if (target == in.meshes.end() || !target->second.same_as.empty()) return nullptr;
    f = &target->second;
  }
  return !f->bytes.empty() && meshProblem(f->format, f->bytes).empty() ? f : nullptr;
}

}  // namespace detail

std::string buildPage(const PageInputs& in) {
  if (in.three_js.empty()) throw std::invalid_argument("view: the page needs three.js (three.min.js)");
  if (in.orbit_controls_js.empty()) throw std::invalid_argument("view: the page needs three.js' OrbitControls.js");
  const std::string scene = sceneJson(in);
  std::string page = detail::viewerHtml();
  // Filled from the last slot to the first, so that no inlined text is searched for a slot.
  fill(page, "/*KUKA_KDL:VIEWER*/", codeScriptSafe(detail::viewerJs(), "the viewer script"));
  fill(page, "/*KUKA_KDL:MESHES*/", meshesScript(in));
  fill(page, "/*KUKA_KDL:SCENE*/", "window.KUKA_SCENE = " + jsonScriptSafe(scene) + ";");
  fill(page, "/*KUKA_KDL:COLLADA*/", codeScriptSafe(in.collada_loader_js, "ColladaLoader.js"));
  fill(page, "/*KUKA_KDL:ORBIT*/", codeScriptSafe(in.orbit_controls_js, "OrbitControls.js"));
  fill(page, "/*KUKA_KDL:THREE*/", codeScriptSafe(in.three_js, "three.js"));
  fill(page, "{{KUKA_KDL:TITLE}}",
       core::markupEscaped(in.title.empty() ? "kuka-kdl view: " + in.model->name() : in.title));
  return page;
}

}  // namespace kuka_kdl::view
