#include "controller/golog/lexer.h"

#include <cctype>

#include "controller/golog/error.h"

namespace pegaso::golog {

namespace {

bool isAlpha(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool isAlnum(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// The tokens of one or two characters.
struct Punct {
  const char* text;
  Tok kind;
};
constexpr Punct kPunct[] = {
    {":=", Tok::kAssign}, {"->", Tok::kArrow}, {"!=", Tok::kNeq},     {"(", Tok::kLParen},
    {")", Tok::kRParen},  {",", Tok::kComma},  {";", Tok::kSemi},     {":", Tok::kColon},
    {".", Tok::kDot},     {"|", Tok::kBar},    {"&", Tok::kAmp},      {"!", Tok::kBang},
    {"=", Tok::kEq},      {"*", Tok::kStar},   {"?", Tok::kQuestion},
};

}  // namespace

std::vector<Token> lex(std::string_view text, const std::string& file, Pos origin) {
  std::vector<Token> out;
  Pos pos = origin;
  size_t i = 0;
  auto advance = [&](size_t n) {
    for (size_t k = 0; k < n && i < text.size(); ++k, ++i) {
      if (text[i] == '\n') {
        ++pos.line;
        pos.column = 1;
      } else {
        ++pos.column;
      }
    }
  };
  while (i < text.size()) {
    char c = text[i];
    if (std::isspace(static_cast<unsigned char>(c))) {
      advance(1);
      continue;
    }
    if (c == '#') {
      while (i < text.size() && text[i] != '\n') advance(1);
      continue;
    }
    Token t;
    t.pos = pos;
    if (isAlpha(c)) {
      size_t j = i + 1;
      while (j < text.size() &&
             (isAlnum(text[j]) || (text[j] == '-' && j + 1 < text.size() && isAlnum(text[j + 1]))))
        ++j;
      t.kind = Tok::kName;
      t.text = std::string(text.substr(i, j - i));
      advance(j - i);
      out.push_back(std::move(t));
      continue;
    }
    bool found = false;
    for (const auto& p : kPunct) {
      std::string_view s = p.text;
      if (text.substr(i, s.size()) == s) {
        t.kind = p.kind;
        t.text = std::string(s);
        advance(s.size());
        out.push_back(std::move(t));
        found = true;
        break;
      }
    }
    if (!found) {
      std::string shown = std::isprint(static_cast<unsigned char>(c)) ? std::string(1, c) : "?";
      fail(file, pos, "unexpected character '" + shown + "'");
    }
  }
  Token end;
  end.kind = Tok::kEnd;
  end.pos = pos;
  out.push_back(std::move(end));
  return out;
}

std::string describe(const Token& t) {
  if (t.kind == Tok::kEnd) return "end of file";
  return "'" + t.text + "'";
}

}  // namespace pegaso::golog
