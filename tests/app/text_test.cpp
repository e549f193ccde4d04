// SPDX-License-Identifier: MIT
/// rotviz/text: UTF-8 decoding, repair and cutting, terminal escaping, XML escaping.
#include <gtest/gtest.h>

#include <string>

#include "rotviz/text/percent.hpp"
#include "rotviz/text/utf8.hpp"
#include "rotviz/text/xml.hpp"

namespace rotviz::text {
namespace {

TEST(Percent, KeepsUnreservedAndTheGivenCharactersAndEncodesEveryOtherByte) {
  EXPECT_EQ(text::percent_encoded("aZ09-_.~"), "aZ09-_.~");
  EXPECT_EQ(text::percent_encoded("a b/#?"), "a%20b%2F%23%3F");
  EXPECT_EQ(text::percent_encoded("a b/#?", "/ "), "a b/%23%3F");
  EXPECT_EQ(text::percent_encoded("φ"), "%CF%86");
  EXPECT_EQ(text::percent_encoded(std::string_view("\0", 1), std::string_view("\0", 1)), "%00");
}

TEST(Utf8, DecodesWellFormedText) {
  EXPECT_EQ(decode_utf8("aφ₀𝜔"), std::u32string(U"aφ₀𝜔"));
  EXPECT_TRUE(is_valid_utf8("aφ₀𝜔 \xEF\xBF\xBD"));  // U+FFFD itself is valid text
}

TEST(Utf8, EveryBadByteIsOneReplacementAndDecodingAlwaysAdvances) {
  EXPECT_EQ(decode_utf8("a\xff"), std::u32string(U"a\uFFFD"));
  EXPECT_EQ(decode_utf8("\xC3"), std::u32string(U"\uFFFD"));              // truncated
  EXPECT_EQ(decode_utf8("\xC0\xAF"), std::u32string(U"\uFFFD\uFFFD"));    // overlong '/'
  EXPECT_EQ(decode_utf8("\xED\xA0\x80"), std::u32string(U"\uFFFD\uFFFD\uFFFD"));  // a surrogate
  EXPECT_EQ(decode_utf8("\xF4\x90\x80\x80"), std::u32string(U"\uFFFD\uFFFD\uFFFD\uFFFD"));  // above U+10FFFF
  EXPECT_EQ(decode_utf8("\xE2\x82x"), std::u32string(U"\uFFFD\uFFFDx"));  // a continuation missing
  for (const char* bad : {"\xff", "\xC3", "\xC0\xAF", "\xED\xA0\x80", "\x80"}) EXPECT_FALSE(is_valid_utf8(bad)) << bad;
}

TEST(Utf8, RepairsAndCutsAtCodePoints) {
  EXPECT_EQ(valid_utf8("bad\xff\xfe.png"), "bad\uFFFD\uFFFD.png");
  EXPECT_EQ(valid_utf8("φ"), "φ");
  EXPECT_EQ(cut_utf8("aφb", 2), "a");  // never half of φ
  EXPECT_EQ(cut_utf8("aφb", 3), "aφ");
  std::string out;
  append_utf8(out, 0xD800);
  EXPECT_EQ(out, "\uFFFD");
}

TEST(Utf8, ACutNeverEndsInsideACodePointAndBacksUpAtMostThreeBytes) {
  EXPECT_EQ(cut_utf8("a𝜔b", 2), "a");  // inside the four bytes of 𝜔, at each of them
  EXPECT_EQ(cut_utf8("a𝜔b", 4), "a");
  EXPECT_EQ(cut_utf8("a𝜔b", 5), "a𝜔");
  EXPECT_EQ(cut_utf8("\x80\x80\x80\x80\x80\x80", 5), "\x80\x80\x80\x80\x80");  // not UTF-8: cut where asked
  EXPECT_EQ(cut_utf8("ab", 0), "");
}

TEST(Utf8, ShortenedKeepsShortTextAndCutsLongTextAtACodePointWithItsLength) {
  EXPECT_EQ(shortened("φφφ", 6, 2), "φφφ");
  EXPECT_EQ(shortened("φφφφ", 6, 3), "φ… (8 bytes)");  // never half of the second φ
  const std::string long_greek(300, 'x');
  EXPECT_EQ(shortened(long_greek, 200, 160), std::string(160, 'x') + "… (300 bytes)");
  std::string phis;
  for (int i = 0; i < 100; ++i) phis += "φ";
  const std::string cut = shortened(phis, 120, 101);
  EXPECT_EQ(cut, phis.substr(0, 100) + "… (200 bytes)");
  EXPECT_TRUE(is_valid_utf8(cut));
}

TEST(Utf8, PrintableShowsEveryControlCharacterEscaped) {
  EXPECT_EQ(printable("\x1b]0;owned\x07\x1b[2J"), "\\x1b]0;owned\\x07\\x1b[2J");
  EXPECT_EQ(printable("a\nb\tc\rd\x7f"), "a\\nb\\tc\\rd\\x7f");
  EXPECT_EQ(printable("a\nb\tc", true), "a\nb\tc");
  EXPECT_EQ(printable("\xC2\x9B" "2J"), "\\x9b2J");  // C1 CSI
  EXPECT_EQ(printable("φ\xff"), "φ\uFFFD");
}

TEST(Xml, EscapesSpecialsAndAlwaysGivesCharactersXmlCanHold) {
  EXPECT_EQ(xml_escape("<a href=\"x\">&'</a>"), "&lt;a href=&quot;x&quot;&gt;&amp;&apos;&lt;/a&gt;");
  EXPECT_EQ(xml_escape("a\x01" "b\tc\n"), "a\uFFFDb\tc\n");
  EXPECT_EQ(xml_escape("bad\xff.png"), "bad\uFFFD.png");
  EXPECT_EQ(xml_escape("\xEF\xBF\xBE"), "\uFFFD");  // U+FFFE is not an XML character
}

}  // namespace
}  // namespace rotviz::text
