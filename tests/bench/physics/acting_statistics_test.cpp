// 200 seeded physical executions of a 4-action plan on the express pallet
// with the scenario's injection model: no realisation mismatch, and every
// injected event's frequency inside the 99% binomial interval of its model
// probability (conditioned, as the model is, on the true state before it).
#include <gtest/gtest.h>

#include <map>

#include "bench/physics/acting.h"
#include "bench/scenario/yaml.h"
#include "reasoning/injector.h"
#include "tests/fixtures/world.h"

namespace pegaso::physics {
namespace {

constexpr int kRuns = 200;
constexpr const char* kPlan = "goTo(p3); grasp(p3); moveTo(p3,l3); goTo(l0)";

// Opportunities n, occurrences k, and the model's probability of one event kind.
struct Tally {
  int n = 0, k = 0;
  double p = 0;
};

// Adds one run's history to the tallies: for each control step, its outcome
// against the model's distribution in the state the history has reached.
// Events are told apart by their conditional probability too (" @p").
void tally(const Domain& d, const FailureModel& m, State s, const Event& history,
           std::map<std::string, Tally>& out) {
  for (size_t i = 0; i < history.size(); ++i) {
    const Step& step = history[i];
    if (!step.control) continue;
    const Action& a = step.action;
    const std::string name = toString(d, a);
    const Step* next =
        i + 1 < history.size() && !history[i + 1].control ? &history[i + 1] : nullptr;
    const std::vector<Outcome> outcomes = m.outcomes(d, s, a);
    double failure = 0;
    for (const Outcome& o : outcomes) failure += o.success ? 0 : o.p;
    auto at = [](double p) { return " @" + std::to_string(p); };
    if (poss(d, s, a)) {
      Tally& t = out["<0," + name + ">" + at(failure)];
      t.n += 1, t.k += !step.success, t.p = failure;
    }
    // After a genuine failure: each exogenous row, given the failure.
    if (!step.success && poss(d, s, a))
      for (const Outcome& o : outcomes) {
        if (o.success) continue;
        Tally& t = out[(o.exogenous.type == ExogenousType::kNone ? std::string("none")
                                                                 : toString(d, o.exogenous)) +
                       " after <0," + name + ">" + at(o.p / failure)];
        const Exogenous happened = next ? next->exogenous : Exogenous::none();
        t.n += 1, t.k += happened == o.exogenous, t.p = o.p / failure;
      }
    if (step.success) progressInPlace(d, s, a);
    if (next) {
      applyExogenous(d, s, next->exogenous);
      ++i;
    }
  }
}

TEST(ActingStatistics, TwoHundredExecutionsMatchTheModel) {
  const ScenarioFile s = loadScenario(fixtures::shippedScenarioPath("express_pallet.yaml"));
  const Domain d = Domain::fromScenario(s);
  const FailureModel model = FailureModel::fromSpec(d, s.injected());
  const Plan plan = parsePlan(d, kPlan);
  std::map<std::string, Tally> tallies;
  std::vector<monitor::Mismatch> mismatches;
  int unplanned = 0;
  for (int run = 0; run < kRuns; ++run) {
    const uint64_t seed = 1000 + run;
    sim::World w(s, s.sim, s.vision, seed);
    w.settle();
    Actor actor(s, w, seed);
    for (const Action& a : plan) unplanned += !actor.execute(a).planned;
    mismatches.insert(mismatches.end(), actor.mismatches().begin(), actor.mismatches().end());
    tally(d, model, actor.initial(), actor.history(), tallies);
  }
  for (const monitor::Mismatch& m : mismatches)
    ADD_FAILURE() << "seed " << m.seed << ", after " << m.action << ": expected "
                  << m.expected.toString(d) << ", physical " << m.physical.toString(d);
  EXPECT_EQ(unplanned, 0);
  // The plan starts with a possible goTo, so its failure had kRuns chances.
  int first = 0;
  for (const auto& [event, t] : tallies) first += event.rfind("<0,goTo(p3)>", 0) == 0 ? t.n : 0;
  ASSERT_EQ(first, kRuns);
  for (const auto& [event, t] : tallies) {
    auto [lo, hi] = binomialInterval(t.n, t.p, 0.99);
    EXPECT_GE(t.k, lo) << event << ": " << t.k << " of " << t.n << ", p = " << t.p;
    EXPECT_LE(t.k, hi) << event << ": " << t.k << " of " << t.n << ", p = " << t.p;
    RecordProperty(event, std::to_string(t.k) + "/" + std::to_string(t.n));
  }
  // Nature had its chances: at least one slip and one fall were realised.
  int exogenous = 0;
  for (const auto& [event, t] : tallies)
    if (event.rfind("none", 0) != 0 && event.find(" after ") != std::string::npos) exogenous += t.k;
  EXPECT_GT(exogenous, 0);
}

}  // namespace
}  // namespace pegaso::physics
