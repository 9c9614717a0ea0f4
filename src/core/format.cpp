#include <kuka_kdl/core/format.hpp>

#include <cmath>
#include <cstdio>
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

}  // namespace kuka_kdl::core
