// core::appendPrintable / printableText: what every text output of the library and the CLI passes its
// names through (KRL comments, summary.txt, the CLI's stdout filter). Known cases, and a seeded property
// over random bytes cut into random pieces (a stream): the same text as in one piece, and valid UTF-8
// (checked by nlohmann::json's own UTF-8 validation) without a control character.
#include "support/test_support.hpp"

#include <kuka_kdl/core/format.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <random>

namespace kuka_kdl {
namespace {

using core::Lines;
using core::printableText;

TEST(PrintableText, EscapesControlsAndInvalidBytesKeepsUtf8) {
  EXPECT_EQ(printableText("Grüße, 日本 🤖 ok"), "Grüße, 日本 🤖 ok");
  EXPECT_EQ(printableText("\x1b]0;owned\x07\x1b[2J\x08"), "\\x1B]0;owned\\x07\\x1B[2J\\x08");
  EXPECT_EQ(printableText("a\x7f"
                          "b"),
            "a\\x7Fb");
  EXPECT_EQ(printableText("nel \xc2\x85 csi \xc2\x9b"), "nel \\xC2\\x85 csi \\xC2\\x9B");  // C1 controls
  EXPECT_EQ(printableText("\xc0\xaf"), "\\xC0\\xAF");                                      // overlong '/'
  EXPECT_EQ(printableText("\xed\xa0\x80"), "\\xED\\xA0\\x80");                             // a surrogate
  EXPECT_EQ(printableText("\xf4\x90\x80\x80"), "\\xF4\\x90\\x80\\x80");                    // above U+10FFFF
  EXPECT_EQ(printableText("\xe2\x82"), "\\xE2\\x82");                                      // cut short
  EXPECT_EQ(printableText(std::string("a\0b", 3)), "a\\x00b");
  EXPECT_EQ(printableText("one\ntwo\tthree\r"), "one\\x0Atwo\\x09three\\x0D");
  EXPECT_EQ(printableText("one\ntwo\tthree\r", Lines::kept), "one\ntwo\tthree\\x0D");
}

TEST(PrintableText, AStreamInPiecesGivesTheTextOfOnePiece) {
  SCOPED_TRACE(test::seedTrace());
  std::mt19937_64 rng(test::testSeed());
  // Bytes that make every class: ASCII, controls, UTF-8 leads and continuations, bytes never in UTF-8.
  const std::string alphabet = std::string("aZ \n\t\r\x1b\x07\x7f", 9) +
                               "\xc2\x85\xc3\xa9\xe2\x82\xac\xf0\x9f\xa4\x96" + "\xed\xa0\x80\xc0\xff\xfe\xf4\x90";
  const int rounds = test::testSamples(2000);
  for (int k = 0; k < rounds; ++k) {
    std::string text(std::uniform_int_distribution<std::size_t>(0, 64)(rng), ' ');
    for (char& c : text) c = alphabet[std::uniform_int_distribution<std::size_t>(0, alphabet.size() - 1)(rng)];
    for (const Lines lines : {Lines::kept, Lines::escaped}) {
      std::string whole, pieces, carry;
      core::appendPrintable(whole, text, lines);
      for (std::size_t at = 0; at < text.size();) {
        const std::size_t n = std::uniform_int_distribution<std::size_t>(1, 5)(rng);
        carry += text.substr(at, n);
        at += n;
        carry.erase(0, core::appendPrintable(pieces, carry, lines, /*complete=*/false));
        ASSERT_LT(carry.size(), 4u) << "more than an incomplete UTF-8 sequence held back";
      }
      core::appendPrintable(pieces, carry, lines);
      ASSERT_EQ(pieces, whole) << testing::PrintToString(text);
      EXPECT_NO_THROW((void)nlohmann::json(whole).dump()) << "not valid UTF-8: " << testing::PrintToString(text);
      for (const unsigned char c : whole) {
        const bool allowed = c >= 0x20 ? c != 0x7f : lines == Lines::kept && (c == '\n' || c == '\t');
        ASSERT_TRUE(allowed) << "raw byte " << int(c) << " from " << testing::PrintToString(text);
      }
    }
  }
}

}  // namespace
}  // namespace kuka_kdl
