// TaskChoiceMemo: the remembered choice is the one chooseTask computes
// afresh, in every state the closed loop of a shipped scenario meets and in
// random states, when the memo fills and empties, and from several threads.
#include "controller/golog/task_choice_memo.h"

#include <gtest/gtest.h>

#include <map>
#include <random>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "bench/scenario/yaml.h"
#include "controller/golog/parser.h"
#include "reasoning/injector.h"
#include "tests/fixtures/paths.h"
#include "tests/fixtures/random_towers.h"

namespace pegaso {
namespace {

// Every field of two choices, bit for bit (EP and progress included).
void expectSame(const golog::TaskChoice& a, const golog::TaskChoice& b, const std::string& where) {
  EXPECT_EQ(a.goal_reached, b.goal_reached) << where;
  EXPECT_EQ(a.bounded.describe(), b.bounded.describe()) << where;
  ASSERT_EQ(a.instances.size(), b.instances.size()) << where;
  for (size_t i = 0; i < a.instances.size(); ++i) {
    const golog::TaskInstance &x = a.instances[i], &y = b.instances[i];
    EXPECT_EQ(x.task, y.task) << where << " #" << i;
    EXPECT_EQ(x.task_order, y.task_order) << where << " #" << i;
    EXPECT_EQ(x.trace_order, y.trace_order) << where << " #" << i;
    EXPECT_EQ(x.trace, y.trace) << where << " #" << i;
    EXPECT_EQ(x.ideal, y.ideal) << where << " #" << i;
    EXPECT_EQ(x.progress, y.progress) << where << " #" << i;
    EXPECT_EQ(x.ep, y.ep) << where << " #" << i;
    EXPECT_EQ(x.safe, y.safe) << where << " #" << i;
  }
}

struct Loop {
  explicit Loop(const std::string& file)
      : s(loadScenario(fixtures::shippedScenarioPath(file))),
        d(Domain::fromScenario(s)),
        lib(golog::loadLibrary(s.tasks_path, d)),
        goal(golog::Goal::fromScenario(d, s)),
        model(FailureModel::fromSpec(d, s.model)),
        settings(golog::TaskChoiceSettings::fromSpec(s.controller)) {}
  // chooseTask's choice in x, computed once per state (it is a pure
  // function of the state: the memo's answers are compared with it).
  const golog::TaskChoice& fresh(const State& x) const {
    auto it = computed.find(x);
    if (it == computed.end())
      it = computed.emplace(x, chooseTask(lib, goal, model, Belief::known(x), settings)).first;
    return it->second;
  }
  // States the closed loop meets: from the initial state, a random
  // instance's trace with outcomes sampled from the model, task after task,
  // and random states of the scenario's world besides.
  std::vector<State> states(uint64_t seed, int walks, int random) const {
    std::vector<State> out;
    std::mt19937_64 rng(seed);
    FailureInjector injector(d, model, seed);
    for (int w = 0; w < walks; ++w) {
      State x = State::initial(d, s);
      for (int task = 0; task < 8; ++task) {
        out.push_back(x);
        const golog::TaskChoice& c = fresh(x);
        if (c.instances.empty()) break;
        const golog::TaskInstance& i = c.instances[rng() % c.instances.size()];
        for (const Action& a : i.trace) applyOutcome(d, x, a, injector.sample(x, a));
      }
    }
    for (int r = 0; r < random; ++r)
      out.push_back(State::fromTowers(d, fixtures::randomTowers(s, rng)));
    return out;
  }
  ScenarioFile s;
  Domain d;
  golog::Library lib;
  golog::Goal goal;
  FailureModel model;
  golog::TaskChoiceSettings settings;
  mutable std::map<State, golog::TaskChoice> computed;
};

// The different choices among states: each instance's task, trace and EP.
size_t differentChoices(const Loop& loop, const std::set<State>& states) {
  std::set<std::string> seen;
  for (const State& x : states) {
    std::string text;
    for (const golog::TaskInstance& i : loop.fresh(x).instances)
      text += i.task + ":" + toString(loop.d, i.trace) + ":" + std::to_string(i.ep) + ";";
    seen.insert(text);
  }
  return seen.size();
}

class MemoEveryScenario : public ::testing::TestWithParam<const char*> {};

// With room for every state, each is computed once; asked again, in a
// shuffled order, the memo answers with the first computation.
TEST_P(MemoEveryScenario, RememberedChoicesAreTheFreshOnes) {
  const Loop loop(GetParam());
  std::vector<State> states = loop.states(11, 20, 60);
  golog::TaskChoiceMemo memo(loop.lib, loop.goal, loop.model, loop.settings, 100000);
  for (int pass = 0; pass < 2; ++pass) {
    std::shuffle(states.begin(), states.end(), std::mt19937_64(pass));
    for (const State& x : states) expectSame(*memo.choose(x), loop.fresh(x), x.toString(loop.d));
  }
  const std::set<State> distinct(states.begin(), states.end());
  EXPECT_EQ(memo.size(), distinct.size());
  EXPECT_EQ(memo.misses(), static_cast<int64_t>(distinct.size()));
  // Many states have a choice of their own: one answered with another
  // state's choice would fail above.
  EXPECT_GE(3 * differentChoices(loop, distinct), distinct.size());
}

// A memo of 5 states empties again and again and still answers right.
TEST_P(MemoEveryScenario, AFullMemoEmptiesAndStaysRight) {
  const Loop loop(GetParam());
  const std::vector<State> states = loop.states(12, 3, 20);
  golog::TaskChoiceMemo memo(loop.lib, loop.goal, loop.model, loop.settings, 5);
  for (int pass = 0; pass < 2; ++pass)
    for (const State& x : states) {
      expectSame(*memo.choose(x), loop.fresh(x), x.toString(loop.d));
      EXPECT_LE(memo.size(), 5u);
    }
  EXPECT_GT(memo.misses(),
            static_cast<int64_t>(std::set<State>(states.begin(), states.end()).size()));
}

INSTANTIATE_TEST_SUITE_P(Shipped, MemoEveryScenario,
                         ::testing::ValuesIn(fixtures::kShippedScenarios));

// Two threads sharing one memo get the fresh choices.
TEST(TaskChoiceMemoThreads, TwoThreadsGetTheFreshChoices) {
  const Loop loop("express_pallet.yaml");
  const std::vector<State> states = loop.states(13, 4, 10);
  std::vector<golog::TaskChoice> fresh;
  for (const State& x : states) fresh.push_back(loop.fresh(x));
  golog::TaskChoiceMemo memo(loop.lib, loop.goal, loop.model, loop.settings, 16);
  std::vector<std::vector<std::shared_ptr<const golog::TaskChoice>>> got(2);
  std::vector<std::thread> threads;
  for (int t = 0; t < 2; ++t)
    threads.emplace_back([&, t] {
      for (int pass = 0; pass < 3; ++pass)
        for (const State& x : states) got[t].push_back(memo.choose(x));
    });
  for (std::thread& t : threads) t.join();
  for (int t = 0; t < 2; ++t)
    for (size_t i = 0; i < got[t].size(); ++i)
      expectSame(*got[t][i], fresh[i % states.size()], "thread " + std::to_string(t));
}

}  // namespace
}  // namespace pegaso
