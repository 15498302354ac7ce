// One run of a Monte Carlo (docs/design.md, "Monte Carlo"): the monitor over
// a world built for the run's seed, each task scored against the world's
// truth after it. A Trial holds the scenario's closed loop (domain, library,
// goal, believing and injection models, bench/loop/closed_loop.h) and its
// monitor for one thread.
#pragma once

#include <cstdint>
#include <memory>
#include <utility>

#include "bench/loop/closed_loop.h"
#include "bench/mc/record.h"
#include "bench/scenario/scenario_file.h"
#include "controller/monitor/monitor.h"
#include "controller/monitor/world.h"
#include "reasoning/memo.h"

namespace pegaso::mc {

using loop::WorldFactory;

class Trial {
 public:
  // `s` must outlive the Trial. Throws InputError as the scenario's
  // library, goal or models do.
  Trial(const ScenarioFile& s, WorldFactory factory);
  Trial(const Trial&) = delete;
  Trial& operator=(const Trial&) = delete;

  // Run `index` with world seed `seed`. Never throws for the run's sake: a
  // world that cannot be built, faults or throws, and a monitor that throws,
  // give stop_reason sim_fault with the message, the tasks done so far kept.
  RunRecord run(int64_t index, uint64_t seed) const;

  const Domain& domain() const { return loop_.d; }

 private:
  TaskResult score(const monitor::TaskRecord& t, const monitor::Truth& before,
                   const monitor::Truth& now) const;
  void runLoop(RunRecord& r, uint64_t seed) const;
  // The optimal history accuracies of t's trace from its believed state,
  // under the believed and the injection model.
  std::pair<double, double> optimal(const monitor::TaskRecord& t) const;

  loop::ClosedLoop loop_;
  monitor::Monitor monitor_;
  // optimal() by believed state and trace: runs meet the same ones again
  // and again (reasoning/memo.h).
  mutable Memo<PlanKey, std::pair<double, double>, PlanKeyHash> optimal_{4096};
};

}  // namespace pegaso::mc
