// The run report from hand-made records, for what a shipped run rarely
// shows: a world's fault in the middle of a task, an unexplained
// observation, a misdiagnosis, names and messages that HTML must escape,
// and a task that looked again (docs/design.md, "The second look").
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "bench/report/run_html.h"
#include "bench/report/run_json.h"
#include "bench/scenario/state_json.h"
#include "bench/scenario/yaml.h"

namespace pegaso::report {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

// single: p1 on l1, to go to l2.
struct Single {
  ScenarioFile s = loadScenario(std::string(PEGASO_SOURCE_DIR) + "/scenarios/single.yaml");
  Domain d = Domain::fromScenario(s);
  golog::Goal goal = golog::Goal::fromScenario(d, s);
  State s0 = State::initial(d, s);
  State moved = parseState(d, R"({"towers": {"l2": ["p1"]}, "ee": "p1"})", "moved");
  Plan move = parsePlan(d, "goTo(p1); grasp(p1); moveTo(p1,l2)");
};

// One task of `move` whose true history is `steps`, believed to end in
// `believed`, the world ending in `truth`; the diagnosis found `diagnosed`.
report::RunRecord oneTask(const Single& w, const std::string& steps, const std::string& diagnosed,
                          const State& believed, const State& truth) {
  report::RunRecord r;
  r.world = "model";
  r.seed = 5;
  r.initial = r.true_initial = r.start.state = w.s0;
  monitor::TaskRecord t;
  t.chosen.task = "move";
  t.chosen.trace = w.move;
  t.chosen.ep = 0.7;
  t.believed_before = w.s0;
  t.diagnosis.consistent = !diagnosed.empty();
  if (t.diagnosis.consistent) t.diagnosis.best.event = parseEvent(w.d, diagnosed);
  t.believed_after = believed;
  r.result.tasks.push_back(t);
  r.result.final_believed = believed;
  report::TaskTruth after;
  after.truth.history = parseEvent(w.d, steps);
  after.truth.state = truth;
  r.after.push_back(after);
  r.final = after.truth;
  return r;
}

const char* kIdeal = "<1,goTo(p1)>; <1,grasp(p1)>; <1,moveTo(p1,l2)>";

TEST(RunReport, AFaultMidTaskKeepsItsStepsAsUnfinished) {
  Single w;
  report::RunRecord r = oneTask(w, kIdeal, kIdeal, w.moved, w.moved);
  r.result.stop = monitor::StopReason::kSimFault;
  r.result.fault = "physics diverged during <goTo(l0)> & \"more\"";
  r.final.history.push_back(Step::failed(parseAction(w.d, "goTo(l0)")));
  const nlohmann::json j = report::reportJson(w.s, w.d, w.goal, r);
  EXPECT_EQ(j["stop_reason"], "sim_fault");
  EXPECT_EQ(j["fault"], r.result.fault);
  EXPECT_THAT(j["stop_detail"].get<std::string>(), HasSubstr(r.result.fault));
  EXPECT_EQ(j["unfinished_history"], nlohmann::json({"<0,goTo(l0)>"}));
  EXPECT_EQ(j["tasks"][0]["true_history"].size(), 3u);
  EXPECT_EQ(j["true_history"].size(), 4u);
  EXPECT_TRUE(j["tasks"][0]["history_correct"]);
  EXPECT_FALSE(j["goal_reached"]);
  EXPECT_TRUE(j["goal_true"]);  // p1 is on l2 all the same
  const std::string html = report::reportHtml(j);
  EXPECT_THAT(html, HasSubstr("physics diverged during &lt;goTo(l0)&gt; &amp; &quot;more&quot;"));
  EXPECT_THAT(html, Not(HasSubstr("<goTo(l0)>")));
  EXPECT_THAT(html, HasSubstr("unfinished: <span class=\"step\">&lt;0,goTo(l0)&gt;</span>"));
}

TEST(RunReport, AMisdiagnosisAndAWrongBeliefAreMarked) {
  Single w;
  // grasp really failed and p1 fell; the diagnosis says goTo failed.
  const std::string truth = "<1,goTo(p1)>; <0,grasp(p1)>; fall(p1); <0,moveTo(p1,l2)>";
  State fallen = parseState(w.d, R"({"ground": ["p1"], "ee": "p1"})", "fallen");
  report::RunRecord r =
      oneTask(w, truth, "<0,goTo(p1)>; <0,grasp(p1)>; <0,moveTo(p1,l2)>", w.s0, fallen);
  const nlohmann::json j = report::reportJson(w.s, w.d, w.goal, r);
  const nlohmann::json& t = j["tasks"][0];
  EXPECT_FALSE(t["history_correct"]);
  EXPECT_FALSE(t["state_correct"]);
  EXPECT_EQ(j["accuracy"]["history_correct"], 0);
  const std::string html = report::reportHtml(j);
  // Rows 1 and 2 differ (goTo; grasp and the fall), row 3 does not.
  EXPECT_THAT(html, HasSubstr("<tr class=\"diff\"><td>1</td>"));
  EXPECT_THAT(html, HasSubstr("<tr class=\"diff\"><td>2</td>"));
  EXPECT_THAT(html, HasSubstr("<tr class=\"same\"><td>3</td>"));
  EXPECT_THAT(html, HasSubstr("<tr class=\"diff\"><th>p1</th><td>on l1</td><td>on ground</td>"));
  EXPECT_THAT(html, HasSubstr("history misdiagnosed"));
}

TEST(RunReport, AnUnexplainedObservationHasNoDiagnosedHistory) {
  Single w;
  report::RunRecord r = oneTask(w, kIdeal, "", w.moved, w.moved);
  r.result.tasks[0].belief_source = monitor::BeliefSource::kPerceived;
  r.result.tasks[0].diagnosis.perceived = w.moved;
  const nlohmann::json j = report::reportJson(w.s, w.d, w.goal, r);
  const nlohmann::json& g = j["tasks"][0]["diagnosis"];
  EXPECT_FALSE(g["consistent"]);
  EXPECT_TRUE(g["history"].is_null());
  EXPECT_EQ(g["state"], toJson(w.d, w.moved));
  EXPECT_FALSE(j["tasks"][0]["history_correct"]);
  EXPECT_TRUE(j["tasks"][0]["state_correct"]);
  EXPECT_EQ(j["tasks"][0]["belief_source"], "perceived");
  EXPECT_THAT(report::reportHtml(j), HasSubstr("unexplained: no history of the trace agrees"));
}

TEST(RunReport, ABeliefOfSeveralStatesShowsItsMostProbable) {
  Single w;
  report::RunRecord r = oneTask(w, kIdeal, kIdeal, w.moved, w.moved);
  monitor::TaskRecord& t = r.result.tasks[0];
  State a = w.s0, b = w.moved, c = w.s0, e = w.moved;
  applyExogenous(w.d, c, Exogenous::slip());
  applyExogenous(w.d, e, Exogenous::slip());
  t.belief_after = Belief{{{b, 0.5}, {a, 0.3}, {c, 0.15}, {e, 0.05}}};
  t.belief_dropped = 2e-10;
  const nlohmann::json j = report::reportJson(w.s, w.d, w.goal, r);
  const nlohmann::json& belief = j["tasks"][0]["belief"];
  EXPECT_EQ(belief["states"], 4);
  EXPECT_EQ(belief["dropped"], 2e-10);
  ASSERT_EQ(belief["top"].size(), 3u);
  EXPECT_EQ(belief["top"][0]["p"], 0.5);
  EXPECT_EQ(belief["top"][0]["state"], toJson(w.d, b));
  EXPECT_EQ(belief["top"][2]["state"], toJson(w.d, c));
  const std::string html = report::reportHtml(j);
  EXPECT_THAT(html, HasSubstr("belief of 4 states"));
  EXPECT_THAT(html, HasSubstr("<li>0.15 <code>"));
  // One known state shows no list.
  t.belief_after = Belief::known(b);
  EXPECT_THAT(report::reportHtml(report::reportJson(w.s, w.d, w.goal, r)),
              Not(HasSubstr("belief of")));
}

TEST(RunReport, EveryTextIsEscaped) {
  EXPECT_EQ(report::escapeHtml("<a href='x'>&\"</a>"),
            "&lt;a href=&#39;x&#39;&gt;&amp;&quot;&lt;/a&gt;");
  Single w;
  report::RunRecord r = oneTask(w, kIdeal, kIdeal, w.moved, w.moved);
  r.result.tasks[0].chosen.task = "<script>x</script>";
  const std::string html = report::reportHtml(report::reportJson(w.s, w.d, w.goal, r));
  EXPECT_THAT(html, Not(HasSubstr("<script")));
  EXPECT_THAT(html, HasSubstr("data-task=\"&lt;script&gt;x&lt;/script&gt;\""));
}

// oneTask of the ideal history, believed and true w.moved, looked at twice
// (the first look missing p1 on l2, explained as s0) or once.
report::RunRecord lookedAt(const Single& w, bool twice) {
  report::RunRecord r = oneTask(w, kIdeal, kIdeal, w.moved, w.moved);
  monitor::TaskRecord& t = r.result.tasks[0];
  t.diagnosis.state = w.moved;
  t.diagnosis.state_posterior = 0.96875;
  Percepts first = perceptsOf(w.d, w.moved);
  for (Percept& p : first)
    if (p == Percept::isOn(*w.d.find("p1"), *w.d.find("l2"), PerceptValue::kTrue))
      p = Percept::isOn(p.x, p.y, PerceptValue::kFalse, 0.625);
  if (twice) t.looks.push_back({{first, std::nullopt}, 3, 1, true, 0.375, w.s0});
  t.looks.push_back(
      {{perceptsOf(w.d, w.moved), w.moved}, 3, twice ? 2 : 1, true, 0.96875, w.moved});
  t.observation = t.looks.back().observation;
  return r;
}

TEST(RunReport, EachLookOfATaskThatLookedAgain) {
  Single w;
  const nlohmann::json j = report::reportJson(w.s, w.d, w.goal, lookedAt(w, true));
  const nlohmann::json& looks = j["tasks"][0]["looks"];
  ASSERT_EQ(looks.size(), 2u);
  EXPECT_EQ(looks[0]["number"], 1);
  EXPECT_EQ(looks[1]["number"], 2);
  EXPECT_EQ(looks[0]["executed"], 3);
  EXPECT_EQ(looks[0]["state_posterior"], 0.375);
  EXPECT_EQ(looks[1]["state_posterior"], 0.96875);
  EXPECT_EQ(looks[0]["known_percepts"], perceptsOf(w.d, w.moved).size());
  // Against the state the second look explained, not the first one's.
  ASSERT_EQ(looks[0]["disagreeing"].size(), 1u);
  EXPECT_EQ(looks[0]["disagreeing"][0]["percept"], "isOn(p1,l2)");
  EXPECT_EQ(looks[0]["disagreeing"][0]["value"], 0);
  EXPECT_EQ(looks[0]["disagreeing"][0]["confidence"], 0.625);
  EXPECT_EQ(looks[1]["disagreeing"], nlohmann::json::array());
  const std::string html = report::reportHtml(j);
  EXPECT_THAT(html, HasSubstr("<table class=\"looks\">"));
  EXPECT_THAT(html, HasSubstr("<code>isOn(p1,l2) = 0</code>"));
  EXPECT_THAT(html, HasSubstr("<td>0.375</td>"));
}

TEST(RunReport, OneLookAddsNoLooks) {
  Single w;
  const nlohmann::json j = report::reportJson(w.s, w.d, w.goal, lookedAt(w, false));
  EXPECT_FALSE(j["tasks"][0].contains("looks"));
  EXPECT_THAT(report::reportHtml(j), Not(HasSubstr("class=\"looks\"")));
}

}  // namespace
}  // namespace pegaso::report
