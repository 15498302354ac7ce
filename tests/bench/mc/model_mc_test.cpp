// A Monte Carlo of the model world agrees with the theory: exact perception
// makes every belief true, the map diagnosis reaches the Bayes-optimal
// history accuracy (docs/theory.md, "Bayes-optimal history accuracy"), and
// the injected events follow the injection model.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "bench/mc/runner.h"
#include "bench/mc/summary.h"
#include "tests/bench/mc/fake_worlds.h"

namespace pegaso::mc {
namespace {

TEST(ModelMc, AgreesWithTheTheory) {
  std::vector<std::unique_ptr<Trial>> trials;
  for (int t = 0; t < 2; ++t)
    trials.push_back(
        std::make_unique<Trial>(testing::pallet(), modelWorldFactory(testing::pallet())));
  std::vector<int64_t> indices(300);
  std::iota(indices.begin(), indices.end(), 0);
  Summary s;
  runAll(indices, 11, trials, [&](const RunRecord& r, const std::string&) { s.add(r); });
  const auto j = s.toJson(McParams{}, Timing{});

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

}  // namespace
}  // namespace pegaso::mc
