// The sensor model's estimator (bench/physics/sensor_tally.h) on a synthetic vision
// whose errors are known: true states of express_pallet, each atom's value
// flipped with a known rate per kind and confidence bin, from a seeded
// generator. The estimates fall within a few standard errors of the rates,
// their counts are the atoms given, and no rate is 0 or 1.
#include "bench/physics/sensor_tally.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "bench/physics/random_state.h"
#include "bench/scenario/yaml.h"
#include "reasoning/error.h"

namespace pegaso::physics {
namespace {

// Per kind (PerceptKind's value), per bin of {0.5, 1}: P(says 1 | holds),
// P(says 1 | does not).
struct KnownRates {
  double if_true, if_false;
};
constexpr KnownRates kRates[kPerceptKinds][2] = {
    {{0.80, 0.05}, {0.98, 0.002}},  // isOn
    {{0.70, 0.10}, {0.95, 0.01}},   // isHolding
    {{0.60, 0.20}, {0.90, 0.02}},   // isEEAt
    {{0.85, 0.15}, {0.97, 0.03}},   // isClear
};
constexpr double kBinConfidence[2] = {0.3, 0.9};  // one in each bin

struct Synthetic {
  SensorTally tally{{0.5, 1.0}};
  // [kind][bin]: atoms that held, atoms that did not.
  int64_t held[kPerceptKinds][2] = {}, not_held[kPerceptKinds][2] = {};
};

// `states` random states, every atom of each perceived with the rates above,
// a third of them in the low bin.
Synthetic synthetic(int states, uint64_t seed) {
  const ScenarioFile s =
      loadScenario(std::string(PEGASO_SOURCE_DIR) + "/scenarios/express_pallet.yaml");
  const Domain d = Domain::fromScenario(s);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0, 1);
  Synthetic out;
  for (int i = 0; i < states; ++i) {
    const State truth = State::fromTowers(d, randomTowers(s, rng));
    Percepts seen = perceptsOf(d, truth);
    for (Percept& p : seen) {
      const int k = static_cast<int>(p.kind), bin = unit(rng) < 1.0 / 3 ? 0 : 1;
      const bool holds = p.value == PerceptValue::kTrue;
      const KnownRates& r = kRates[k][bin];
      p.value =
          unit(rng) < (holds ? r.if_true : r.if_false) ? PerceptValue::kTrue : PerceptValue::kFalse;
      p.confidence = kBinConfidence[bin];
      (holds ? out.held : out.not_held)[k][bin]++;
    }
    out.tally.add(d, truth, seen);
  }
  return out;
}

void expectNear(double estimate, double rate, int64_t n) {
  const double se = std::sqrt(rate * (1 - rate) / static_cast<double>(n));
  // Four standard errors, and the smoothing's pull of at most 1 / (n + 2).
  EXPECT_NEAR(estimate, rate, 4 * se + 1.0 / (n + 2)) << "n " << n;
}

TEST(SensorTally, RecoversKnownRatesWithTheirCounts) {
  const Synthetic syn = synthetic(3000, 42);
  const SensorModel m = syn.tally.estimate();
  ASSERT_EQ(m.bin_edges, (std::vector<double>{0.5, 1.0}));
  for (int k = 0; k < kPerceptKinds; ++k) {
    for (int b = 0; b < 2; ++b) {
      SCOPED_TRACE("kind " + std::to_string(k) + " bin " + std::to_string(b));
      const SensorRates& r = m.rates[k][b];
      EXPECT_EQ(r.count_true, syn.held[k][b]);
      EXPECT_EQ(r.count_false, syn.not_held[k][b]);
      ASSERT_GT(r.count_true, 100);
      ASSERT_GT(r.count_false, 100);
      expectNear(r.says_true_if_true, kRates[k][b].if_true, r.count_true);
      expectNear(r.says_true_if_false, kRates[k][b].if_false, r.count_false);
    }
    EXPECT_EQ(syn.tally.unknown(static_cast<PerceptKind>(k)), 0);
  }
  EXPECT_NO_THROW(m.validate());
}

TEST(SensorTally, SmoothsSoNoRateIsZeroOrOne) {
  SensorTally t({0.5, 0.8, 1.0});
  for (int i = 0; i < 50; ++i) {
    t.add(PerceptKind::kIsOn, 0.9, true, true);  // always right
    t.add(PerceptKind::kIsOn, 0.9, false, false);
  }
  const SensorModel m = t.estimate();
  const SensorRates& high = m.rates[static_cast<int>(PerceptKind::kIsOn)][2];
  // Towards the kind's own share over every bin, (50 + 1) / (50 + 2) and 1 / 52.
  EXPECT_DOUBLE_EQ(high.says_true_if_true, (50 + 2 * 51.0 / 52) / 52);
  EXPECT_DOUBLE_EQ(high.says_true_if_false, (0 + 2 * 1.0 / 52) / 52);
  // A bin of isOn that nothing fell in reads as isOn over all bins.
  const SensorRates& thin = m.rates[static_cast<int>(PerceptKind::kIsOn)][0];
  EXPECT_DOUBLE_EQ(thin.says_true_if_true, 51.0 / 52);
  EXPECT_DOUBLE_EQ(thin.says_true_if_false, 1.0 / 52);
  EXPECT_EQ(high.count_true, 50);
  EXPECT_EQ(high.count_false, 50);
  // A kind nothing fell in says nothing: 1/2 either way, no counts.
  const SensorRates& empty = m.rates[static_cast<int>(PerceptKind::kIsClear)][0];
  EXPECT_EQ(empty, (SensorRates{0.5, 0.5, 0, 0}));
}

TEST(SensorTally, ConfidenceOnAnEdgeFallsInTheBinItEnds) {
  SensorTally t({0.5, 1.0});
  t.add(PerceptKind::kIsEEAt, 0.5, true, true);
  t.add(PerceptKind::kIsEEAt, 0.50001, true, false);
  const SensorModel m = t.estimate();
  const auto& r = m.rates[static_cast<int>(PerceptKind::kIsEEAt)];
  EXPECT_EQ(r[0].count_true, 1);
  EXPECT_DOUBLE_EQ(r[0].says_true_if_true, 2.0 / 3);
  EXPECT_EQ(r[1].count_true, 1);
  EXPECT_DOUBLE_EQ(r[1].says_true_if_true, 1.0 / 3);
}

TEST(SensorTally, UnknownPerceptsAreCountedApart) {
  const ScenarioFile s = loadScenario(std::string(PEGASO_SOURCE_DIR) + "/scenarios/single.yaml");
  const Domain d = Domain::fromScenario(s);
  const State truth = State::initial(d, s);
  Percepts seen = perceptsOf(d, truth);
  int64_t holding = 0;
  for (Percept& p : seen)
    if (p.kind == PerceptKind::kIsHolding) p.value = PerceptValue::kUnknown, ++holding;
  SensorTally t;
  t.add(d, truth, seen);
  EXPECT_EQ(t.unknown(PerceptKind::kIsHolding), holding);
  const SensorModel m = t.estimate();
  for (const SensorRates& bin : m.rates[static_cast<int>(PerceptKind::kIsHolding)])
    EXPECT_EQ(bin.count_true + bin.count_false, 0);
}

TEST(SensorTally, BadBinsAreInputErrors) {
  EXPECT_THROW(SensorTally({0.5, 0.9}), InputError);
  EXPECT_THROW(SensorTally({0.8, 0.5, 1.0}), InputError);
  EXPECT_THROW(SensorTally(std::vector<double>{}), InputError);
}

}  // namespace
}  // namespace pegaso::physics
