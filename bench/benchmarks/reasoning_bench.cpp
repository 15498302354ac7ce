// Expected probability and diagnosis against the plan length n = 4, 8, 16,
// 32 on the 8-payload, 6-landmark scenario (scenarios/large.yaml), the
// forward DP over distinct states against plain leaf enumeration (the test
// oracle) where the latter finishes, diagnosis from a belief of up to 16
// states, and what vision alone supports at 8, 16 and 32 payloads. Counters: leaves of the event
// tree and distinct final states.
#include <benchmark/benchmark.h>

#include "bench/scenario/yaml.h"
#include "reasoning/diagnosis.h"
#include "reasoning/expected_probability.h"
#include "reasoning/percepts_belief.h"
#include "tests/reasoning/leaf_oracle.h"

namespace pegaso {
namespace {

// scenarios/large.yaml: l1: [p1, p2, p3], l2: [p4, p5, p6], l3: [p7, p8];
// goal l4: [p1, p5, p3, p7], l5: [p2, p6, p4, p8]; its model.
struct Large {
  ScenarioFile scenario = loadScenario(PEGASO_SOURCE_DIR "/scenarios/large.yaml");
  Domain d = Domain::fromScenario(scenario);
  State s0 = State::initial(d, scenario);
  FailureModel m = FailureModel::fromSpec(d, scenario.model);

