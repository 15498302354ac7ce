// The monitor remembers its choices by believed state and its diagnoses by
// state, actions and percepts (reasoning/memo.h): one monitor that has run
// many seeds runs each the way a fresh monitor does, task for task and
// diagnosis for diagnosis, in every shipped scenario's model world, looking
// after each task or after each action.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <tuple>

#include "bench/scenario/yaml.h"
#include "controller/golog/parser.h"
#include "controller/monitor/model_world.h"
#include "controller/monitor/monitor.h"
#include "tests/fixtures/paths.h"

namespace pegaso::monitor {
namespace {

// A double, every bit of it.
std::string exact(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%a", v);
  return buf;
}

// The instances' names, traces, EP and progress, one line each.
std::string rows(const Domain& d, const std::vector<golog::TaskInstance>& v) {
  std::string out;
  for (const golog::TaskInstance& i : v)
    out += i.task + " " + toString(d, i.trace) + " " + exact(i.ep) + " " + exact(i.progress) +
           (i.safe ? "\n" : " unsafe\n");
  return out;
}

std::string explanation(const Domain& d, const Explanation& e) {
  return toString(d, e.event) + " " + exact(e.probability) + " " + exact(e.posterior) + " | ";
}

// A diagnosis: its explanations with their probabilities, its state.
std::string diagnosis(const Domain& d, const Diagnosis& g) {
  std::string out = g.consistent ? "consistent " : "unexplained ";
  out += explanation(d, g.best);
  for (const Explanation& e : g.alternatives) out += explanation(d, e);
  out += " " + g.state.toString(d) + " " + exact(g.state_posterior) + " " + exact(g.evidence);
  return out + (g.perceived ? " perceived " + g.perceived->toString(d) : "");
}

// What a run decided and believed, task by task.
std::string transcript(const Domain& d, const RunResult& r) {
  std::string out = std::string(stopReasonName(r.stop)) + "\n" + rows(d, r.refused);
  for (const TaskRecord& t : r.tasks) {
    out += "task " + std::to_string(t.index) + " from " + t.believed_before.toString(d) + "\n";
    out += rows(d, {t.chosen}) + "refused\n" + rows(d, t.refused) + "beaten\n" + rows(d, t.beaten);
    out += "ideal " + t.chosen.ideal.toString(d) + " executed " + std::to_string(t.executed);
    out += " " + std::string(beliefSourceName(t.belief_source)) + " ";
    out += diagnosis(d, t.diagnosis) + " " + t.believed_after.toString(d) + "\n";
  }
  return out + r.final_believed.toString(d);
}

// A shipped scenario, and whether the monitor looks after every action.
class RememberingMonitor : public ::testing::TestWithParam<std::tuple<const char*, bool>> {};

TEST_P(RememberingMonitor, AMonitorThatRanManySeedsRunsEachLikeAFreshOne) {
  ScenarioFile s = loadScenario(fixtures::shippedScenarioPath(std::get<0>(GetParam())));
  if (std::get<1>(GetParam())) s.controller.observe = "after_action";
  const Domain d = Domain::fromScenario(s);
  const golog::Library lib = golog::loadLibrary(s.tasks_path, d);
  const golog::Goal goal = golog::Goal::fromScenario(d, s);
  const FailureModel model = FailureModel::fromSpec(d, s.model);
  const MonitorSettings settings = MonitorSettings::fromSpec(s.controller, s.model);
  const State initial = State::initial(d, s);
  auto world = [&](uint64_t seed) {
    return ModelWorld(d, FailureModel::fromSpec(d, s.injected()), initial, seed);
  };
  const Monitor reused(d, lib, goal, model, settings);
  int tasks = 0;
  for (uint64_t seed = 1; seed <= 150; ++seed) {
    ModelWorld w1 = world(seed), w2 = world(seed);
    const RunResult warm = reused.run(w1, initial);
    const RunResult fresh = Monitor(d, lib, goal, model, settings).run(w2, initial);
    ASSERT_EQ(transcript(d, warm), transcript(d, fresh)) << "seed " << seed;
    tasks += static_cast<int>(warm.tasks.size());
  }
  EXPECT_GT(tasks, 150);  // the runs did choose, many times
}

INSTANTIATE_TEST_SUITE_P(Shipped, RememberingMonitor,
                         ::testing::Combine(::testing::ValuesIn(fixtures::kShippedScenarios),
                                            ::testing::Bool()));

}  // namespace
}  // namespace pegaso::monitor
