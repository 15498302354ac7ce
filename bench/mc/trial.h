// One run of a Monte Carlo (docs/design.md, "Monte Carlo"): the monitor over
// a world built for the run's seed, each task scored against the world's
// truth after it. A Trial holds the scenario's closed loop (domain, library,
// goal, believing and injection models, monitor) for one thread.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <utility>

#include "bench/mc/record.h"
#include "bench/scenario/scenario_file.h"
#include "controller/golog/goal.h"
#include "controller/golog/interpreter.h"
#include "controller/monitor/monitor.h"
#include "controller/monitor/world.h"
#include "reasoning/memo.h"

namespace pegaso::mc {

// Builds the world of one run; called from several threads at once with the
// calling thread's Trial domain.
using WorldFactory =
    std::function<std::unique_ptr<controller::World>(const Domain& d, uint64_t seed)>;

// The model world (controller/monitor/model_world.h) of scenario `s`, which
// must outlive the factory: the scenario's injection model from its
// initial state.
WorldFactory modelWorldFactory(const ScenarioFile& s);

// The monitor's settings of scenario `s`: its controller block and
// diagnosis preference, and vision.sensor_model's likelihoods (exact when
// it gives none), for every closed loop the bench runs (`run` and `mc`).
controller::MonitorSettings monitorSettings(const ScenarioFile& s);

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

  const Domain& domain() const { return d_; }

 private:
  TaskResult score(const controller::TaskRecord& t, const controller::Truth& before,
                   const controller::Truth& now) const;
  void loop(RunRecord& r, uint64_t seed) const;
  // The optimal history accuracies of t's trace from its believed state,
  // under the believed and the injection model.
  std::pair<double, double> optimal(const controller::TaskRecord& t) const;

  Domain d_;
  golog::Library lib_;
  golog::Goal goal_;
  FailureModel model_, injection_;
  bool injects_model_;  // the injection model is the believed one
  State initial_;
  controller::Monitor monitor_;
  WorldFactory factory_;
  // optimal() by believed state and trace: runs meet the same ones again
  // and again (reasoning/memo.h).
  mutable Memo<PlanKey, std::pair<double, double>, PlanKeyHash> optimal_{4096};
};

}  // namespace pegaso::mc
