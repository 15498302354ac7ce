// The closed loop in physics with the express pallet's own failure model,
// one test a seed for seeds 1..30 (bench/physics/physics_world.h): every run ends
// with a stop reason; whenever vision fixed the true state, the belief is
// the true state; and whenever the belief was true before a task and vision
// made no mistake after it (no known percept false of the true state), the
// belief is true after it.
//
// The look-alike payloads of the express pallet (p1 and p5 are red boxes,
// p2 and p6 blue cylinders) are named by no belief at the seam, so an
// observation fixes no state there: the second check is the one that bites.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "bench/physics/physics_world.h"
#include "bench/scenario/yaml.h"
#include "tests/fixtures/closed_loop.h"
#include "tests/fixtures/paths.h"

namespace pegaso::physics {
namespace {

const fixtures::ClosedLoop& expressPallet() {
  static const fixtures::ClosedLoop loop(
      loadScenario(fixtures::shippedScenarioPath("express_pallet.yaml")));
  return loop;
}

class PhysicsWorldSeed : public ::testing::TestWithParam<uint64_t> {};

TEST_P(PhysicsWorldSeed, StopsAndKeepsATrueBeliefWhereVisionIsRight) {
  const fixtures::ClosedLoop& loop = expressPallet();
  const Domain& d = loop.d;
  PhysicsWorld world(loop.s, GetParam());
  State true_before = world.trueInitial();
  int fixed = 0, checked = 0;
  const monitor::RunResult r = loop.run(world, [&](const monitor::TaskRecord& t) {
    SCOPED_TRACE("task " + std::to_string(t.index) + ": " + toString(d, t.chosen.trace));
    const State truth = world.truth().state;
    const bool was_true = t.believed_before == true_before;
    true_before = truth;
    if (t.observation.state == truth) {
      ++fixed;
      EXPECT_EQ(t.believed_after.toString(d), truth.toString(d));
    }
    if (!was_true || !mistaken(d, truth, t.observation.percepts).empty()) return;
    ++checked;
    EXPECT_EQ(t.believed_after.toString(d), truth.toString(d));
  });
  EXPECT_LE(static_cast<int>(r.tasks.size()), loop.settings.max_tasks);
  EXPECT_EQ(r.stop == monitor::StopReason::kSimFault, !r.fault.empty()) << r.fault;
  EXPECT_FALSE(r.tasks.empty());
  EXPECT_GT(checked, 0);
  std::printf(
      "seed %llu: stop %s after %zu tasks; %d observations fixed the true state, "
      "%d beliefs checked after a right look; %zu mismatches\n",
      static_cast<unsigned long long>(GetParam()), monitor::stopReasonName(r.stop), r.tasks.size(),
      fixed, checked, world.truth().mismatches.size());
}

INSTANTIATE_TEST_SUITE_P(ExpressPallet, PhysicsWorldSeed, ::testing::Range<uint64_t>(1, 31));

}  // namespace
}  // namespace pegaso::physics