  // n/4 tasks goTo(x); grasp(x); moveTo(x, y); goTo(l0) towards the goal:
  // park p3 on l6, found both towers, then build on them.
  Plan plan(int n) const {
    const char* moves[][2] = {{"p3", "l6"}, {"p2", "l5"}, {"p1", "l4"}, {"p6", "p2"},
                              {"p5", "p1"}, {"p3", "p5"}, {"p4", "p6"}, {"p8", "p4"}};
    std::string text;
    for (int t = 0; t < n / 4; ++t) {
      std::string x = moves[t][0], y = moves[t][1];
      text += (t ? "; " : "") +
              ("goTo(" + x + "); grasp(" + x + "); moveTo(" + x + "," + y + "); goTo(l0)");
    }
    return parsePlan(d, text);
  }
};

const Large& large() {
  static const Large l;
  return l;
}

// What vision sees after the plan when a grasp failed and its payload fell
// (the state of a likely non-ideal leaf): every percept known, or (partial)
// only where the end effector is and what it holds.
Percepts observed(const Large& w, const Plan& plan, bool partial) {
  State s = w.s0;
  for (size_t i = 0; i < plan.size(); ++i) {
    const bool fail = i == (plan.size() == 4 ? 1u : 5u);
    if (!poss(w.d, s, plan[i])) continue;  // a forced failure
    if (!fail) progressInPlace(w.d, s, plan[i]);
    if (fail) applyExogenous(w.d, s, Exogenous::fall(plan[i].x));
  }
  Percepts ps = perceptsOf(w.d, s);
  if (partial)
    for (auto& p : ps)
      if (p.kind != PerceptKind::kIsEEAt && p.kind != PerceptKind::kIsHolding)
        p.value = PerceptValue::kUnknown;
  return ps;
}

void BM_EvaluatePlanDP(benchmark::State& st) {
  const Large& w = large();
  Plan plan = w.plan(static_cast<int>(st.range(0)));
  Belief b = Belief::known(w.s0);
  auto goal = idealGoal(w.d, idealOutcome(w.d, w.s0, plan));
  PlanEvaluation e;
  for (auto _ : st) {
    e = evaluatePlan(w.d, w.m, b, plan, goal);
    benchmark::DoNotOptimize(e);
  }
  st.counters["ep"] = e.ep;
  st.counters["leaves"] = e.leaves;
  st.counters["states"] = static_cast<double>(finalStates(w.d, w.m, b, plan).size());
  st.SetComplexityN(st.range(0));
}

// EP of the plan's ideal outcome alone, by the goal-directed pass.
void BM_GoalProbabilityDP(benchmark::State& st) {
  const Large& w = large();
  Plan plan = w.plan(static_cast<int>(st.range(0)));
  Belief b = Belief::known(w.s0);
  Percepts goal = idealGoalLiterals(w.d, idealOutcome(w.d, w.s0, plan));
  double ep = 0;
  for (auto _ : st) {
    ep = literalGoalProbability(w.d, w.m, b, plan, goal);
    benchmark::DoNotOptimize(ep);
  }
  st.counters["ep"] = ep;
  st.SetComplexityN(st.range(0));
}

// Arguments: n, whether the observation is partial, k alternatives.
void BM_DiagnoseDP(benchmark::State& st) {
  const Large& w = large();
  Plan plan = w.plan(static_cast<int>(st.range(0)));
  Belief b = Belief::known(w.s0);
  Percepts ps = observed(w, plan, st.range(1) != 0);
  Diagnosis g;
  for (auto _ : st) {
    g = diagnose(w.d, w.m, b, plan, ps, Preference::kMap, static_cast<int>(st.range(2)));
    benchmark::DoNotOptimize(g);
  }
  st.counters["consistent"] = g.consistent;
  st.counters["probability"] = g.best.probability;
  st.counters["posterior"] = g.best.posterior;
  st.SetComplexityN(st.range(0));
}

// A sensor model with no certain rate, two confidence bins (rates of the
// order `pegaso calibrate` measures under depth noise): every percept
// weighs, none prunes.
SensorModel noisySensor() {
  SensorModel m;
  m.bin_edges = {0.5, 1.0};
  const SensorRates low[] = {{0.90, 0.03}, {0.88, 0.05}, {0.80, 0.05}, {0.90, 0.01}};
  const SensorRates high[] = {{0.99, 0.002}, {0.98, 0.01}, {0.95, 0.01}, {0.99, 0.001}};
  for (int k = 0; k < kPerceptKinds; ++k) m.rates[k] = {low[k], high[k]};
  return m;
}

// Every percept known and weighed by noisySensor(), three alternatives.
void BM_DiagnoseLikelihood(benchmark::State& st) {
  const Large& w = large();
  Plan plan = w.plan(static_cast<int>(st.range(0)));
  Belief b = Belief::known(w.s0);
  Percepts ps = observed(w, plan, false);
  const SensorModel sensor = noisySensor();
  Diagnosis g;
  for (auto _ : st) {
    g = diagnose(w.d, w.m, b, plan, ps, sensor, Preference::kMap, 3);
    benchmark::DoNotOptimize(g);
  }
  st.counters["probability"] = g.best.probability;
  st.counters["posterior"] = g.best.posterior;
  st.counters["state_posterior"] = g.state_posterior;
  st.counters["dropped"] = g.dropped;
  st.SetComplexityN(st.range(0));
}

// A belief of k states (1..16) around the initial one, as a carried
// posterior holds them: the initial state, or one of its top payloads
// fallen or shifted, with the end effector home or lost; masses halving
// from the initial state on.
Belief aroundInitial(const Large& w, int k) {
  auto id = [&](const char* name) { return w.d.find(name).value(); };
  const Exogenous changes[] = {Exogenous::none(),
                               Exogenous::fall(id("p3")),
                               Exogenous::fall(id("p6")),
                               Exogenous::fall(id("p8")),
                               Exogenous::shift(id("p3"), id("l4")),
                               Exogenous::shift(id("p3"), id("l5")),
                               Exogenous::shift(id("p3"), id("l6")),
                               Exogenous::shift(id("p6"), id("l4"))};
  std::vector<std::pair<State, double>> worlds;
  double mass = 1;
  for (bool lost : {false, true})
    for (const Exogenous& e : changes) {
      State s = w.s0;
      if (e.type != ExogenousType::kNone) applyExogenous(w.d, s, e);
      if (lost) applyExogenous(w.d, s, Exogenous::slip());
      worlds.emplace_back(s, mass);
      mass /= 2;
    }
  worlds.resize(k);
  return Belief::weighted(std::move(worlds));
}

// Diagnosis from a belief of range(1) states, every percept known, exact
// (range(2) 0) or weighed by noisySensor(), three alternatives and the
// posterior: what the monitor runs after a task with a carried belief.
void BM_DiagnoseBelief(benchmark::State& st) {
  const Large& w = large();
  Plan plan = w.plan(static_cast<int>(st.range(0)));
  const Belief b = aroundInitial(w, static_cast<int>(st.range(1)));
  Percepts ps = observed(w, plan, false);
  const SensorModel sensor = st.range(2) ? noisySensor() : SensorModel::exact();
  Diagnosis g;
  for (auto _ : st) {
    g = diagnose(w.d, w.m, b, plan, ps, sensor, Preference::kMap, 3, true);
    benchmark::DoNotOptimize(g);
  }
  st.counters["consistent"] = g.consistent;
  st.counters["posterior_states"] = static_cast<double>(g.posterior.worlds.size());
  st.counters["state_posterior"] = g.state_posterior;
}

// What vision alone supports (percepts_belief.h) in the initial scene of
// large.yaml, sixteen.yaml or thirty_two.yaml (range(0) 8, 16, 32
// payloads), weighed by noisySensor(), every percept known with one isOn
// percept in 50 reversed (range(1) 0), or only where the end effector is
// and what it holds (range(1) 1: every support open, ties everywhere).
void BM_PerceptsBelief(benchmark::State& st) {
  const char* file = st.range(0) == 8 ? "large" : st.range(0) == 16 ? "sixteen" : "thirty_two";
  const ScenarioFile s =
      loadScenario(std::string(PEGASO_SOURCE_DIR "/scenarios/") + file + ".yaml");
  const Domain d = Domain::fromScenario(s);
  Percepts ps = perceptsOf(d, State::initial(d, s));
  int reversed = 0;
  for (size_t i = 0; i < ps.size(); ++i) {
    Percept& p = ps[i];
    if (st.range(1) == 1 && p.kind != PerceptKind::kIsEEAt && p.kind != PerceptKind::kIsHolding)
      p.value = PerceptValue::kUnknown;
    else if (st.range(1) == 0 && p.kind == PerceptKind::kIsOn && i % 50 == 7) {
      p.value = p.value == PerceptValue::kTrue ? PerceptValue::kFalse : PerceptValue::kTrue;
      ++reversed;
    }
  }
  const SensorModel sensor = noisySensor();
  PerceptsBelief b;
  for (auto _ : st) {
    b = perceptsBelief(d, sensor, ps);
    benchmark::DoNotOptimize(b);
  }
  st.counters["reversed"] = reversed;
  st.counters["complete"] = b.complete;
  st.counters["states"] = static_cast<double>(b.belief.worlds.size());
  st.counters["dropped"] = b.dropped;
  st.counters["first_is_initial"] =
      !b.belief.worlds.empty() && b.belief.worlds[0].first == State::initial(d, s);
}

// Leaf enumeration, where the tree is small enough to list.
constexpr double kMaxLeaves = 2e6;

bool tooLarge(benchmark::State& st, const Large& w, const Plan& plan) {
  double leaves = evaluatePlan(w.d, w.m, Belief::known(w.s0), plan, {}).leaves;
  st.counters["leaves"] = leaves;
  if (leaves <= kMaxLeaves) return false;
  st.SkipWithError("too many leaves to enumerate");
  return true;
}

void BM_EvaluatePlanLeaves(benchmark::State& st) {
  const Large& w = large();
  Plan plan = w.plan(static_cast<int>(st.range(0)));
  if (tooLarge(st, w, plan)) return;
  auto goal = idealGoal(w.d, idealOutcome(w.d, w.s0, plan));
  for (auto _ : st) {
    auto ls = oracle::leaves(w.d, w.m, Belief::known(w.s0), plan);
    benchmark::DoNotOptimize(oracle::expectedProbability(ls, goal));
  }
}

void BM_DiagnoseLeaves(benchmark::State& st) {
  const Large& w = large();
  Plan plan = w.plan(static_cast<int>(st.range(0)));
  if (tooLarge(st, w, plan)) return;
  Percepts ps = observed(w, plan, false);
  for (auto _ : st) {
    auto ls = oracle::leaves(w.d, w.m, Belief::known(w.s0), plan);
    benchmark::DoNotOptimize(oracle::bestConsistent(w.d, false, ls, ps, 4));
  }
}

BENCHMARK(BM_EvaluatePlanDP)
    ->RangeMultiplier(2)
    ->Range(4, 32)
    ->Complexity()
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_GoalProbabilityDP)
    ->RangeMultiplier(2)
    ->Range(4, 32)
    ->Complexity()
    ->Unit(benchmark::kMicrosecond);
// Every percept known, three alternatives (what `pegaso diagnose` shows).
BENCHMARK(BM_DiagnoseDP)
    ->Name("BM_DiagnoseDP_Full")
    ->ArgsProduct({{4, 8, 16, 32}, {0}, {3}})
    ->Complexity()
    ->Unit(benchmark::kMicrosecond);
// Only the end effector and the gripper seen: nothing prunes the tree.
BENCHMARK(BM_DiagnoseDP)
    ->Name("BM_DiagnoseDP_Partial")
    ->ArgsProduct({{4, 8, 16, 32}, {1}, {0, 3}})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DiagnoseLikelihood)
    ->RangeMultiplier(2)
    ->Range(4, 32)
    ->Complexity()
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DiagnoseBelief)
    ->ArgsProduct({{8, 32}, {1, 4, 16}, {0, 1}})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PerceptsBelief)
    ->ArgNames({"payloads", "partial"})
    ->ArgsProduct({{8, 16, 32}, {0, 1}})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_EvaluatePlanLeaves)->RangeMultiplier(2)->Range(4, 32)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DiagnoseLeaves)->RangeMultiplier(2)->Range(4, 32)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace pegaso

BENCHMARK_MAIN();
