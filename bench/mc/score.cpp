#include "bench/mc/score.h"

#include "bench/mc/tally.h"

namespace pegaso::mc {

TaskScore scoreTask(const monitor::TaskRecord& t, const monitor::Truth& before,
                    const monitor::Truth& now) {
  TaskScore s;
  s.truth = stepsFrom(now.history, before.history.size());
  s.history_correct = t.diagnosis.consistent && t.diagnosis.best.event == s.truth;
  s.state_correct = t.believed_after == now.state;
  return s;
}

}  // namespace pegaso::mc
