// The text form shared by actions, events and percepts: "name(arg, arg)".
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "reasoning/domain.h"

namespace pegaso {

// A parsed term: a name and its (possibly empty) argument names.
struct Term {
  std::string name;
  std::vector<std::string> args;
};

// Parses "name", "name()" or "name(a, b)", blanks allowed around every token.
// Throws InputError("<what>: ...") when the text is not a term.
Term parseTerm(std::string_view text, const std::string& what);

// The id of an argument name; throws InputError("<what>: unknown object ...").
PlaceId resolveName(const Domain& d, const std::string& name, const std::string& what);

// Removes leading and trailing blanks.
std::string_view trimBlanks(std::string_view s);

// Splits on `sep`, trimming each piece (an empty text gives no piece).
std::vector<std::string_view> splitTrimmed(std::string_view text, char sep);

}  // namespace pegaso
