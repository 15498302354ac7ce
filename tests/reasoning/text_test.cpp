// Numbers and text as the project prints them: each function against the
// characters printf or std::to_chars gives, on the values where rounding,
// signs, widths or exponents could go wrong.
#include "reasoning/text.h"

#include <gtest/gtest.h>

#include <limits>
#include <string>

namespace pegaso {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(Text, QuotedEscapesQuotesBackslashesAndControlCharacters) {
  EXPECT_EQ(quoted(""), "\"\"");
  EXPECT_EQ(quoted("p1"), "\"p1\"");
  EXPECT_EQ(quoted("a\"b\\c"), "\"a\\\"b\\\\c\"");
  EXPECT_EQ(quoted("one\ntwo"), "\"one\\ntwo\"");
  EXPECT_EQ(quoted("\t\r\x01\x1f\x7f"), "\"\\x09\\x0d\\x01\\x1f\\x7f\"");
  EXPECT_EQ(quoted(std::string("a\0b", 3)), "\"a\\x00b\"");
  EXPECT_EQ(quoted("caf\xc3\xa9 ~"), "\"caf\xc3\xa9 ~\"");  // UTF-8 and printable ASCII stay
}

TEST(Text, EscapeXmlLeavesNothingXmlCannotReadBack) {
  EXPECT_EQ(escapeXml("p1 caf\xc3\xa9"), "p1 caf\xc3\xa9");
  EXPECT_EQ(escapeXml("<&>\"'"), "&lt;&amp;&gt;&quot;&apos;");
  EXPECT_EQ(escapeXml("a\tb\nc\rd"), "a&#9;b&#10;c&#13;d");
  EXPECT_EQ(escapeXml(std::string("\x01\x1f\0\x7f ", 5)),
            "\xEF\xBF\xBD\xEF\xBF\xBD\xEF\xBF\xBD\x7f ");
}

TEST(Text, FixedRoundsTheBinaryValueToNearestEven) {
  EXPECT_EQ(fixed(0.125, 2), "0.12");  // exact tie: to even
  EXPECT_EQ(fixed(0.375, 2), "0.38");
  EXPECT_EQ(fixed(2.5, 0), "2");
  EXPECT_EQ(fixed(3.5, 0), "4");
  EXPECT_EQ(fixed(1.005, 2), "1.00");  // 1.00499999999999989...
  EXPECT_EQ(fixed(9.9999, 2), "10.00");
  EXPECT_EQ(fixed(0.5, 4), "0.5000");
  EXPECT_EQ(fixed(0.12345, 0), "0");
}

TEST(Text, FixedKeepsTheSignOfNegativesThatRoundToZero) {
  EXPECT_EQ(fixed(-1.25, 1), "-1.2");
  EXPECT_EQ(fixed(-0.001, 2), "-0.00");
  EXPECT_EQ(fixed(-0.0, 1), "-0.0");
}

TEST(Text, FixedWritesLargeNumbersWhole) {
  EXPECT_EQ(fixed(1e20, 1), "100000000000000000000.0");
  const std::string huge = fixed(1e300, 4);
  EXPECT_EQ(huge.size(), 301u + 5u);
  EXPECT_EQ(huge.substr(0, 2), "10");
  EXPECT_EQ(huge.substr(huge.size() - 5), ".0000");
}

TEST(Text, FixedWritesNaNAndInfinitiesAsPrintfDoes) {
  EXPECT_EQ(fixed(kNaN, 2), "nan");
  EXPECT_EQ(fixed(kInf, 4), "inf");
  EXPECT_EQ(fixed(-kInf, 4), "-inf");
}

TEST(Text, SignedFixedAlwaysHasASign) {
  EXPECT_EQ(signedFixed(1.5, 2), "+1.50");
  EXPECT_EQ(signedFixed(-0.25, 2), "-0.25");
  EXPECT_EQ(signedFixed(0.0, 2), "+0.00");
  EXPECT_EQ(signedFixed(-0.001, 2), "-0.00");
  EXPECT_EQ(signedFixed(0.005, 2), "+0.01");  // 0.005000000000000000104...
  EXPECT_EQ(signedFixed(kInf, 2), "+inf");
  EXPECT_EQ(signedFixed(kNaN, 2), "+nan");
}

TEST(Text, SignificantDropsTrailingZeros) {
  EXPECT_EQ(significant(0.1 + 0.2, 6), "0.3");
  EXPECT_EQ(significant(0.1 + 0.2, 9), "0.3");
  EXPECT_EQ(significant(0.1 + 0.2, 17), "0.30000000000000004");
  EXPECT_EQ(significant(-2.5, 3), "-2.5");
  EXPECT_EQ(significant(100, 3), "100");
  EXPECT_EQ(significant(0.0, 6), "0");
  EXPECT_EQ(significant(-0.0, 6), "-0");
}

TEST(Text, SignificantRoundsAndCarries) {
  EXPECT_EQ(significant(0.9999996, 6), "1");
  EXPECT_EQ(significant(123456.5, 6), "123456");  // tie on an exact value: to even
  EXPECT_EQ(significant(0.123456789, 3), "0.123");
}

TEST(Text, SignificantUsesAnExponentOutsideItsDigits) {
  EXPECT_EQ(significant(123456, 6), "123456");
  EXPECT_EQ(significant(1234567, 6), "1.23457e+06");
  EXPECT_EQ(significant(1000, 3), "1e+03");
  EXPECT_EQ(significant(0.0001, 6), "0.0001");
  EXPECT_EQ(significant(0.00001234, 6), "1.234e-05");
  EXPECT_EQ(significant(1e-300, 9), "1e-300");
  EXPECT_EQ(significant(-1.7976931348623157e308, 6), "-1.79769e+308");
}

TEST(Text, SignificantWritesNaNAndInfinitiesAsPrintfDoes) {
  EXPECT_EQ(significant(kNaN, 6), "nan");
  EXPECT_EQ(significant(-kInf, 9), "-inf");
}

TEST(Text, ShortestReadsBackToTheSameDouble) {
  EXPECT_EQ(shortest(0.2), "0.2");
  EXPECT_EQ(shortest(-9.81), "-9.81");
  EXPECT_EQ(shortest(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(shortest(100), "100");
  EXPECT_EQ(shortest(123456789012.0), "123456789012");
  EXPECT_EQ(shortest(1e21), "1e+21");
  EXPECT_EQ(shortest(1e100), "1e+100");
  EXPECT_EQ(shortest(5e-324), "5e-324");
  EXPECT_EQ(shortest(-0.0), "-0");
}

TEST(Text, ShortestFitsTheLongestDouble) {
  EXPECT_EQ(shortest(-2.2250738585072014e-308), "-2.2250738585072014e-308");
  EXPECT_EQ(shortest(-1.7976931348623157e308), "-1.7976931348623157e+308");
}

TEST(Text, ShortestWritesNaNAndInfinities) {
  EXPECT_EQ(shortest(kNaN), "nan");
  EXPECT_EQ(shortest(kInf), "inf");
  EXPECT_EQ(shortest(-kInf), "-inf");
}

TEST(Text, PaddedFillsWithZerosUpToTheWidth) {
  EXPECT_EQ(padded(7, 2), "07");
  EXPECT_EQ(padded(0, 2), "00");
  EXPECT_EQ(padded(10, 2), "10");
  EXPECT_EQ(padded(123, 2), "123");  // longer: whole
  EXPECT_EQ(padded(42, 0), "42");
  EXPECT_EQ(padded(-5, 2), "-5");  // the sign counts in the width
  EXPECT_EQ(padded(-5, 3), "-05");
  EXPECT_EQ(padded(std::numeric_limits<long long>::max(), 2), "9223372036854775807");
  EXPECT_EQ(padded(std::numeric_limits<long long>::min(), 2), "-9223372036854775808");
}

TEST(Text, HexIsLowercaseAndZeroPadded) {
  EXPECT_EQ(hex(255, 4), "00ff");
  EXPECT_EQ(hex(0, 0), "0");
  EXPECT_EQ(hex(1, 16), "0000000000000001");
  EXPECT_EQ(hex(0xcbf29ce484222325ULL, 16), "cbf29ce484222325");
  EXPECT_EQ(hex(0xffffffffffffffffULL, 2), "ffffffffffffffff");
}

TEST(Text, AlignedPadsWithBlanksAndKeepsLongerTextWhole) {
  EXPECT_EQ(rightAligned("7", 3), "  7");
  EXPECT_EQ(rightAligned("1234", 3), "1234");
  EXPECT_EQ(rightAligned("", 2), "  ");
  EXPECT_EQ(rightAligned("x", 0), "x");
  EXPECT_EQ(rightAligned("x", -4), "x");
  EXPECT_EQ(leftAligned("bin", 6), "bin   ");
  EXPECT_EQ(leftAligned("graspable", 4), "graspable");
  EXPECT_EQ(leftAligned("", 1), " ");
}

}  // namespace
}  // namespace pegaso
