// The tokens of the task language (docs/task-language.md, "Syntax"), with their positions.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "controller/golog/pos.h"

namespace pegaso::golog {

enum class Tok {
  kName,      // identifier or keyword
  kLParen,    // (
  kRParen,    // )
  kComma,     // ,
  kSemi,      // ;
  kColon,     // :
  kAssign,    // :=
  kDot,       // .
  kBar,       // |
  kAmp,       // &
  kBang,      // !
  kArrow,     // ->
  kEq,        // =
  kNeq,       // !=
  kStar,      // *
  kQuestion,  // ?
  kEnd,       // end of the text
};

struct Token {
  Tok kind = Tok::kEnd;
  std::string text;
  Pos pos;
};

// Splits `text` into tokens, dropping blanks and `#` comments; the last token
// is kEnd. A name is a letter or '_' followed by letters, digits, '_' or a
// '-' that does not start "->". `origin` is the position of the first
// character (for a formula embedded in another file). Throws InputError
// "file:line:column: unexpected character" on anything else.
std::vector<Token> lex(std::string_view text, const std::string& file, Pos origin = {});

// How an error message names a token: "'end'", "')'", "end of file".
std::string describe(const Token& t);

}  // namespace pegaso::golog
