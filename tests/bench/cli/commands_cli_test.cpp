// The commands other than `check`, as a user runs them: what each prints
// agrees with the library computing the same thing in-process, files land
// where they are announced, and bad input exits 2 with one message and no
// output, nothing written.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "bench/scenario/state_json.h"
#include "bench/scenario/yaml.h"
#include "reasoning/diagnosis.h"
#include "reasoning/expected_probability.h"
#include "tests/bench/cli/cli_runner.h"

namespace pegaso::testing_cli {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

const std::string kScenario = std::string(PEGASO_SOURCE_DIR) + "/scenarios/express_pallet.yaml";
// express_pallet: l1: [p1, p2, p3], l2: [p4, p5, p6]; p3 is clear.
const std::string kPick = "goTo(p3); grasp(p3); moveTo(p3,l3)";
const std::string kPicked =
    R"({"towers": {"l1": ["p1","p2"], "l2": ["p4","p5","p6"], "l3": ["p3"]}, "holding": null, "ee": "p3"})";

struct World {
  ScenarioFile s = loadScenario(kScenario);
  Domain d = Domain::fromScenario(s);
  State s0 = State::initial(d, s);
  FailureModel m = FailureModel::fromSpec(d, s.model);
};

std::string run(const std::string& command, const std::string& args) {
  return command + " " + shellQuote(kScenario) + " " + args;
}

nlohmann::json jsonOf(const Result& r) {
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  return nlohmann::json::parse(r.out);
}

TEST(EpCommand, PrintsTheEpAndLeavesTheLibraryComputes) {
  World w;
  const Plan plan = parsePlan(w.d, kPick);
  const PlanEvaluation e = evaluatePlan(w.d, w.m, Belief::known(w.s0), plan,
                                        idealGoal(w.d, idealOutcome(w.d, w.s0, plan)));
  auto j = jsonOf(pegaso(run("ep", "--plan " + shellQuote(kPick) + " --json")));
  EXPECT_DOUBLE_EQ(j["ep"].get<double>(), e.ep);
  EXPECT_EQ(j["leaves"].get<double>(), e.leaves);
  EXPECT_EQ(j["plan"], kPick);
  EXPECT_LT(e.ep, 1.0);  // the pick can fail

  Result text = pegaso(run("ep", "--plan " + shellQuote(kPick)));
  EXPECT_EQ(text.code, 0);
  EXPECT_THAT(text.out, StartsWith("EP "));
  EXPECT_THAT(text.out, HasSubstr("on(p3,l3)"));
}

TEST(EpCommand, GoalAsStateAndAsFormulaAgree) {
  auto state = jsonOf(
      pegaso(run("ep", "--plan " + shellQuote(kPick) + " --json --goal " + shellQuote(kPicked))));
  auto formula = jsonOf(pegaso(
      run("ep", "--plan " + shellQuote(kPick) + " --json --goal " + shellQuote("on(p3,l3)"))));
  // The state's On atoms include on(p3,l3) and the others' untouched
  // supports, which can only lose mass.
  EXPECT_GT(state["ep"].get<double>(), 0.0);
  EXPECT_LE(state["ep"].get<double>(), formula["ep"].get<double>());
}

TEST(EpCommand, BadPlansAndGoalsExitTwo) {
  expectInputError(pegaso(run("ep", "--plan 'goTo(p9)'")), "unknown object 'p9'");
  expectInputError(pegaso(run("ep", "--plan 'goTo(p1,p2)'")), "takes 1 argument, not 2");
  expectInputError(pegaso(run("ep", "--plan 'goTo(p1'")), "expected ')'");
  expectInputError(pegaso(run("ep", "--plan 'goTo(p1)' --goal 'on(p1,'")), "--goal");
}

TEST(DiagnoseCommand, TheIdealOutcomeIsExplainedBySuccess) {
  World w;
  const Plan plan = parsePlan(w.d, kPick);
  const State observed = parseState(w.d, kPicked, "test");
  const Diagnosis g = diagnose(w.d, w.m, Belief::known(w.s0), plan, perceptsOf(w.d, observed));
  ASSERT_TRUE(g.consistent);
  auto j = jsonOf(pegaso(run("diagnose", "--plan " + shellQuote(kPick) + " --observed " +
                                             shellQuote(kPicked) + " --json")));
  EXPECT_EQ(j["consistent"], true);
  EXPECT_EQ(j["history"], toStrings(w.d, g.best.event));
  EXPECT_EQ(j["history"], nlohmann::json({"<1,goTo(p3)>", "<1,grasp(p3)>", "<1,moveTo(p3,l3)>"}));
  EXPECT_DOUBLE_EQ(j["probability"].get<double>(), g.best.probability);
  EXPECT_EQ(j["state"], toJson(w.d, observed));
}

TEST(DiagnoseCommand, AnImpossibleObservationIsUnexplainedNotAnError) {
  // p3 on the ground with the end effector at p2: no leaf of the plan.
  const std::string fallen =
      R"({"towers": {"l1": ["p1","p2"], "l2": ["p4","p5","p6"]}, "ground": ["p3"], "holding": null, "ee": "p2"})";
  auto j = jsonOf(pegaso(run("diagnose", "--plan " + shellQuote(kPick) + " --observed " +
                                             shellQuote(fallen) + " --json")));
  EXPECT_EQ(j["consistent"], false);
  EXPECT_EQ(j.count("history"), 0u);
}

TEST(DiagnoseCommand, BadObservationsExitTwo) {
  expectInputError(pegaso(run("diagnose", "--plan 'goTo(p3)' --observed '{bad'")), "--observed");
  expectInputError(
      pegaso(run("diagnose", "--plan 'goTo(p3)' --observed '{\"towers\": {\"l9\": [\"p1\"]}}'")),
      "l9");
}

TEST(TasksCommand, RanksByProgressThenEp) {
  auto j = jsonOf(pegaso(run("tasks", "--json")));
  ASSERT_GE(j["instances"].size(), 2u);
  EXPECT_EQ(j["goal_reached"], false);
  EXPECT_EQ(j["chosen"], 0);
  const auto& is = j["instances"];
  for (size_t i = 1; i < is.size(); ++i) {
    const double p0 = is[i - 1]["progress"], p1 = is[i]["progress"];
    EXPECT_GE(p0, p1 - 1e-12);
    if (p0 - p1 < 1e-12) {
      EXPECT_GE(is[i - 1]["ep"].get<double>(), is[i]["ep"].get<double>() - 1e-12);
    }
  }
  // The first move of the goal: found the p3 tower on l3.
  EXPECT_EQ(is[0]["task"], "found");
  EXPECT_EQ(is[0]["trace"], nlohmann::json({"goTo(p3)", "grasp(p3)", "moveTo(p3,l3)", "goTo(l0)"}));
}

TEST(PerceiveCommand, TheInitialSceneIsSeenAsItIs) {
  World w;
  fs::path out = testDir("perceive") / "out";
  auto j = jsonOf(pegaso(run("perceive", "--json --out " + shellQuote(out.string()))));
  EXPECT_EQ(j["detections"], w.s.payloads.size());
  EXPECT_EQ(j["state"], toJson(w.d, w.s0));
  EXPECT_GT(fs::file_size(out / "perceive.png"), 1000u);
  fs::remove_all(out.parent_path());
}

TEST(ExecCommand, TheHistoryExplainsTheTrueState) {
  World w;
  const std::string plan = kPick + "; goTo(l0)";
  // Over a few seeds, some failures are injected; each run's history must
  // lead, by the theory, to the state read from physics.
  int failed = 0;
  for (int seed = 1; seed <= 10; ++seed) {
    SCOPED_TRACE(seed);
    auto j = jsonOf(pegaso(
        run("exec", "--plan " + shellQuote(plan) + " --seed " + std::to_string(seed) + " --json")));
    EXPECT_EQ(j["seed"], seed);
    EXPECT_EQ(j["mismatches"].size(), 0u);
    ASSERT_EQ(j["actions"].size(), 4u);
    const Event history = parseEvent(w.d, j["history"].get<std::vector<std::string>>());
    EXPECT_EQ(toJson(w.d, stateAfter(w.d, w.s0, history)), j["state"]);
    failed += failureCount(history) > 0;
  }
  EXPECT_GT(failed, 0) << "no failure in ten seeded runs of a pick that fails with P 0.23";
}

TEST(ExecCommand, FramesAfterEachAction) {
  fs::path out = testDir("exec") / "out";
  auto j = jsonOf(pegaso(run(
      "exec", "--plan 'goTo(p3); goTo(l0)' --frames --json --out " + shellQuote(out.string()))));
  EXPECT_EQ(j["frames"], nlohmann::json({"frames/01_top.png", "frames/01_side.png",
                                         "frames/02_top.png", "frames/02_side.png"}));
  for (const auto& f : j["frames"]) EXPECT_GT(fs::file_size(out / f.get<std::string>()), 1000u);
  // Each action filmed, its steps marked.
  for (size_t i = 0; i < j["actions"].size(); ++i) {
    const nlohmann::json& a = j["actions"][i];
    nlohmann::json steps = nlohmann::json::array();
    for (const auto& m : a["clips"]["marks"]) steps.push_back(m["step"]);
    EXPECT_EQ(steps, a["steps"]);
    EXPECT_EQ(a["clips"]["marks"][0]["time"], 0.0);
    EXPECT_NEAR(a["clips"]["sim_seconds"].get<double>(), a["sim_seconds"].get<double>(), 1e-9);
    for (const char* camera : {"top", "side"}) {
      const std::string path = a["clips"]["cameras"][camera]["path"];
      EXPECT_EQ(path, "clips/0" + std::to_string(i + 1) + "_" + camera + ".webm");
      EXPECT_GT(fs::file_size(out / path), 1000u);
    }
  }
  EXPECT_TRUE(fs::exists(out / "exec.json"));
  fs::remove_all(out.parent_path());
}

TEST(ExecCommand, ABadPlanWritesNothing) {
  fs::path out = testDir("exec") / "out";
  expectInputError(
      pegaso(run("exec", "--plan 'grasp(p3,p1)' --frames --out " + shellQuote(out.string()))),
      "grasp takes 1 argument");
  EXPECT_FALSE(fs::exists(out));
  fs::remove_all(out.parent_path());
}

}  // namespace
}  // namespace pegaso::testing_cli
