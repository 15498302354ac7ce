// A closed formula of the task language (a goal formula) from any text: it
// parses, or throws InputError; one that parses is evaluated in the
// express_pallet scenario's initial state (or throws InputError over the
// evaluation budget), and its bracketed text, when it parses (its brackets
// may nest beyond the parser's limit), is the same formula.
#include <cstddef>
#include <cstdint>
#include <optional>

#include "reasoning/error.h"
#include "tests/fuzz/fuzz_world.h"

using namespace pegaso;

namespace {

void evaluate(const golog::Sentence& f, const fuzz::World& w) {
  const bool holds = f.holds(w.initial);
  golog::Goal goal = golog::Goal::fromSentence(w.domain, f);
  fuzz::require(goal.holds(w.initial) == holds, "the goal and its formula disagree");
  const std::string shown = golog::toString(f.formula());
  std::optional<golog::Sentence> again;
  try {
    again = golog::parseFormula(shown, w.domain);
  } catch (const InputError&) {
    return;
  }
  fuzz::require(golog::toString(again->formula()) == shown,
                "the bracketed text parses differently");
  fuzz::require(again->holds(w.initial) == holds, "the bracketed text evaluates differently");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const fuzz::World& w = fuzz::world();
  try {
    evaluate(golog::parseFormula(fuzz::text(data, size), w.domain), w);
  } catch (const InputError&) {
  }
  return 0;
}
