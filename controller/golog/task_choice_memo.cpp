#include "controller/golog/task_choice_memo.h"

#include <utility>

namespace pegaso {

TaskChoiceMemo::TaskChoiceMemo(const golog::Library& lib, const golog::Goal& goal,
                               const FailureModel& model, TaskChoiceSettings settings,
                               size_t capacity)
    : lib_(lib),
      goal_(goal),
      model_(model),
      settings_(std::move(settings)),
      capacity_(capacity < 1 ? 1 : capacity) {}

std::shared_ptr<const TaskChoice> TaskChoiceMemo::choose(const State& s) {
  {
    std::lock_guard lock(m_);
    if (auto it = table_.find(s); it != table_.end()) return it->second;
  }
  // Computed outside the lock: another thread's choices need not wait.
  auto choice = std::make_shared<const TaskChoice>(
      chooseTask(lib_, goal_, model_, Belief::known(s), settings_));
  std::lock_guard lock(m_);
  ++misses_;
  if (table_.size() >= capacity_) table_.clear();
  table_.emplace(s, choice);
  return choice;
}

size_t TaskChoiceMemo::size() const {
  std::lock_guard lock(m_);
  return table_.size();
}

int64_t TaskChoiceMemo::misses() const {
  std::lock_guard lock(m_);
  return misses_;
}

}  // namespace pegaso
