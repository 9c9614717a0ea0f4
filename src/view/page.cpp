// The page: the template with three.js, OrbitControls, the scene, the meshes and the viewer inlined.
#include <kuka_kdl/view/cell_view.hpp>

#include "viewer_assets.hpp"

#include <stdexcept>

namespace kuka_kdl::view {

namespace {

// Script text made safe inside <script>...</script>: "</" never closes the element early ("<\/" means
// the same in JavaScript strings, regular expressions and JSON).
std::string scriptSafe(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    out += text[i];
    if (text[i] == '<' && i + 1 < text.size() && text[i + 1] == '/') out += '\\';
  }
  return out;
}

std::string htmlEscape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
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

// The JSON text of a string (the base64 alphabet and mesh names need little: quotes, backslashes and
// control characters escaped).
std::string jsonString(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      static const char* const hex = "0123456789abcdef";
      out += "\\u00";
      out += hex[(c >> 4) & 15];
      out += hex[c & 15];
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string meshesScript(const PageInputs& in) {
  std::string s = "window.KUKA_MESHES = {";
  bool first = true;
  for (const auto& [name, file] : in.meshes) {
    if (file.bytes.empty() || (file.format != "stl" && file.format != "dae")) continue;
    s += (first ? "" : ",") + jsonString(name) + ":\"" + base64(file.bytes) + "\"";
    first = false;
  }
  return s + "};";
}

void fill(std::string& page, const std::string& slot, const std::string& text) {
  const std::size_t at = page.find(slot);
  if (at == std::string::npos) throw std::logic_error("view: the page template has no " + slot);
  page.replace(at, slot.size(), text);
}

}  // namespace

std::string buildPage(const PageInputs& in) {
  if (in.three_js.empty()) throw std::invalid_argument("view: the page needs three.js (three.min.js)");
  if (in.orbit_controls_js.empty()) throw std::invalid_argument("view: the page needs three.js' OrbitControls.js");
  const std::string scene = sceneJson(in);
  std::string page = detail::viewerHtml();
  // Filled from the last slot to the first, so that no inlined text is searched for a slot.
  fill(page, "/*KUKA_KDL:VIEWER*/", scriptSafe(detail::viewerJs()));
  fill(page, "/*KUKA_KDL:MESHES*/", scriptSafe(meshesScript(in)));
  fill(page, "/*KUKA_KDL:SCENE*/", "window.KUKA_SCENE = " + scriptSafe(scene) + ";");
  fill(page, "/*KUKA_KDL:COLLADA*/", scriptSafe(in.collada_loader_js));
  fill(page, "/*KUKA_KDL:ORBIT*/", scriptSafe(in.orbit_controls_js));
  fill(page, "/*KUKA_KDL:THREE*/", scriptSafe(in.three_js));
  fill(page, "{{KUKA_KDL:TITLE}}", htmlEscape(in.title.empty() ? "kuka-kdl view: " + in.model->name() : in.title));
  return page;
}

}  // namespace kuka_kdl::view
