#include <kuka_kdl/core/format.hpp>

#include <cmath>
#include <cstdio>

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

}  // namespace kuka_kdl::core
