#include "reasoning/term.h"

#include <cctype>

#include "reasoning/error.h"

namespace pegaso {

namespace {

bool isNameChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
}

// A name is a non-empty run of letters, digits, '_' or '-'.
bool isName(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!isNameChar(c)) return false;
  return true;
}

}  // namespace

std::string_view trimBlanks(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> splitTrimmed(std::string_view text, char sep) {
  std::vector<std::string_view> out;
  if (trimBlanks(text).empty()) return out;
  size_t start = 0;
  for (;;) {
    size_t end = text.find(sep, start);
    out.push_back(
        trimBlanks(text.substr(start, end == std::string_view::npos ? end : end - start)));
    if (end == std::string_view::npos) break;
    start = end + 1;
  }
  return out;
}

Term parseTerm(std::string_view text, const std::string& what) {
  std::string_view t = trimBlanks(text);
  auto bad = [&](const std::string& m) {
    return InputError(what + ": " + m + " in '" + std::string(t) + "'");
  };
  Term term;
  size_t open = t.find('(');
  term.name = std::string(trimBlanks(t.substr(0, open)));
  if (!isName(term.name)) throw bad("expected a name");
  if (open == std::string_view::npos) return term;
  if (t.back() != ')') throw bad("expected ')' at the end");
  std::string_view inside = t.substr(open + 1, t.size() - open - 2);
  if (inside.find_first_of("()") != std::string_view::npos) throw bad("nested parentheses");
  for (auto arg : splitTrimmed(inside, ',')) {
    if (!isName(arg)) throw bad("expected an argument name");
    term.args.emplace_back(arg);
  }
  return term;
}

PlaceId resolveName(const Domain& d, const std::string& name, const std::string& what) {
  auto id = d.find(name);
  if (!id) throw InputError(what + ": unknown object '" + name + "'");
  return *id;
}

}  // namespace pegaso
