// The summary of run records: rates, accuracies over all tasks and by task,
// unexplained tasks, injected events against expected, faults; and gates on
// the lower bounds.
#include "bench/mc/summary.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace pegaso::mc {
namespace {

using ::testing::HasSubstr;

TaskResult task(const std::string& name, bool state, bool history, double optimal, double ep,
                bool explained = true) {
  TaskResult t;
  t.task = name;
  t.state_correct = state;
  t.history_correct = history;
  t.optimal = optimal;
  t.optimal_true = optimal / 2;
  t.ep = ep;
  t.ideal_reached = history;
  if (explained) t.diagnosed_history = std::vector<std::string>{"<1,goTo(p1)>"};
  return t;
}

RunRecord run(int64_t i, const std::string& stop, std::vector<TaskResult> tasks) {
  RunRecord r;
  r.run = i;
  r.stop_reason = stop;
  r.goal_reached = r.goal_true = stop == "goal";
  r.tasks = std::move(tasks);
  if (stop == "sim_fault") r.sim_fault = "diverged";
  r.seconds.total = 1;
  return r;
}

Summary sample() {
  Summary s;
  RunRecord r0 = run(0, "goal",
                     {task("found", true, true, 0.9, 0.77), task("build", true, false, 0.8, 0.95,
                                                                 /*explained=*/false)});
  r0.injected[static_cast<int>(Kind::kFall)] = {1, 0.5, 0.25};
  r0.mismatches = 1;
  s.add(r0);
  s.add(run(1, "sim_fault", {}));
  s.add(run(2, "sim_fault", {}));
  s.add(run(3, "max_tasks", {task("found", false, false, 0.7, 0.72)}));
  return s;
}

TEST(Summary, RatesAndAccuracies) {
  const auto j = sample().toJson(McParams{}, Timing{});
  EXPECT_EQ(j["runs"], 4);
  EXPECT_DOUBLE_EQ(j["goal_rate"]["value"].get<double>(), 0.25);
  EXPECT_EQ(j["goal_rate"]["n"], 4);
  EXPECT_EQ(j["stop_reasons"]["sim_fault"], 2);
  EXPECT_EQ(j["stop_reasons"]["goal"], 1);
  EXPECT_EQ(j["tasks"], 3);
  EXPECT_DOUBLE_EQ(j["state_accuracy"]["value"].get<double>(), 2.0 / 3);
  EXPECT_DOUBLE_EQ(j["history_accuracy"]["value"].get<double>(), 1.0 / 3);
  EXPECT_NEAR(j["optimal_history_accuracy"]["value"].get<double>(), 0.8, 1e-12);
  EXPECT_EQ(j["optimal_history_accuracy"]["n"], 3);
  EXPECT_NEAR(j["optimal_history_accuracy_true_model"]["value"].get<double>(), 0.4, 1e-12);
  EXPECT_NEAR(j["by_task"]["found"]["optimal_history_accuracy_true_model"]["value"].get<double>(),
              0.4, 1e-12);
  EXPECT_EQ(j["by_task"]["found"]["tasks"], 2);
  EXPECT_DOUBLE_EQ(j["by_task"]["found"]["state_accuracy"]["value"].get<double>(), 0.5);
  EXPECT_EQ(j["by_task"]["build"]["tasks"], 1);
  EXPECT_EQ(j["unexplained"]["tasks"], 1);
  EXPECT_EQ(j["mismatches"]["count"], 1);
  EXPECT_EQ(j["mismatches"]["runs"], 1);
  EXPECT_EQ(j["sim_faults"]["runs"], 2);
  EXPECT_EQ(j["sim_faults"]["messages"][0]["message"], "diverged");
  EXPECT_EQ(j["sim_faults"]["messages"][0]["runs"], 2);
  EXPECT_DOUBLE_EQ(j["timing"]["seconds"]["total"].get<double>(), 4.0);
}

// The longest run of wrong beliefs counts consecutive tasks only, within one
// run, and names the first run that reached it.
TEST(Summary, LongestWrongStreak) {
  Summary s;
  EXPECT_EQ(s.toJson(McParams{}, Timing{})["longest_wrong_streak"]["run"], nullptr);
  const TaskResult right = task("found", true, true, 0.9, 0.8);
  const TaskResult wrong = task("found", false, true, 0.9, 0.8);
  s.add(run(0, "goal", {wrong, right, wrong, wrong, right, wrong}));
  s.add(run(1, "goal", {wrong}));  // does not continue run 0's last one
  s.add(run(2, "max_tasks", {right, wrong, wrong, wrong}));
  s.add(run(3, "max_tasks", {wrong, wrong, wrong}));  // ties with run 2
  const auto j = s.toJson(McParams{}, Timing{});
  EXPECT_EQ(j["longest_wrong_streak"]["tasks"], 3);
  EXPECT_EQ(j["longest_wrong_streak"]["run"], 2);
  EXPECT_EQ(s.longestWrongStreak(), 3);
}

TEST(Summary, InjectedAgainstExpected) {
  const auto j = sample().toJson(McParams{}, Timing{})["injected"];
  EXPECT_EQ(j["fall"]["observed"], 1);
  EXPECT_DOUBLE_EQ(j["fall"]["expected"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(j["fall"]["sd"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(j["fall"]["z"].get<double>(), 1.0);
  EXPECT_TRUE(j["slip"]["z"].is_null()) << "no variance, no z";
}

TEST(Summary, CalibrationBinsTheExecutedTasks) {
  const auto c = sample().toJson(McParams{}, Timing{})["calibration"];
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0]["n"], 2);  // 0.77 and 0.72
  EXPECT_DOUBLE_EQ(c[0]["observed"]["value"].get<double>(), 0.5);
  EXPECT_EQ(c[1]["n"], 1);  // 0.95
}

TEST(Summary, TimingIsTheLastKey) {
  const auto j = sample().toJson(McParams{}, Timing{12.5, 80, 2});
  EXPECT_EQ(j.items().begin().key(), "mc");
  EXPECT_EQ((--j.end()).key(), "timing");
  EXPECT_DOUBLE_EQ(j["timing"]["runs_per_second"].get<double>(), 80.0);
  EXPECT_EQ(j["timing"]["jobs"], 2);
}

TEST(Gates, AFailedGateNamesItselfItsLowerBoundAndTheThreshold) {
  const Summary s = sample();
  const auto failed = failedGates(s, {{"goal_rate", 1.01}, {"state_accuracy", 0.0}});
  ASSERT_EQ(failed.size(), 1u);
  EXPECT_THAT(failed[0], HasSubstr("gate failed: goal_rate: lower bound 0.0455"));
  EXPECT_THAT(failed[0], HasSubstr("< 1.01"));
}

TEST(Gates, TheLowerBoundDecidesNotTheValue) {
  const Summary s = sample();  // history accuracy 1/3, lower bound 0.0615
  EXPECT_EQ(failedGates(s, {{"history_accuracy", 0.3}}).size(), 1u);
  EXPECT_TRUE(failedGates(s, {{"history_accuracy", 0.06}}).empty());
  EXPECT_TRUE(failedGates(s, {}).empty());
}

}  // namespace
}  // namespace pegaso::mc
