#include <kuka_kdl/core/format.hpp>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string_view>

namespace kuka_kdl::core {

std::string fixed(double v, int decimals) {
  char buf[64];
  if (std::abs(v) < 1e15)
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  else
    std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

int distinctDecimals(double a, double b, int at_least) {
  int d = at_least;
  while (d < 9 && fixedNoNegativeZero(a, d) == fixedNoNegativeZero(b, d)) ++d;
  return d;
}

std::string fixedNoNegativeZero(double v, int decimals) {
  std::string s = fixed(v, decimals);
  if (s.size() > 1 && s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

std::string general(double v, int significant) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", significant, v == 0 ? 0.0 : v);
  return buf;
}

namespace {

// The length of the valid UTF-8 sequence starting at text[i] (lead byte, continuation bytes, no
// overlong form, no surrogate, at most U+10FFFF, no C1 control), 0 if there is none, or -1 if the bytes
// so far could start one but the text ends first.
int utf8Length(std::string_view text, std::size_t i) {
  const auto at = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char c = at(i);
  const std::size_t len = c >= 0xC2 && c <= 0xDF ? 2 : c >= 0xE0 && c <= 0xEF ? 3 : c >= 0xF0 && c <= 0xF4 ? 4 : 0;
  if (len == 0) return 0;
  for (std::size_t k = 1; k < len; ++k) {
    if (i + k >= text.size()) return -1;
    if ((at(i + k) & 0xC0) != 0x80) return 0;
  }
  const unsigned char c1 = at(i + 1);
  if ((c == 0xE0 && c1 < 0xA0) || (c == 0xED && c1 >= 0xA0) || (c == 0xF0 && c1 < 0x90) || (c == 0xF4 && c1 >= 0x90))
    return 0;
  if (c == 0xC2 && c1 < 0xA0) return 0;  // U+0080..U+009F: the C1 controls
  return static_cast<int>(len);
}

void appendHex(std::string& out, unsigned char c) {
  static const char* const digits = "0123456789ABCDEF";
  out += "\\x";
  out += digits[c >> 4];
  out += digits[c & 15];
}

}  // namespace

std::size_t appendPrintable(std::string& out, std::string_view text, Lines lines, bool complete) {
  std::size_t i = 0;
  while (i < text.size()) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c < 0x80) {
      const bool kept = c >= 0x20 ? c != 0x7f : lines == Lines::kept && (c == '\n' || c == '\t');
      if (kept)
        out += static_cast<char>(c);
      else
        appendHex(out, c);
      ++i;
      continue;
    }
    const int len = utf8Length(text, i);
    if (len < 0 && !complete) break;  // the rest of the sequence comes with the next piece
    if (len <= 0) {
      appendHex(out, c);
      ++i;
      continue;
    }
    out.append(text, i, static_cast<std::size_t>(len));
    i += static_cast<std::size_t>(len);
  }
  return i;
}

std::string printableText(std::string_view text, Lines lines) {
  std::string out;
  appendPrintable(out, text, lines);
  return out;
}

std::string shownText(std::string_view text, std::size_t max_bytes) {
  std::string out;
  appendPrintable(out, text.substr(0, max_bytes), Lines::kept);
  if (text.size() > max_bytes) out += "... (" + std::to_string(text.size() - max_bytes) + " more bytes)";
  return out;
}

std::optional<double> finiteNumber(std::string_view text, std::string& problem) {
  const std::size_t b = text.find_first_not_of(' '), e = text.find_last_not_of(' ');
  const std::string item(b == std::string_view::npos ? std::string_view() : text.substr(b, e - b + 1));
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(item.c_str(), &end);
  const bool hex_or_word = item.find_first_of("xXnNiI") != std::string::npos;  // 0x1p3, nan, inf
  if (item.empty() || end != item.c_str() + item.size() || hex_or_word) {
    problem = "'" + shownText(item, 40) + "' is not a finite number";
    return std::nullopt;
  }
  if (errno == ERANGE && std::abs(v) > 1) {
    problem = "'" + shownText(item, 40) + "' is out of range (beyond 1.8e308)";
    return std::nullopt;
  }
  return v;  // an underflow (ERANGE, |v| < DBL_MIN) is a subnormal number or zero: a number
}

std::string markupEscaped(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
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

}  // namespace kuka_kdl::core
