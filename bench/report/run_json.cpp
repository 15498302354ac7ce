#include "bench/report/run_json.h"

#include "bench/mc/score.h"
#include "bench/mc/tally.h"
#include "bench/scenario/state_json.h"
#include "reasoning/percept.h"
#include "reasoning/text.h"

namespace pegaso::report {
namespace {

using monitor::StageSeconds;
using nlohmann::json;

json planJson(const Domain& d, const Plan& p) {
  json j = json::array();
  for (const Action& a : p) j.push_back(toString(d, a));
  return j;
}

json instancesJson(const Domain& d, const std::vector<golog::TaskInstance>& instances) {
  json j = json::array();
  for (const golog::TaskInstance& i : instances)
    j.push_back({{"task", i.task},
                 {"trace", planJson(d, i.trace)},
                 {"ep", i.ep},
                 {"progress", i.progress},
                 {"safe", i.safe}});
  return j;
}

json secondsJson(const StageSeconds& s) {
  return {{"physics", s.physics}, {"planning", s.planning},   {"render", s.render},
          {"vision", s.vision},   {"reasoning", s.reasoning}, {"total", s.sum()}};
}

// The mismatches of `all` from index `from` on.
json mismatchesJson(const Domain& d, const std::vector<monitor::Mismatch>& all, size_t from) {
  json j = json::array();
  for (size_t i = from; i < all.size(); ++i)
    j.push_back({{"action", all[i].action},
                 {"payloads", all[i].payloads(d)},
                 {"message", all[i].message(d)}});
  return j;
}

json diagnosisJson(const Domain& d, const Diagnosis& g) {
  if (!g.consistent)
    return {{"consistent", false},
            {"history", nullptr},
            {"probability", nullptr},
            {"posterior", nullptr},
            {"state", g.perceived ? toJson(d, *g.perceived) : json(nullptr)},
            {"state_posterior", nullptr},
            {"alternatives", json::array()}};
  json alternatives = json::array();
  for (const Explanation& a : g.alternatives)
    alternatives.push_back({{"history", toStrings(d, a.event)},
                            {"probability", a.probability},
                            {"posterior", a.posterior}});
  return {{"consistent", true},
          {"history", toStrings(d, g.best.event)},
          {"probability", g.best.probability},
          {"posterior", g.best.posterior},
          {"state", toJson(d, g.state)},
          {"state_posterior", g.state_posterior},
          {"alternatives", alternatives}};
}

// The known percepts of ps that s contradicts, as pegaso perceive prints percepts.
json disagreeingJson(const Domain& d, const State& s, const Percepts& ps) {
  json j = json::array();
  for (const Percept& p : mistaken(d, s, ps))
    j.push_back({{"percept", toString(d, p)},
                 {"value", p.value == PerceptValue::kTrue ? 1 : 0},
                 {"confidence", p.confidence}});
  return j;
}

// Each look of a task (docs/design.md, "The second look"): when it was
// taken, the diagnosis it took part in, and its known percepts against the
// state its look point finally explained (null when that is unexplained).
json looksJson(const Domain& d, const monitor::TaskRecord& t) {
  json j = json::array();
  for (size_t i = 0; i < t.looks.size(); ++i) {
    const monitor::Look& l = t.looks[i];
    size_t last = i;  // the last look at l's point
    while (last + 1 < t.looks.size() && t.looks[last + 1].number > 1) ++last;
    const monitor::Look& explaining = t.looks[last];
    int known = 0;
    for (const Percept& p : l.observation.percepts) known += p.known();
    j.push_back({{"executed", l.executed},
                 {"number", l.number},
                 {"consistent", l.consistent},
                 {"state_posterior", l.consistent ? json(l.state_posterior) : json(nullptr)},
                 {"known_percepts", known},
                 {"disagreeing", explaining.consistent ? disagreeingJson(d, explaining.explained,
                                                                         l.observation.percepts)
                                                       : json(nullptr)}});
  }
  return j;
}

json framesJson(const std::vector<CameraFrames>& frames, bool physics) {
  if (!physics) return nullptr;
  json j = json::object();
  for (const CameraFrames& f : frames) j[f.camera] = {{"raw", f.raw}, {"annotated", f.annotated}};
  return j;
}

json taskJson(const Domain& d, const RunRecord& r, size_t i) {
  const monitor::TaskRecord& t = r.result.tasks[i];
  const monitor::Truth& before = i == 0 ? r.start : r.after[i - 1].truth;
  const monitor::Truth& now = r.after[i].truth;
  const mc::TaskScore scored = mc::scoreTask(t, before, now);
  StageSeconds seconds = now.seconds - before.seconds;
  seconds.reasoning += t.reasoning_seconds;
  json j = {
      {"index", t.index},
      {"task", t.chosen.task},
      {"trace", planJson(d, t.chosen.trace)},
      {"executed", t.executed},
      {"ep", t.chosen.ep},
      {"progress", t.chosen.progress},
      {"beaten", instancesJson(d, t.beaten)},
      {"refused", instancesJson(d, t.refused)},
      {"believed_before", toJson(d, t.believed_before)},
      {"true_history", toStrings(d, scored.truth)},
      {"observed_state", t.observation.state ? toJson(d, *t.observation.state) : json(nullptr)},
      {"diagnosis", diagnosisJson(d, t.diagnosis)},
      {"belief_source", monitor::beliefSourceName(t.belief_source)},
      {"believed_state", toJson(d, t.believed_after)},
      {"belief", mc::beliefJson(d, t)},
      {"true_state", toJson(d, now.state)},
      {"history_correct", scored.history_correct},
      {"state_correct", scored.state_correct},
      {"mismatches", mismatchesJson(d, now.mismatches, before.mismatches.size())},
      {"frames", framesJson(r.after[i].frames, r.world == "physics")},
      {"clips", r.after[i].clips},
      {"seconds", secondsJson(seconds)}};
  // Only a task that looked again has its looks: one look is `observed_state`.
  if (monitor::lookedAgain(t)) j["looks"] = looksJson(d, t);
  return j;
}

}  // namespace

std::string stopDetail(const ScenarioFile& s, const Domain& d, const monitor::RunResult& r) {
  switch (r.stop) {
    case monitor::StopReason::kGoal:
      return "the believed state satisfies the goal";
    case monitor::StopReason::kNoTask:
      return "no task of the library is executable in the believed state";
    case monitor::StopReason::kNoSafeTask: {
      std::string text =
          "every executable instance is below min_safety " + fixed(s.controller.min_safety, 4);
      if (!r.refused.empty())
        text += "; the best, " + r.refused.front().task + " (" +
                toString(d, r.refused.front().trace) + "), has EP " +
                fixed(r.refused.front().ep, 4);
      return text;
    }
    case monitor::StopReason::kMaxTasks:
      return "max_tasks (" + std::to_string(s.controller.max_tasks) + ") tasks ran";
    case monitor::StopReason::kSimFault:
      return "the world faulted: " + r.fault;
  }
  return "";
}

json reportJson(const ScenarioFile& s, const Domain& d, const golog::Goal& goal,
                const RunRecord& r) {
  json tasks = json::array();
  int history_ok = 0, state_ok = 0;
  for (size_t i = 0; i < r.result.tasks.size(); ++i) {
    tasks.push_back(taskJson(d, r, i));
    history_ok += tasks.back()["history_correct"].get<bool>();
    state_ok += tasks.back()["state_correct"].get<bool>();
  }
  // A fault ends a task midway: its steps so far follow the last whole task's.
  const Event& last = r.after.empty() ? r.start.history : r.after.back().truth.history;
  StageSeconds seconds = r.final.seconds - r.start.seconds;
  seconds.reasoning += r.result.reasoning_seconds;
  return {{"scenario", s.name},
          {"file", s.file},
          {"seed", r.seed},
          {"world", r.world},
          {"goal", goal.text(d)},
          {"goal_reached", r.result.stop == monitor::StopReason::kGoal},
          {"goal_true", goal.holds(r.final.state)},
          {"stop_reason", monitor::stopReasonName(r.result.stop)},
          {"stop_detail", stopDetail(s, d, r.result)},
          {"fault",
           r.result.stop == monitor::StopReason::kSimFault ? json(r.result.fault) : json(nullptr)},
          {"unfinished_history", toStrings(d, mc::stepsFrom(r.final.history, last.size()))},
          {"unfinished_clips", r.unfinished_clips},
          {"refused", instancesJson(d, r.result.refused)},
          {"min_safety", s.controller.min_safety},
          {"max_tasks", s.controller.max_tasks},
          {"preference", s.model.preference},
          {"initial_state", toJson(d, r.initial)},
          {"true_initial_state", toJson(d, r.true_initial)},
          {"tasks", tasks},
          {"accuracy",
           {{"tasks", tasks.size()}, {"history_correct", history_ok}, {"state_correct", state_ok}}},
          {"true_history", toStrings(d, mc::stepsFrom(r.final.history, r.start.history.size()))},
          {"mismatches", mismatchesJson(d, r.final.mismatches, r.start.mismatches.size())},
          {"final_true_state", toJson(d, r.final.state)},
          {"final_believed_state", toJson(d, r.result.final_believed)},
          {"seconds", secondsJson(seconds)}};
}

}  // namespace pegaso::report
