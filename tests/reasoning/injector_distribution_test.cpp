// The failure injector samples exactly the reasoning library's distribution,
// on the state it is given (no physics here).
#include <gtest/gtest.h>

#include <map>

#include "reasoning/failure_model.h"
#include "reasoning/injector.h"

namespace pegaso {
namespace {

Domain domain() { return Domain({"p1", "p2", "p3"}, {"l1", "l2", "l3"}); }

State towers(const Domain& d, const std::string& ee) {
  return State::fromTowers(d, Towers{{{"l1", {"p1", "p2"}}}, {"p3"}, "", ee});
}

TEST(Injector, PickOutcomeFollowsCumulativeMass) {
  std::vector<Outcome> o{
      {true, false, {}, 0.5}, {false, false, {}, 0.3}, {false, false, Exogenous::slip(), 0.2}};
  EXPECT_TRUE(pickOutcome(o, 0.0).success);
  EXPECT_TRUE(pickOutcome(o, 0.4999).success);
  EXPECT_FALSE(pickOutcome(o, 0.5).success);
  EXPECT_EQ(pickOutcome(o, 0.79).exogenous.type, ExogenousType::kNone);
  EXPECT_EQ(pickOutcome(o, 0.8).exogenous.type, ExogenousType::kSlip);
  // Rounding beyond the sum picks the last outcome with mass.
  o.back().p = 0.1999999;
  EXPECT_EQ(pickOutcome(o, 0.9999999).exogenous.type, ExogenousType::kSlip);
}

TEST(Injector, BinomialIntervalHoldsItsMass) {
  auto [lo, hi] = binomialInterval(200, 0.05, 0.99);
  EXPECT_LE(lo, 10);
  EXPECT_GE(hi, 10);
  EXPECT_GT(lo, 0);
  EXPECT_LT(hi, 30);
  EXPECT_EQ(binomialInterval(10, 0.0, 0.99), std::make_pair(0, 0));
  EXPECT_EQ(binomialInterval(10, 1.0, 0.99), std::make_pair(10, 10));
}

// Frequencies of every outcome of grasp(p2) (possible: p2 is clear, the ee
// at p2) over many draws: each inside its 99.9% binomial interval.
TEST(Injector, SamplesTheModelsOutcomes) {
  const Domain d = domain();
  ModelSpec spec;
  spec.grasp.p = 0.7;  // make failures, and what follows them, frequent
  const FailureModel model = FailureModel::fromSpec(d, spec);
  const State s = towers(d, "p2");
  const Action a = Action::grasp(*d.find("p2"));
  const std::vector<Outcome> expected = model.outcomes(d, s, a);
  ASSERT_GE(expected.size(), 5u);  // success, failure with none, fall, two shifts
  FailureInjector injector(d, model, 42);
  const int n = 20000;
  std::map<std::string, int> count;
  auto key = [&](const Outcome& o) {
    std::string k(o.success ? "1 " : "0 ");
    if (o.exogenous.type != ExogenousType::kNone) k.append(toString(d, o.exogenous));
    return k;
  };
  for (int i = 0; i < n; ++i) ++count[key(injector.sample(s, a))];
  for (const Outcome& o : expected) {
    auto [lo, hi] = binomialInterval(n, o.p, 0.999);
    EXPECT_GE(count[key(o)], lo) << key(o);
    EXPECT_LE(count[key(o)], hi) << key(o);
  }
  EXPECT_TRUE(injector.history().empty());  // sample() records nothing
}

TEST(Injector, RecordsTheTrueHistoryInEventNotation) {
  const Domain d = domain();
  ModelSpec spec;
  spec.goTo.p = 0.0;  // always fails, and slips with 0.3
  FailureInjector injector(d, FailureModel::fromSpec(d, spec), 7);
  const State s = towers(d, "l0");
  for (int i = 0; i < 30; ++i) injector.inject(s, Action::goTo(*d.find("p2")));
  int failures = 0, slips = 0;
  for (const Step& step : injector.history()) {
    failures += step.control && !step.success;
    slips += !step.control && step.exogenous.type == ExogenousType::kSlip;
  }
  EXPECT_EQ(failures, 30);
  EXPECT_GT(slips, 0);
  EXPECT_LT(slips, 30);
  EXPECT_EQ(toStrings(d, injector.history()).front(), "<0,goTo(p2)>");
}

TEST(Injector, ForcedFailureWhenPossDoesNotHold) {
  const Domain d = domain();
  FailureInjector injector(d, FailureModel::fromSpec(d, ModelSpec{}), 1);
  // grasp(p1): p1 is under p2.
  const Outcome o = injector.inject(towers(d, "p1"), Action::grasp(*d.find("p1")));
  EXPECT_FALSE(o.success);
  EXPECT_TRUE(o.forced);
  EXPECT_EQ(o.exogenous.type, ExogenousType::kNone);
  EXPECT_EQ(injector.history().size(), 1u);
}

TEST(Injector, SameSeedSameDraws) {
  const Domain d = domain();
  const FailureModel model = FailureModel::fromSpec(d, ModelSpec{});
  FailureInjector a(d, model, 9), b(d, model, 9);
  const State s = towers(d, "p2");
  for (int i = 0; i < 200; ++i) {
    a.inject(s, Action::grasp(*d.find("p2")));
    b.inject(s, Action::grasp(*d.find("p2")));
  }
  EXPECT_EQ(a.history(), b.history());
}

}  // namespace
}  // namespace pegaso
