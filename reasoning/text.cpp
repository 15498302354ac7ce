#include "reasoning/text.h"

#include <charconv>
#include <cstdio>

namespace pegaso {
namespace {

// What snprintf writes for `format` and `args`, however long.
template <class... Args>
std::string printed(const char* format, Args... args) {
  const int n = std::snprintf(nullptr, 0, format, args...);
  if (n <= 0) return {};
  std::string out(static_cast<size_t>(n), '\0');
  std::snprintf(out.data(), out.size() + 1, format, args...);
  return out;
}

std::string blanks(const std::string& text, int width) {
  const size_t w = width > 0 ? static_cast<size_t>(width) : 0;
  return std::string(text.size() < w ? w - text.size() : 0, ' ');
}

}  // namespace

std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (unsigned char c : text) {
    if (c == '\n') {
      out += "\\n";
    } else if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20 || c == 0x7f) {
      out += "\\x" + hex(c, 2);
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

std::string escapeXml(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      case '\t':
        out += "&#9;";
        break;
      case '\n':
        out += "&#10;";
        break;
      case '\r':
        out += "&#13;";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20)
          out += "\xEF\xBF\xBD";
        else
          out += c;
    }
  }
  return out;
}

std::string fixed(double v, int decimals) { return printed("%.*f", decimals, v); }

std::string signedFixed(double v, int decimals) { return printed("%+.*f", decimals, v); }

std::string significant(double v, int digits) { return printed("%.*g", digits, v); }

std::string shortest(double v) {
  char buf[32];  // the longest double, "-2.2250738585072014e-308", is 24
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string padded(long long n, int width) { return printed("%0*lld", width, n); }

std::string hex(unsigned long long n, int width) { return printed("%0*llx", width, n); }

std::string rightAligned(const std::string& text, int width) { return blanks(text, width) + text; }

std::string leftAligned(const std::string& text, int width) { return text + blanks(text, width); }

std::string counted(long long n, const std::string& noun) {
  return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

}  // namespace pegaso
