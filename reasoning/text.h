// Numbers and text as the project prints them: every message, report and
// file that shows a number or a user's text formats it here.
//
// The numbers are printf's conversions in the C locale (a '.' for the
// decimal point), so a format string of C and its function here give the
// same characters: fixed(v, 4) is "%.4f", significant(v, 6) is "%.6g" (and
// "%g"). NaN and infinities print as printf prints them: "nan", "-inf".
#pragma once

#include <string>

namespace pegaso {

// `text` for a one-line message: in double quotes, quotes and backslashes
// escaped, line breaks as \n, other control characters as \xNN.
std::string quoted(const std::string& text);
// `text` for XML element content and quoted attribute values: &, <, >, "
// and ' as entities, tab, newline and carriage return as character
// references (kept through attribute normalisation), and the other C0
// controls, which XML 1.0 cannot hold, as U+FFFD. Other bytes pass as they
// are: UTF-8 stays UTF-8.
std::string escapeXml(const std::string& text);

// `v` with `decimals` digits after the point, rounded to nearest (ties to
// even on the exact binary value), as "%.*f": fixed(0.125, 2) is "0.12",
// fixed(-0.001, 2) is "-0.00", fixed(2.5, 0) is "2".
std::string fixed(double v, int decimals);
// fixed(v, decimals) with its sign always, as "%+.*f": "+1.50", "-0.25".
std::string signedFixed(double v, int decimals);
// `v` with at most `digits` significant digits and no trailing zeros, in
// exponent form when the exponent is below -4 or at least `digits`, as
// "%.*g": significant(0.1 + 0.2, 6) is "0.3", significant(1234567, 6) is
// "1.23457e+06".
std::string significant(double v, int digits);
// The shortest text that reads back to the same double, as std::to_chars:
// "0.2", "-9.81", "1e+100".
std::string shortest(double v);

// `n` in decimal, zero-padded on the left to `width` characters (the sign
// among them), as "%0*lld": padded(7, 2) is "07", padded(123, 2) is "123".
std::string padded(long long n, int width);
// `n` and a noun that takes an "s" but for one: counted(1, "task") is
// "1 task", counted(0, "state") is "0 states".
std::string counted(long long n, const std::string& noun);
// `n` in lowercase hexadecimal, zero-padded on the left to `width`
// characters, as "%0*llx": hex(255, 4) is "00ff".
std::string hex(unsigned long long n, int width);
// `text` with blanks before it (rightAligned) or after it (leftAligned) up
// to `width` characters, as "%*s" and "%-*s"; a longer text stays whole.
std::string rightAligned(const std::string& text, int width);
std::string leftAligned(const std::string& text, int width);

}  // namespace pegaso
