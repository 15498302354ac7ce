// A run's record survives its line of runs.jsonl, with "seconds" last.
#include "bench/mc/record.h"

#include <gtest/gtest.h>

namespace pegaso::mc {
namespace {

RunRecord sample() {
  RunRecord r;
  r.run = 41;
  r.seed = 18446744073709551615ULL;
  r.goal_reached = true;
  r.goal_true = false;
  r.stop_reason = "goal";
  TaskResult t;
  t.task = "found";
  t.ep = 0.7726666666666665;
  t.true_history = {"<1,goTo(p3)>", "<0,grasp(p3)>", "fall(p3)"};
  t.diagnosed_history = t.true_history;
  t.history_correct = true;
  t.optimal = 0.1 + 0.2;
  t.optimal_true = 0.7 / 3;
  t.mismatches = 2;
  r.tasks.push_back(t);
  t.diagnosed_history.reset();
  t.history_correct = false;
  t.state_correct = true;
  t.ideal_reached = true;
  r.tasks.push_back(t);
  r.injected[static_cast<int>(Kind::kFall)] = {3, 0.06, 0.0564};
  r.mismatches = 2;
  r.sim_fault = "physics diverged";
  r.seconds = {1.5, 0.25, 0.125, 0.0625, 1e-7, 3.25};
  return r;
}

TEST(RunRecord, RoundTripsThroughItsLine) {
  const RunRecord r = sample();
  const std::string line = toJsonLine(r);
  EXPECT_EQ(line.find('\n'), std::string::npos);
  const RunRecord back = fromJson(nlohmann::json::parse(line));
  EXPECT_EQ(toJsonLine(back), line);
  EXPECT_EQ(back.seed, r.seed);
  EXPECT_EQ(back.tasks.size(), 2u);
  EXPECT_FALSE(back.tasks[1].diagnosed_history.has_value());
  EXPECT_EQ(back.tasks[0].optimal, 0.1 + 0.2);  // doubles exactly
  EXPECT_EQ(back.tasks[0].optimal_true, 0.7 / 3);
  EXPECT_EQ(back.injected[static_cast<int>(Kind::kFall)].observed, 3);
  EXPECT_EQ(back.sim_fault, r.sim_fault);
  EXPECT_EQ(back.seconds.reasoning, 1e-7);
}

TEST(RunRecord, KeysInOrderWithSecondsLast) {
  const std::string line = toJsonLine(sample());
  EXPECT_EQ(line.rfind("{\"run\":41,\"seed\":", 0), 0u) << line;
  const size_t seconds = line.find(",\"seconds\":{");
  ASSERT_NE(seconds, std::string::npos);
  EXPECT_EQ(line.find('}', seconds) + 2, line.size()) << "nothing after seconds";
  EXPECT_LT(line.find("\"sim_fault\":\"physics diverged\""), seconds);
}

TEST(RunRecord, NoFaultIsNull) {
  RunRecord r = sample();
  r.sim_fault.reset();
  EXPECT_NE(toJsonLine(r).find("\"sim_fault\":null"), std::string::npos);
}

TEST(RunRecord, LooksOnlyWhenATaskLookedAgain) {
  RunRecord r = sample();
  EXPECT_EQ(toJsonLine(r).find("\"looks\""), std::string::npos);
  r.tasks[1].looks = 3;
  const std::string line = toJsonLine(r);
  EXPECT_NE(line.find("\"mismatches\":2,\"looks\":3}"), std::string::npos) << line;
  const RunRecord back = fromJson(nlohmann::json::parse(line));
  EXPECT_FALSE(back.tasks[0].looks.has_value());
  EXPECT_EQ(back.tasks[1].looks, 3);
  EXPECT_EQ(toJsonLine(back), line);
}

TEST(RunRecord, ABeliefOnlyWhenItHeldSeveralStates) {
  RunRecord r = sample();
  EXPECT_EQ(toJsonLine(r).find("\"belief\""), std::string::npos);
  r.tasks[0].belief = nlohmann::json{{"dropped", 0.0}, {"states", 2}, {"top", {{{"p", 0.75}}}}};
  const std::string line = toJsonLine(r);
  EXPECT_NE(line.find("\"belief\":{\"dropped\":0.0,\"states\":2,\"top\":[{\"p\":0.75}]}"),
            std::string::npos)
      << line;
  const RunRecord back = fromJson(nlohmann::json::parse(line));
  EXPECT_EQ(back.tasks[0].belief, r.tasks[0].belief);
  EXPECT_FALSE(back.tasks[1].belief.has_value());
  EXPECT_EQ(toJsonLine(back), line);
}

TEST(RunRecord, FinalPosesOnlyWhenTheWorldHadThemAndBeforeSeconds) {
  RunRecord r = sample();
  EXPECT_EQ(toJsonLine(r).find("\"final_poses\""), std::string::npos);
  r.final_poses = nlohmann::json{{"p1", {0.412345, -0.1, 0.0525, 1.0, 0.0, 0.0, 0.0}}};
  const std::string line = toJsonLine(r);
  EXPECT_NE(line.find("\"sim_fault\":\"physics diverged\",\"final_poses\":{\"p1\":[0.412345,"
                      "-0.1,0.0525,1.0,0.0,0.0,0.0]},\"seconds\":"),
            std::string::npos)
      << line;
  const RunRecord back = fromJson(nlohmann::json::parse(line));
  EXPECT_EQ(back.final_poses, r.final_poses);
  EXPECT_EQ(toJsonLine(back), line);
}

TEST(RunRecord, AMissingKeyIsAnError) {
  auto j = nlohmann::json::parse(toJsonLine(sample()));
  j.erase("injected");
  EXPECT_THROW(fromJson(j), nlohmann::json::exception);
}

}  // namespace
}  // namespace pegaso::mc
