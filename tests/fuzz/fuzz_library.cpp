// The task language on any text, as a task library of the express_pallet
// scenario: it parses, or throws InputError; then every procedure is searched
// from the scenario's initial state with the scenario's limits, and every
// predicate is evaluated there (parameters bound to the first payload). A
// search or an evaluation over its budget throws InputError too.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "controller/golog/eval.h"
#include "controller/golog/parser.h"
#include "reasoning/error.h"
#include "tests/fuzz/fuzz_world.h"

using namespace pegaso;

namespace {

void search(const golog::Library& lib, int proc, const fuzz::World& w) {
  std::vector<PlaceId> args(lib.procs()[proc].params.size(), 0);
  golog::Traces t = golog::doProc(lib, w.goal, proc, args, w.initial, w.limits);
  fuzz::require(t.bounded.traces || t.traces.size() <= size_t(w.limits.max_traces),
                "more traces than max_traces without the bound reported");
  for (const golog::Trace& trace : t.traces)
    fuzz::require(trace.actions.size() <= size_t(w.limits.max_depth), "a trace beyond max_depth");
}

void evaluate(const golog::Library& lib, int pred, const fuzz::World& w) {
  golog::Evaluator ev(w.domain, &lib, &w.goal);
  ev.setState(w.initial);
  std::vector<PlaceId> args(lib.preds()[pred].params.size(), 0);
  ev.callPred(pred, args.data());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const fuzz::World& w = fuzz::world();
  golog::Library lib;
  try {
    lib = golog::parseLibrary(fuzz::text(data, size), w.domain, "fuzz.golog");
  } catch (const InputError&) {
    return 0;
  }
  for (size_t i = 0; i < lib.procs().size(); ++i) {
    try {
      search(lib, static_cast<int>(i), w);
    } catch (const InputError&) {
    }
  }
  for (size_t i = 0; i < lib.preds().size(); ++i) {
    try {
      evaluate(lib, static_cast<int>(i), w);
    } catch (const InputError&) {
    }
  }
  return 0;
}
