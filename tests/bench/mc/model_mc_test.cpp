// A Monte Carlo of the model world agrees with the theory: exact perception
// makes every belief true, the map diagnosis reaches the Bayes-optimal
// history accuracy (docs/theory.md, "Bayes-optimal history accuracy"), and
// the injected events follow the injection model; with a wrong model, EP
// promises too much and the diagnosis falls under the true model's optimum.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "bench/mc/runner.h"
#include "bench/mc/summary.h"
#include "tests/bench/mc/fake_worlds.h"

namespace pegaso::mc {
namespace {

// The summary of `runs` runs of scenario `s` in the model world, MC seed 11.
nlohmann::ordered_json modelMc(const ScenarioFile& s, int64_t runs) {
  std::vector<std::unique_ptr<Trial>> trials;
  for (int t = 0; t < 2; ++t) trials.push_back(std::make_unique<Trial>(s, loop::modelWorlds(s)));
  std::vector<int64_t> indices(runs);
  std::iota(indices.begin(), indices.end(), 0);
  Summary summary;
  runAll(indices, 11, trials, [&](const RunRecord& r, const std::string&) { summary.add(r); });
  return summary.toJson(McParams{}, Timing{});
}

TEST(ModelMc, AgreesWithTheTheory) {
  const auto j = modelMc(testing::pallet(), 300);

  EXPECT_EQ(j["state_accuracy"]["value"].get<double>(), 1.0);
  EXPECT_EQ(j["unexplained"]["tasks"], 0);
  EXPECT_EQ(j["mismatches"]["count"], 0);
  // The map diagnosis is right with the optimal probability: the two
  // intervals overlap.
  const auto& h = j["history_accuracy"];
  const auto& o = j["optimal_history_accuracy"];
  EXPECT_LT(h["lo"].get<double>(), o["hi"].get<double>());
  EXPECT_LT(o["lo"].get<double>(), h["hi"].get<double>());
  EXPECT_LT(h["value"].get<double>(), 1.0);
  for (const auto& [kind, e] : j["injected"].items()) {
    if (e["z"].is_null()) continue;
    EXPECT_LT(std::abs(e["z"].get<double>()), 4.0) << kind << ": " << e.dump();
  }
  EXPECT_GT(j["injected"]["grasp_failure"]["observed"].get<int64_t>(), 0);
}

// Grasps failing twice as often as believed: EP promises more than happens,
// and the diagnosis, as good as its own model says it can be, falls under
// what the true model would allow (docs/design.md, "Monte Carlo").
TEST(ModelMc, AWrongModelCostsCalibrationAndAccuracy) {
  const ScenarioFile s =
      loadScenario(fixtures::shippedScenarioPath("express_pallet_mismatch.yaml"));
  const auto j = modelMc(s, 1000);
  const auto& h = j["history_accuracy"];
  const auto& believed = j["optimal_history_accuracy"];
  const auto& truth = j["optimal_history_accuracy_true_model"];
  EXPECT_LT(h["hi"].get<double>(), truth["lo"].get<double>());
  EXPECT_LT(h["hi"].get<double>(), believed["lo"].get<double>());
  EXPECT_NE(truth["value"], believed["value"]);
  double ep = 0, reached = 0, n = 0;
  for (const auto& b : j["calibration"]) {
    ep += b["mean_ep"].get<double>() * b["n"].get<double>();
    reached += b["observed"]["value"].get<double>() * b["n"].get<double>();
    n += b["n"].get<double>();
  }
  EXPECT_GT(ep / n - reached / n, 0.05) << "EP above the observed frequency";
  for (const auto& [kind, e] : j["injected"].items()) {
    if (!e["z"].is_null()) {
      EXPECT_LT(std::abs(e["z"].get<double>()), 4.0) << kind;
    }
  }
}

}  // namespace
}  // namespace pegaso::mc
