#include "bench/mc/score.h"

#include "bench/mc/tally.h"
#include "bench/scenario/state_json.h"

namespace pegaso::mc {

TaskScore scoreTask(const monitor::TaskRecord& t, const monitor::Truth& before,
                    const monitor::Truth& now) {
  TaskScore s;
  s.truth = stepsFrom(now.history, before.history.size());
  s.history_correct = t.diagnosis.consistent && t.diagnosis.best.event == s.truth;
  s.state_correct = t.believed_after == now.state;
  return s;
}

nlohmann::json beliefJson(const Domain& d, const monitor::TaskRecord& t) {
  const auto& worlds = t.belief_after.worlds;
  nlohmann::json top = nlohmann::json::array();
  for (size_t i = 0; i < worlds.size() && i < static_cast<size_t>(kBeliefShown); ++i)
    top.push_back({{"p", worlds[i].second}, {"state", toJson(d, worlds[i].first)}});
  return {{"dropped", t.belief_dropped}, {"states", worlds.size()}, {"top", std::move(top)}};
}

}  // namespace pegaso::mc
