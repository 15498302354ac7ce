// `pegaso ep` on a plan whose event tree has more distinct states than the
// memory budget holds: the EP of the default goal still comes (from the
// goal-directed pass), the leaf count is reported as beyond the budget, and
// a formula goal, which needs the whole distribution, fails with one line.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench/scenario/yaml.h"
#include "reasoning/expected_probability.h"
#include "tests/bench/cli/cli_runner.h"

namespace pegaso::testing_cli {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

constexpr int kPayloads = 32, kLandmarks = 12, kTowers = 6;

// 32 payloads in six towers on l1..l6 of a 4 x 3 grid of landmarks, 0.15 m apart
// (2 cm boxes: the towers stay below the stack limits of the rows in front).
std::string bigScenario() {
  std::string y =
      "name: big\nworld:\n  pallet: {at: [0.525, 0.00], size: [0.65, 0.60]}\n"
      "  landmarks:\n";
  for (int i = 0; i < kLandmarks; ++i)
    y += "    - {name: l" + std::to_string(i + 1) + ", at: [" +
         std::to_string(0.3 + 0.15 * (i / 3)) + ", " + std::to_string(-0.2 + 0.2 * (i % 3)) +
         "]}\n";
  y += "  payloads:\n";
  for (int p = 0; p < kPayloads; ++p)
    y += "    - {name: p" + std::to_string(p + 1) +
         ", shape: box, size: [0.01, 0.01, 0.01], color: " + (p % 2 ? "red" : "blue") + "}\n";
  y += "initial:\n";
  for (int t = 0; t < kTowers; ++t) {
    y += "  l" + std::to_string(t + 1) + ": [";
    for (int p = t; p < kPayloads; p += kTowers)
      y += (p == t ? "p" : ", p") + std::to_string(p + 1);
    y += "]\n";
  }
  return y + "goal:\n  towers: {l7: [p31]}\ntasks: " + PEGASO_SOURCE_DIR +
         "/scenarios/tasks/express_pallet.golog\n";
}

// `actions` actions moving tower tops, in turn, onto the free landmarks.
std::string bigPlan(int actions) {
  std::vector<std::vector<int>> towers(kLandmarks);
  for (int p = 0; p < kPayloads; ++p) towers[p % kTowers].push_back(p);
  std::string plan;
  int count = 0;
  for (int k = 0; count < actions; ++k) {
    auto& from = towers[k % kTowers];
    auto& to = towers[kTowers + (k * 5) % (kLandmarks - kTowers)];
    const std::string x = "p" + std::to_string(from.back() + 1);
    const std::string onto = to.empty() ? "l" + std::to_string(&to - towers.data() + 1)
                                        : "p" + std::to_string(to.back() + 1);
    to.push_back(from.back());
    from.pop_back();
    for (const std::string& a :
         {"goTo(" + x + ")", "grasp(" + x + ")", "moveTo(" + x + "," + onto + ")"})
      if (count++ < actions) plan += (plan.empty() ? "" : "; ") + a;
  }
  return plan;
}

// The scenario written to a fresh folder (removed at the end), and loaded.
struct Big {
  fs::path dir = testDir("budget");
  fs::path file = dir / "big.yaml";
  ScenarioFile s = (std::ofstream(file) << bigScenario(), loadScenario(file));
  Domain d = Domain::fromScenario(s);
  State s0 = State::initial(d, s);
  FailureModel m = FailureModel::fromSpec(d, s.model);
  ~Big() { fs::remove_all(dir); }
};

TEST(EpBudget, TheDefaultGoalsEpComesBeyondTheLeafBudget) {
  const Big big;
  const fs::path& file = big.file;
  const std::string plan = bigPlan(60);
  const Plan p = parsePlan(big.d, plan);
  const double ep =
      literalGoalProbability(big.d, big.m, Belief::known(big.s0), p,
                             idealGoalLiterals(big.d, idealOutcome(big.d, big.s0, p)));

  const std::string args = "ep " + shellQuote(file.string()) + " --plan " + shellQuote(plan);
  Result json = pegaso(args + " --json");
  ASSERT_EQ(json.code, 0) << json.err;
  EXPECT_EQ(json.err, "");
  auto j = nlohmann::json::parse(json.out);
  EXPECT_DOUBLE_EQ(j["ep"].get<double>(), ep);
  EXPECT_GT(ep, 0.0);
  EXPECT_TRUE(j["leaves"].is_null());
  EXPECT_EQ(j["leaves_note"], "leaf count beyond the memory budget");

  Result text = pegaso(args);
  ASSERT_EQ(text.code, 0) << text.err;
  EXPECT_THAT(text.out, HasSubstr("(leaf count beyond the memory budget)\n"));

  // A formula needs the whole distribution: one line, exit 1, no output.
  Result formula = pegaso(args + " --goal 'on(p1,l7)'");
  EXPECT_EQ(formula.code, 1);
  EXPECT_EQ(formula.out, "");
  EXPECT_THAT(formula.err, StartsWith("pegaso: error: "));
  EXPECT_THAT(formula.err, HasSubstr("memory budget"));
  EXPECT_EQ(formula.err.find('\n'), formula.err.size() - 1) << formula.err;
}

// Below the budget the leaf count is there, as the whole pass counts it.
TEST(EpBudget, ASmallerPlanKeepsItsLeafCount) {
  const Big big;
  const std::string plan = bigPlan(12);
  const PlanEvaluation e =
      evaluatePlan(big.d, big.m, Belief::known(big.s0), parsePlan(big.d, plan), {});
  Result r =
      pegaso("ep " + shellQuote(big.file.string()) + " --plan " + shellQuote(plan) + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["leaves"].get<double>(), e.leaves);
  EXPECT_EQ(j.count("leaves_note"), 0u);
}

}  // namespace
}  // namespace pegaso::testing_cli
