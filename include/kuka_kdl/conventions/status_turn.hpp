/// \file
/// \brief KUKA Status (S) and Turn (T) of an axis configuration (docs/kuka_data.md §3).
#pragma once

#include <cstdint>

namespace kuka_kdl::conventions {

/// \brief Turn T: bit i is set when axis A(i+1) is negative (q[i] < 0), for 6 axes.
inline std::uint8_t kukaTurn(const double* q) noexcept {
  unsigned t = 0;
  for (unsigned i = 0; i < 6; ++i) t |= static_cast<unsigned>(q[i] < 0) << i;
  return static_cast<std::uint8_t>(t);
}

/// \brief Status S from its three conditions: bit 0 when the wrist centre has negative x in the A1
///        coordinate system (overhead), bit 1 when A3 ≥ its stretched angle φ (φ = atan2(−a2, c3) on
///        KUKA arms, the A3 value that puts the wrist centre on the A2–A3 line), bit 2 when A5 < 0.
inline std::uint8_t kukaStatus(bool overhead, bool a3_at_or_above_stretched, bool a5_negative) noexcept {
  return static_cast<std::uint8_t>(static_cast<unsigned>(overhead) |
                                   static_cast<unsigned>(a3_at_or_above_stretched) << 1 |
                                   static_cast<unsigned>(a5_negative) << 2);
}

}  // namespace kuka_kdl::conventions
