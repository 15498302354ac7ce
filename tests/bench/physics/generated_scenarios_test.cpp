// The closed loop on scenarios drawn by the generator (bench/scenario/generate.h)
// for every shape, with fixed seeds, run as the commands run them
// (bench/loop/closed_loop.h, bench/physics/world_factory.h):
//   - in the model world with nothing failing (every success probability 1,
//     believed and injected), every run reaches the goal and the belief is
//     the true state after every task;
//   - in the model world with the scenarios' own failures, every run stops
//     at the goal or at max_tasks, with no realisation mismatch;
//   - in physics with the scenarios' own failures, the same, and no sim fault.
// A failure names the scenario, the generator's arguments and what went wrong;
// each test prints how its runs stopped.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "bench/loop/closed_loop.h"
#include "bench/physics/world_factory.h"
#include "bench/scenario/generate.h"
#include "controller/monitor/monitor.h"
#include "reasoning/action.h"
#include "tests/fixtures/closed_loop.h"

namespace pegaso::physics {
namespace {

const char* const kFolder = PEGASO_SOURCE_DIR "/scenarios";  // beside the shipped library

struct Generated {
  std::string label;  // the scenario's name and the arguments that drew it
  ScenarioFile s;
};

std::string argumentsOf(const GenerateSpec& spec) {
  std::string shapes;
  for (Shape s : spec.shapes) shapes += (shapes.empty() ? "" : ",") + std::string(shapeName(s));
  return "--payloads " + std::to_string(spec.payloads) + " --landmarks " +
         std::to_string(spec.landmarks) + " --shapes " + shapes + " --seed " +
         std::to_string(spec.seed);
}

// `count` scenarios per shape set (each shape alone, then all four) and size
// (payloads, landmarks), the seeds from `seed` on.
std::vector<Generated> generated(int count, uint64_t seed,
                                 const std::vector<std::pair<int, int>>& sizes) {
  const std::vector<std::vector<Shape>> shape_sets{
      {Shape::kBox},
      {Shape::kCylinder},
      {Shape::kSphere},
      {Shape::kEllipsoid},
      {Shape::kBox, Shape::kCylinder, Shape::kSphere, Shape::kEllipsoid}};
  std::vector<Generated> out;
  for (const auto& shapes : shape_sets)
    for (const auto& [payloads, landmarks] : sizes) {
      GenerateSpec spec{payloads, landmarks, shapes, count, seed++};
      // Round payloads alone stand one a landmark.
      if (shapes.size() == 1 && (shapes[0] == Shape::kSphere || shapes[0] == Shape::kEllipsoid))
        spec.payloads = std::min(payloads, landmarks);
      for (GeneratedScenario& g : generateScenarios(spec, kFolder))
        out.push_back({g.name + " (" + argumentsOf(spec) + ")", std::move(g.scenario)});
    }
  return out;
}

// How one run went: its stop, and what broke a property, empty when none did.
struct Outcome {
  monitor::StopReason stop = monitor::StopReason::kGoal;
  size_t tasks = 0, mismatches = 0;
  std::string fault, wrong_belief;
  std::string chosen;        // the tasks' procedures, in order
  std::string final_belief;  // the believed state at the stop
};

Outcome runOnce(const ScenarioFile& s, const std::string& world) {
  const loop::ClosedLoop loop(s, worldFactory(s, world));
  const std::unique_ptr<monitor::World> w = loop.world(s.seed);
  Outcome o;
  const monitor::RunResult r = loop.run(*w, [&](const monitor::TaskRecord& t) {
    o.chosen += (o.chosen.empty() ? "" : ", ") + t.chosen.task;
    const State truth = w->truth().state;
    if (o.wrong_belief.empty() && !(t.believed_after == truth))
      o.wrong_belief = "after task " + std::to_string(t.index) + " (" +
                       toString(loop.d, t.chosen.trace) + ") believed " +
                       t.believed_after.toString(loop.d) + ", true " + truth.toString(loop.d);
  });
  o.stop = r.stop;
  o.tasks = r.tasks.size();
  o.fault = r.fault;
  o.mismatches = w->truth().mismatches.size();
  o.final_belief = r.final_believed.toString(loop.d);
  return o;
}

// Runs every scenario in `world`; `broken` says what of an outcome breaks
// the property (empty: nothing). Fails listing every broken run, and prints
// the stop reasons.
void expectEveryRun(const std::vector<Generated>& scenarios, const std::string& world,
                    const std::function<std::string(const Outcome&)>& broken) {
  std::map<std::string, int> stops;
  std::string failures;
  int failed = 0;
  for (const Generated& g : scenarios) {
    std::string why;
    Outcome o;
    try {
      o = runOnce(g.s, world);
      ++stops[monitor::stopReasonName(o.stop)];
      why = broken(o);
    } catch (const std::exception& e) {
      ++stops["exception"];
      why = std::string("threw: ") + e.what();
    }
    if (why.empty()) continue;
    ++failed;
    failures += "\n  " + g.label + ", world seed " + std::to_string(g.s.seed) + ": " + why;
  }
  std::string summary;
  for (const auto& [stop, n] : stops) summary += " " + stop + " " + std::to_string(n);
  std::printf("%s world, %zu generated scenarios, stops:%s; %d broken\n", world.c_str(),
              scenarios.size(), summary.c_str(), failed);
  EXPECT_EQ(failed, 0) << failed << " of " << scenarios.size()
                       << " runs broke the property:" << failures;
}

std::string stopLine(const Outcome& o) {
  return std::string("stop ") + monitor::stopReasonName(o.stop) + " after " +
         std::to_string(o.tasks) + " tasks (" + o.chosen + ") believing " + o.final_belief +
         (o.fault.empty() ? "" : "; fault: " + o.fault);
}

const std::vector<std::pair<int, int>> kModelSizes{{2, 2}, {3, 3}, {4, 3}, {5, 4}, {6, 5}};

TEST(GeneratedScenarios, ModelWorldWithoutFailuresReachesEveryGoalWithTrueBeliefs) {
  std::vector<Generated> scenarios = generated(20, 1000, kModelSizes);
  for (Generated& g : scenarios) g.s = fixtures::withoutFailures(g.s);
  expectEveryRun(scenarios, "model", [](const Outcome& o) -> std::string {
    if (o.stop != monitor::StopReason::kGoal) return stopLine(o);
    if (!o.wrong_belief.empty()) return o.wrong_belief;
    return o.mismatches ? std::to_string(o.mismatches) + " mismatches" : "";
  });
}

TEST(GeneratedScenarios, ModelWorldWithFailuresStopsAtTheGoalOrTheTaskBound) {
  const std::vector<Generated> scenarios = generated(20, 2000, kModelSizes);
  expectEveryRun(scenarios, "model", [](const Outcome& o) -> std::string {
    if (o.stop != monitor::StopReason::kGoal && o.stop != monitor::StopReason::kMaxTasks)
      return stopLine(o);
    return o.mismatches ? std::to_string(o.mismatches) + " mismatches" : "";
  });
}

TEST(GeneratedScenarios, PhysicsWithFailuresStopsAtTheGoalOrTheTaskBound) {
  const std::vector<Generated> scenarios = generated(3, 3000, {{2, 2}, {3, 3}, {4, 4}});
  expectEveryRun(scenarios, "physics", [](const Outcome& o) -> std::string {
    if (o.stop != monitor::StopReason::kGoal && o.stop != monitor::StopReason::kMaxTasks)
      return stopLine(o);
    return o.mismatches ? std::to_string(o.mismatches) + " mismatches" : "";
  });
}

// Runs where a heavy payload was set on a light tower, once seen to move
// payloads no step named: a 0.81 kg sphere on a 0.08 kg cylinder
// (gen_98010_3), a 0.93 kg ellipsoid on a 0.14 kg box atop a 0.09 kg cylinder
// (gen_98006_1), a 0.82 kg cylinder on a box atop two cylinders (gen_98008_1).
// The arm sagged under the payload's weight and pressed it onto the tower
// before letting go.
TEST(GeneratedScenarios, PhysicsHeavyPayloadsSetOnLightTowersMoveNothingElse) {
  const std::vector<Shape> all{Shape::kBox, Shape::kCylinder, Shape::kSphere, Shape::kEllipsoid};
  std::vector<Generated> scenarios;
  for (const auto& [spec, which] : std::vector<std::pair<GenerateSpec, size_t>>{
           {{5, 3, all, 3, 98010}, 2}, {{7, 6, all, 3, 98006}, 0}, {{8, 4, all, 3, 98008}, 0}}) {
    std::vector<GeneratedScenario> g = generateScenarios(spec, kFolder);
    ASSERT_LT(which, g.size());
    scenarios.push_back({g[which].name + " (" + argumentsOf(spec) + ")", g[which].scenario});
  }
  expectEveryRun(scenarios, "physics", [](const Outcome& o) -> std::string {
    if (o.stop != monitor::StopReason::kGoal && o.stop != monitor::StopReason::kMaxTasks)
      return stopLine(o);
    return o.mismatches ? std::to_string(o.mismatches) + " mismatches" : "";
  });
}

}  // namespace
}  // namespace pegaso::physics
