/// \file
/// \brief KUKA Status (S) and Turn (T) of an axis configuration (kuka-data.md §3).
#pragma once

#include <cstdint>

namespace kuka_kdl {

/// \brief Turn T: bit i is set when axis A(i+1) is negative (q[i] < 0), for 6 axes.
std::uint8_t kukaTurn(const double* q) noexcept;

/// \brief Status S from its three conditions: bit 0 when the wrist centre has negative x in the A1
///        coordinate system (overhead), bit 1 when A3 ≥ its stretched angle φ (φ = atan2(−a2, c3) on
///        KUKA arms, the A3 value that puts the wrist centre on the A2–A3 line), bit 2 when A5 < 0.
std::uint8_t kukaStatus(bool overhead, bool a3_at_or_above_stretched, bool a5_negative) noexcept;

}  // namespace kuka_kdl
