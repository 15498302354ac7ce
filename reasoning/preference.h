// The preference of diagnosis among the leaves that explain the percepts
// (docs/theory.md, "Perception and diagnosis").
#pragma once

#include <string>

namespace pegaso {

// `map`: highest P, then fewer exogenous, then fewer failed actions.
// `paper`: fewest exogenous, then fewest failed actions, then highest P.
// Probabilities within a relative 1e-9 count as equal; remaining ties go to
// the earlier world of the belief, then to the first differing step in the
// tie order of compareTieOrder (event.h).
enum class Preference { kMap, kPaper };

// "map" or "paper"; throws InputError otherwise.
Preference parsePreference(const std::string& name);
const char* preferenceName(Preference p);

}  // namespace pegaso
