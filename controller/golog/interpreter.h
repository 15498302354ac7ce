// Golog's Do(δ, s) offline (docs/task-language.md): every complete executable trace
// of a procedure from a state, under PossG(a, s) = Poss(a, s) ∧ findPath(a, s).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "controller/golog/ast.h"
#include "controller/golog/goal.h"
#include "controller/golog/settings.h"
#include "reasoning/action.h"
#include "reasoning/scenario.h"
#include "reasoning/state.h"

namespace pegaso::golog {

// The search recurses once per program step, so its depth is capped: a
// max_depth above this is bad input (InputError).
constexpr int kMaxSearchDepth = 1000;

// Every program step a path of the search runs stays open on the C++ stack
// until the path ends (a few hundred bytes each), so a path may hold this
// many at once: enough for kMaxSearchDepth iterations of a small loop.
constexpr int kMaxRunNesting = 6000;

// Bounds of the search. Each one that is hit is reported (Bounds).
struct Limits {
  int max_depth = 12;                // actions in one trace
  int max_traces = 10000;            // distinct traces
  int max_calls = 256;               // procedure calls entered between two actions
  int64_t max_steps = 10'000'000;    // program steps of the whole search
  int max_nesting = kMaxRunNesting;  // program steps open at once on one path
  static Limits fromSpec(const ControllerSpec& c);
};

// Which bounds cut the search: with none, the traces are all there are.
struct Bounds {
  bool depth = false;    // a trace went on beyond max_depth actions
  bool traces = false;   // there are more than max_traces traces
  bool calls = false;    // more than max_calls calls without an action (unbounded recursion)
  bool steps = false;    // the search took more than max_steps steps
  bool nesting = false;  // a path ran more than max_nesting steps at once
  bool any() const { return depth || traces || calls || steps || nesting; }
  // "max_depth, max_traces", or "" when no bound was hit.
  std::string describe() const;
  Bounds& operator|=(const Bounds& o);
};

// The local planner's test for one action in one state; empty: accept all.
using FindPath = std::function<bool(const State&, const Action&)>;

struct Trace {
  Plan actions;
  State final;  // the state after every action succeeded
};

struct Traces {
  std::vector<Trace> traces;  // distinct, in the order the search meets them
  Bounds bounded;
};

// Do(proc(args), s): every choice of pi, `|`, `*`, `if` and `while` is
// resolved, depth first, in program order (an iteration `*` tries zero
// iterations first, a pi its objects in id order). A loop iteration that
// performs no action is not repeated: it cannot lead anywhere new. Throws
// std::invalid_argument when `args` does not match the procedure or
// limits.max_nesting is above kMaxRunNesting, InputError when
// limits.max_depth is above kMaxSearchDepth.
Traces doProc(const Library& lib, const Goal& goal, int proc, const std::vector<PlaceId>& args,
              const State& s, const Limits& limits, const FindPath& find_path = {});
// The same for a procedure without parameters, by name.
Traces doProc(const Library& lib, const Goal& goal, std::string_view name, const State& s,
              const Limits& limits, const FindPath& find_path = {});

}  // namespace pegaso::golog
