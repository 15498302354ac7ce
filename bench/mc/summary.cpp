#include "bench/mc/summary.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "reasoning/text.h"

namespace pegaso::mc {
namespace {

using Json = nlohmann::ordered_json;

// Messages of sim faults listed in a summary, the most frequent first.
constexpr size_t kFaultMessages = 10;

}  // namespace

void Summary::Accuracy::add(const TaskResult& t) {
  state.add(t.state_correct);
  history.add(t.history_correct);
  optimal.add(t.optimal);
  optimal_true.add(t.optimal_true);
}

void Summary::Accuracy::into(Json& j) const {
  j["tasks"] = state.n;
  j["state_accuracy"] = mc::toJson(state.interval());
  j["history_accuracy"] = mc::toJson(history.interval());
  j["optimal_history_accuracy"] = mc::toJson(optimal.interval());
  j["optimal_history_accuracy_true_model"] = mc::toJson(optimal_true.interval());
}

void Summary::add(const RunRecord& r) {
  goal_.add(r.goal_reached);
  goal_true_.add(r.goal_true);
  ++stops_[r.stop_reason];
  int64_t streak = 0;
  for (const TaskResult& t : r.tasks) {
    streak = t.state_correct ? 0 : streak + 1;
    if (streak > longest_wrong_) {
      longest_wrong_ = streak;
      longest_wrong_run_ = r.run;
    }
    all_.add(t);
    by_task_[t.task].add(t);
    unexplained_.add(!t.diagnosed_history);
    calibration_.add(t.ep, t.ideal_reached);
  }
  for (int k = 0; k < kKinds; ++k) injected_[k] += r.injected[k];
  mismatches_ += r.mismatches;
  mismatch_runs_ += r.mismatches > 0;
  if (r.sim_fault) ++faults_[*r.sim_fault];
  seconds_ += r.seconds;
}

Json Summary::injectedJson() const {
  Json j;
  for (int k = 0; k < kKinds; ++k) {
    const Tally& t = injected_[k];
    const double sd = std::sqrt(t.variance);
    Json e;
    e["observed"] = t.observed;
    e["expected"] = t.expected;
    e["sd"] = sd;
    e["z"] = sd > 0 ? Json((static_cast<double>(t.observed) - t.expected) / sd) : Json(nullptr);
    j[kindName(static_cast<Kind>(k))] = e;
  }
  return j;
}

Json Summary::faultsJson() const {
  std::vector<std::pair<std::string, int64_t>> m(faults_.begin(), faults_.end());
  std::stable_sort(m.begin(), m.end(), [](const auto& a, const auto& b) {
    return a.second > b.second;
  });  // ties stay in the map's order: by message
  Json j;
  int64_t runs = 0;
  for (const auto& [message, n] : m) runs += n;
  j["runs"] = runs;
  j["messages"] = Json::array();
  for (size_t i = 0; i < m.size() && i < kFaultMessages; ++i)
    j["messages"].push_back({{"message", m[i].first}, {"runs", m[i].second}});
  return j;
}

Json Summary::toJson(const McParams& p, const Timing& t) const {
  Json j;
  j["mc"] = mc::toJson(p);
  j["runs"] = runs();
  j["goal_rate"] = mc::toJson(goal_.interval());
  j["goal_true_rate"] = mc::toJson(goal_true_.interval());
  j["stop_reasons"] = Json::object();
  for (const auto& [reason, n] : stops_) j["stop_reasons"][reason] = n;
  all_.into(j);
  j["by_task"] = Json::object();
  for (const auto& [task, a] : by_task_) a.into(j["by_task"][task]);
  j["calibration"] = calibration_.toJson();
  j["injected"] = injectedJson();
  j["unexplained"] = {{"tasks", static_cast<int64_t>(std::llround(unexplained_.k))},
                      {"rate", mc::toJson(unexplained_.interval())}};
  j["longest_wrong_streak"] = {
      {"tasks", longest_wrong_},
      {"run", longest_wrong_run_ >= 0 ? Json(longest_wrong_run_) : Json(nullptr)}};
  j["mismatches"] = {{"count", mismatches_}, {"runs", mismatch_runs_}};
  j["sim_faults"] = faultsJson();
  j["timing"] = {{"runs_per_second", t.runs_per_second},
                 {"wall_seconds", t.wall_seconds},
                 {"jobs", t.jobs},
                 {"seconds", mc::toJson(seconds_)}};
  return j;
}

std::vector<std::string> failedGates(const Summary& s, const std::vector<Gate>& gates) {
  std::vector<std::string> out;
  for (const Gate& g : gates) {
    const Interval i = g.name == "goal_rate"        ? s.goalRate()
                       : g.name == "state_accuracy" ? s.stateAccuracy()
                                                    : s.historyAccuracy();
    if (i.lo >= g.min) continue;
    out.push_back("gate failed: " + g.name + ": lower bound " + significant(i.lo, 6) + " < " +
                  significant(g.min, 6));
  }
  return out;
}

}  // namespace pegaso::mc
