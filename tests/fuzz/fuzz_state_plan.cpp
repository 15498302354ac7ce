// The text forms of states (JSON) and plans ("goTo(p1); grasp(p1)") from any
// text, for the express_pallet scenario: the whole input as a state and as a
// plan, and split at its first newline into a plan and the state it runs
// from. Each parses or throws InputError; what parses prints back to text
// that parses to the same value, and a plan runs by Poss and progress.
#include <cstddef>
#include <cstdint>
#include <optional>

#include "bench/scenario/state_json.h"
#include "reasoning/action.h"
#include "reasoning/error.h"
#include "tests/fuzz/fuzz_world.h"

using namespace pegaso;

namespace {

std::optional<State> state(const std::string& text) {
  const Domain& d = fuzz::world().domain;
  try {
    State s = parseState(d, text, "state");
    fuzz::require(parseState(d, s.toString(d), "state") == s, "a state prints to another state");
    fuzz::require(State::fromTowers(d, s.toTowers(d)) == s, "a state's towers are another state");
    return s;
  } catch (const InputError&) {
    return std::nullopt;
  }
}

std::optional<Plan> plan(std::string_view text) {
  const Domain& d = fuzz::world().domain;
  try {
    Plan p = parsePlan(d, text);
    fuzz::require(parsePlan(d, toString(d, p)) == p, "a plan prints to another plan");
    return p;
  } catch (const InputError&) {
    return std::nullopt;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const Domain& d = fuzz::world().domain;
  const std::string input = fuzz::text(data, size);
  state(input);
  plan(input);
  const size_t newline = input.find('\n');
  if (newline == std::string::npos) return 0;
  auto p = plan(std::string_view(input).substr(0, newline));
  auto s = state(input.substr(newline + 1));
  if (!p || !s) return 0;
  for (const Action& a : *p) {
    if (!poss(d, *s, a)) break;
    State next = progress(d, *s, a);
    progressInPlace(d, *s, a);
    fuzz::require(next == *s, "progress and progressInPlace disagree");
  }
  return 0;
}
