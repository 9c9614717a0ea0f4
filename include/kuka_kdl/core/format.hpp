/// \file
/// \brief Locale-independent number text, the one home of the project's formatters (kuka_kdl::core).
///        Every message, report, CSV, JSON-adjacent text and file the library or the CLI writes uses these.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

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

/// The fewest decimals, from \p at_least up to 9, with which fixedNoNegativeZero() writes \p a and \p b
/// differently (9 when even those agree): a value and the limit it exceeds, in one message, never both "190.2".
int distinctDecimals(double a, double b, int at_least = 1);

/// How printableText() treats line breaks.
enum class Lines {
  kept,     ///< newline and tab kept (a report, a message of several lines)
  escaped,  ///< newline and tab escaped too (a name, a title, a KRL comment: one line whatever it holds)
};

/// Appends \p text to \p out made safe for a terminal or a text file: valid UTF-8 kept; control
/// characters (C0 except those \p lines keeps, DEL, C1) and bytes that are not UTF-8 written as \xHH, so
/// that no name from a file can move the cursor, retitle or clear a terminal or forge a line. With
/// \p complete false, an incomplete UTF-8 sequence at the very end is left unconsumed (a stream that
/// continues). \returns the number of bytes of \p text consumed.
std::size_t appendPrintable(std::string& out, std::string_view text, Lines lines, bool complete = true);

/// appendPrintable() of the whole of \p text into a new string.
std::string printableText(std::string_view text, Lines lines = Lines::escaped);

/// At most \p max_bytes of \p text, made printable (Lines::kept), then "... (N more bytes)" if it was
/// longer: user text quoted in a message.
std::string shownText(std::string_view text, std::size_t max_bytes);

/// \p text with &, <, > and " written as XML/HTML entities: safe as element text and as a double-quoted
/// attribute value (the page's HTML, SRDF files).
std::string markupEscaped(std::string_view text);

/// \brief A number as the CLI's arguments and the batch files take it: \p text without its surrounding
///        spaces read by strtod, whole, no hex, nan or inf, finite (a subnormal or an underflow to zero is
///        a number: "+1", "1e-400").
/// \returns the value, or std::nullopt with \p problem set to the reason with the text quoted, e.g.
///          "'abc' is not a finite number" or "'1e999' is out of range (beyond 1.8e308)".
std::optional<double> finiteNumber(std::string_view text, std::string& problem);

}  // namespace kuka_kdl::core
