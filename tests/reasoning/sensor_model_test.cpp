// The sensor model: bins, likelihoods, validation, the split of percepts
// into hard and soft ones, and the factored likelihood against the plain one.
#include "reasoning/sensor_model.h"

#include <gtest/gtest.h>

#include "reasoning/error.h"
#include "tests/reasoning/random_cases.h"

namespace pegaso {
namespace {

namespace rc = random_cases;

SensorModel twoBins() {
  SensorModel m;
  m.bin_edges = {0.5, 1.0};
  for (auto& kind : m.rates) kind = {SensorRates{0.8, 0.1, 5, 5}, SensorRates{0.99, 0.01, 5, 5}};
  m.rates[static_cast<int>(PerceptKind::kIsEEAt)][1] = SensorRates{1.0, 0.0, 5, 5};
  return m;
}

TEST(SensorModel, ConfidencesFallInTheFirstBinWhoseEdgeIsNotBelow) {
  const SensorModel m = twoBins();
  EXPECT_EQ(m.bin(0.0), 0);
  EXPECT_EQ(m.bin(0.5), 0);
  EXPECT_EQ(m.bin(0.5000001), 1);
  EXPECT_EQ(m.bin(1.0), 1);
  EXPECT_EQ(m.bin(1.5), 1);  // past the last edge: the last bin
}

TEST(SensorModel, LikelihoodReadsTheRatesOfTheValueAndTheTruth) {
  const SensorModel m = twoBins();
  const Percept said_yes = Percept::isOn(0, 1, PerceptValue::kTrue, 0.3);
  const Percept said_no = Percept::isOn(0, 1, PerceptValue::kFalse, 0.9);
  EXPECT_DOUBLE_EQ(m.likelihood(said_yes, true), 0.8);
  EXPECT_DOUBLE_EQ(m.likelihood(said_yes, false), 0.1);
  EXPECT_DOUBLE_EQ(m.likelihood(said_no, true), 1 - 0.99);
  EXPECT_DOUBLE_EQ(m.likelihood(said_no, false), 1 - 0.01);
  EXPECT_TRUE(SensorModel::exact().isExact());
  EXPECT_FALSE(m.isExact());
}

TEST(SensorModel, ValidateRejectsBadEdgesCountsAndRates) {
  EXPECT_NO_THROW(twoBins().validate());
  SensorModel m = twoBins();
  m.bin_edges = {0.5, 0.9};
  EXPECT_THROW(m.validate(), InputError);
  m = twoBins();
  m.bin_edges = {0.6, 0.5, 1.0};
  EXPECT_THROW(m.validate(), InputError);
  m = twoBins();
  m.rates[2].pop_back();
  EXPECT_THROW(m.validate(), InputError);
  m = twoBins();
  m.rates[1][0].says_true_if_false = 1.5;
  EXPECT_THROW(m.validate(), InputError);
  m = twoBins();
  m.rates[0][1].count_true = -1;
  EXPECT_THROW(m.validate(), InputError);
}

TEST(SensorModel, CertainRatesMakeHardPerceptsAndUncertainOnesSoft) {
  const SensorModel m = twoBins();
  const Percepts ps = {Percept::isEEAt(3, PerceptValue::kFalse, 0.9),  // certain: hard
                       Percept::isEEAt(3, PerceptValue::kTrue, 0.2),   // soft
                       Percept::isOn(0, 1, PerceptValue::kUnknown, 0.9)};
  const SplitPercepts split = splitPercepts(m, ps);
  ASSERT_EQ(split.hard.size(), 1u);
  EXPECT_EQ(split.hard[0].value, PerceptValue::kFalse);
  ASSERT_EQ(split.soft.size(), 1u);
  EXPECT_EQ(split.soft[0], ps[1]);
  // Likelihood 0 under both truths: two contradictory hard percepts.
  SensorModel never = m;
  never.rates[0][1] = {0.0, 0.0, 1, 1};
  const auto both = splitPercepts(never, {Percept::isOn(0, 1, PerceptValue::kTrue, 1.0)});
  ASSERT_EQ(both.hard.size(), 2u);
  EXPECT_NE(both.hard[0].value, both.hard[1].value);
}

TEST(SensorModel, TheFactoredLikelihoodIsThePlainOne) {
  rc::Rng r(5);
  for (int c = 0; c < 2000; ++c) {
    const Domain d = rc::domain(r);
    SensorModel m;
    m.bin_edges = {0.5, 1.0};
    for (auto& kind : m.rates)
      kind = {SensorRates{rc::unit(r), rc::unit(r)}, SensorRates{rc::unit(r), rc::unit(r)}};
    Percepts ps = rc::observation(d, rc::state(d, r), r);
    for (Percept& p : ps) p.confidence = rc::unit(r);
    const LikelihoodTable table(d, m, ps);
    for (int i = 0; i < 5; ++i) {
      const State s = rc::state(d, r);
      const double plain = perceptLikelihood(d, m, s, ps);
      ASSERT_NEAR(table(s), plain, 1e-12 * plain) << "case " << c;
    }
  }
}

}  // namespace
}  // namespace pegaso
