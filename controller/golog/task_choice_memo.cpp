#include "controller/golog/task_choice_memo.h"

#include <memory>
#include <utility>

namespace pegaso::golog {

TaskChoiceMemo::TaskChoiceMemo(const golog::Library& lib, const golog::Goal& goal,
                               const FailureModel& model, TaskChoiceSettings settings,
                               size_t capacity)
    : lib_(lib), goal_(goal), model_(model), settings_(std::move(settings)), memo_(capacity) {}

std::shared_ptr<const TaskChoice> TaskChoiceMemo::choose(const State& s) {
  return memo_.get(s, [&] { return chooseTask(lib_, goal_, model_, Belief::known(s), settings_); });
}

std::shared_ptr<const TaskChoice> TaskChoiceMemo::choose(const Belief& b) {
  if (b.worlds.size() == 1) return choose(b.worlds.front().first);
  return std::make_shared<const TaskChoice>(chooseTask(lib_, goal_, model_, b, settings_));
}

size_t TaskChoiceMemo::size() const { return memo_.size(); }

int64_t TaskChoiceMemo::misses() const { return memo_.misses(); }

}  // namespace pegaso::golog
