// Checks of command-line values beyond what CLI11 parses (command.h).
#include <charconv>

#include "bench/cli/command.h"
#include "reasoning/error.h"
#include "reasoning/text.h"

namespace pegaso::cli {

uint64_t seedOr(const std::optional<std::string>& text, uint64_t fallback) {
  if (!text) return fallback;
  const std::string& s = *text;
  uint64_t v = 0;
  bool digits = !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
  auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (!digits || ec != std::errc{} || end != s.data() + s.size())
    throw InputError("--seed: expected a decimal integer in [0, 18446744073709551615], got " +
                     pegaso::quoted(s));
  return v;
}

int64_t countOption(const std::string& text, const std::string& option, int64_t max) {
  int64_t v = 0;
  const bool digits = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (!digits || ec != std::errc{} || end != text.data() + text.size() || v < 1 || v > max)
    throw InputError(option + ": expected a whole number in [1, " + std::to_string(max) +
                     "], got " + pegaso::quoted(text));
  return v;
}

void checkOneLine(const std::string& text, const std::string& option) {
  for (size_t i = 0; i < text.size(); ++i) {
    unsigned char c = static_cast<unsigned char>(text[i]);
    if ((c < 0x20 && c != '\t') || c == 0x7f)
      throw InputError(option + ": " +
                       (c == '\n' || c == '\r' ? "a line break" : "a control character") +
                       " at character " + std::to_string(i + 1) + " of " + pegaso::quoted(text) +
                       "; write it on one line");
  }
}

}  // namespace pegaso::cli
