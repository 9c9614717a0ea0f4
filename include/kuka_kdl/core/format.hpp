/// \file
/// \brief Locale-independent number text, the one home of the project's formatters (kuka_kdl::core).
///        Every message, report, CSV, JSON-adjacent text and file the library or the CLI writes uses these.
#pragma once

#include <string>

namespace kuka_kdl::core {

/// \p v with \p decimals digits after the point ("%.*f"). Beyond 1e15 in magnitude, and NaN or Inf, with
/// 6 significant digits ("%.6g": 1e+300, never a 300-digit number). Keeps the sign of a value that rounds
/// to zero ("-0.000"); see fixedNoNegativeZero.
std::string fixed(double v, int decimals);

/// As fixed(), with a value that rounds to zero written without its sign ("0.000", never "-0.000"):
/// for text people read (KRL files, the CLI's tables).
std::string fixedNoNegativeZero(double v, int decimals);

/// \p v with \p significant significant digits ("%.*g"); −0 written as "0".
std::string general(double v, int significant = 6);

}  // namespace kuka_kdl::core
