#include "reasoning/preference.h"

#include "reasoning/error.h"

namespace pegaso {

Preference parsePreference(const std::string& name) {
  if (name == "map") return Preference::kMap;
  if (name == "paper") return Preference::kPaper;
  throw InputError("preference '" + name + "' is neither map nor paper");
}

const char* preferenceName(Preference p) { return p == Preference::kMap ? "map" : "paper"; }

}  // namespace pegaso
