#include <kuka_kdl/conventions/status_turn.hpp>

namespace kuka_kdl {

std::uint8_t kukaTurn(const double* q) noexcept {
  std::uint8_t t = 0;
  for (int i = 0; i < 6; ++i)
    if (q[i] < 0) t = static_cast<std::uint8_t>(t | (1u << i));
  return t;
}

std::uint8_t kukaStatus(bool overhead, bool a3_at_or_above_stretched, bool a5_negative) noexcept {
  return static_cast<std::uint8_t>((overhead ? 1u : 0u) | (a3_at_or_above_stretched ? 2u : 0u) |
                                   (a5_negative ? 4u : 0u));
}

}  // namespace kuka_kdl
