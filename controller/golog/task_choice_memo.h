// chooseTask remembered by believed state. In a known belief chooseTask is a
// function of the state alone once the library, goal, model and settings
// are fixed, and a Monte Carlo meets the same believed states run after run
// (docs/design.md, "Monte Carlo"): the memo computes each choice once.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>

#include "controller/golog/task_choice.h"
#include "reasoning/memo.h"

namespace pegaso::golog {

class TaskChoiceMemo {
 public:
  // At most this many states are remembered; the memo is emptied when full.
  static constexpr size_t kDefaultCapacity = 4096;

  // The library, goal and model are borrowed and must outlive the memo.
  TaskChoiceMemo(const golog::Library& lib, const golog::Goal& goal, const FailureModel& model,
                 TaskChoiceSettings settings, size_t capacity = kDefaultCapacity);

  // chooseTask(lib, goal, model, Belief::known(s), settings), computed on the
  // first call for s and shared after. Safe to call from several threads;
  // what it throws is thrown again on the next call for s.
  std::shared_ptr<const TaskChoice> choose(const State& s);
  // choose(s) for a belief known to be s; for a belief of several states,
  // chooseTask over it, computed afresh.
  std::shared_ptr<const TaskChoice> choose(const Belief& b);

  size_t size() const;     // states remembered now
  int64_t misses() const;  // choices computed so far

 private:
  const golog::Library& lib_;
  const golog::Goal& goal_;
  const FailureModel& model_;
  TaskChoiceSettings settings_;
  Memo<State, TaskChoice, StateHash> memo_;
};

}  // namespace pegaso::golog
