// Sleeping payloads (sim/sleep.h): resting towers fall asleep and hold their
// poses exactly; an asleep geom never overlaps an awake one; waking comes
// before contact when a payload is put on a sleeping tower, when the arm
// works beside sleeping towers, and when the arm knocks one; the closed
// loop's tasks act out the same with sleep on as with it off.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "bench/physics/acting.h"
#include "bench/scenario/yaml.h"
#include "reasoning/action.h"
#include "tests/fixtures/world.h"
#include "tests/sim/sim_fixtures.h"

namespace pegaso::physics {
namespace {

ScenarioFile expressPallet(bool sleep) {
  ScenarioFile s = loadScenario(fixtures::shippedScenarioPath("express_pallet.yaml"));
  ModelSpec m = s.injected();
  for (SuccessSpec* p : {&m.goTo, &m.grasp, &m.moveTo}) {
    p->p = 1.0;
    p->per_object.clear();
  }
  s.injection = m;
  s.sim.sleep = sleep;
  return s;
}

std::array<mjtNum, 7> pose(const sim::World& w, int x) {
  const mjModel* m = w.model();
  const int adr = m->jnt_qposadr[m->body_jntadr[w.index().payload_body[x]]];
  std::array<mjtNum, 7> q;
  std::copy_n(w.data()->qpos + adr, 7, q.begin());
  return q;
}

// Checks, after every step, that an asleep payload stays exactly where it
// fell asleep and that no awake colliding geom's bounding sphere meets an
// asleep payload's (so no asleep geom can penetrate an awake one).
struct SleepWatch {
  explicit SleepWatch(sim::World& w) {
    const mjModel* m = w.model();
    for (int g = 0; g < m->ngeom; ++g)
      if (m->body_weldid[m->geom_bodyid[g]] != 0 &&
          (m->geom_contype[g] != 0 || m->geom_conaffinity[g] != 0))
        movable.push_back(g);
    w.watchSteps([this](sim::World& world) { check(world); });
  }
  void check(const sim::World& w) {
    ++steps;
    const mjModel* m = w.model();
    const mjData* d = w.data();
    // How far a colliding geom moves in one step: the wake test, before
    // each step, must not be jumped over.
    if (last.size() == static_cast<size_t>(3 * m->ngeom))
      for (int g : movable)
        largest_step =
            std::max(largest_step, std::hypot(d->geom_xpos[3 * g] - last[3 * g],
                                              d->geom_xpos[3 * g + 1] - last[3 * g + 1],
                                              d->geom_xpos[3 * g + 2] - last[3 * g + 2]));
    last.assign(d->geom_xpos, d->geom_xpos + 3 * m->ngeom);
    const sim::Sleeper& sl = *w.sleeper();
    for (int x = 0; x < w.domain().numPayloads(); ++x) {
      if (!sl.asleep(x)) {
        held_pose.erase(x);
        continue;
      }
      ++asleep_steps;
      const auto q = pose(w, x);
      const auto [it, fresh] = held_pose.emplace(x, q);
      if (!fresh && it->second != q) ++moved_while_asleep;
      const int gx = w.index().payload_geom[x];
      for (int g : movable) {
        const int y = w.index().geom_payload[g];
        if (y == x || (y >= 0 && sl.asleep(y))) continue;
        const mjtNum* a = d->geom_xpos + 3 * gx;
        const mjtNum* b = d->geom_xpos + 3 * g;
        const mjtNum dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
        if (std::sqrt(dx * dx + dy * dy + dz * dz) <= m->geom_rbound[gx] + m->geom_rbound[g])
          ++overlaps;
      }
    }
  }
  std::vector<int> movable;
  std::map<int, std::array<mjtNum, 7>> held_pose;
  std::vector<mjtNum> last;
  double largest_step = 0;
  long steps = 0, asleep_steps = 0, moved_while_asleep = 0, overlaps = 0;
};

TEST(Sleep, RestingTowersFallAsleepAndHoldTheirPosesExactly) {
  fixtures::SettledWorld settled(expressPallet(true), 7);
  sim::World& w = settled.world;
  ASSERT_NE(w.sleeper(), nullptr);
  EXPECT_EQ(w.sleeper()->asleepCount(), w.domain().numPayloads());
  const State before = w.trueState();
  EXPECT_EQ(before, State::initial(w.domain(), settled.s));
  std::vector<std::array<mjtNum, 7>> poses;
  for (int x = 0; x < w.domain().numPayloads(); ++x) poses.push_back(pose(w, x));
  SleepWatch watch(w);
  w.step(2000);
  for (int x = 0; x < w.domain().numPayloads(); ++x) EXPECT_EQ(pose(w, x), poses[x]) << x;
  EXPECT_EQ(watch.moved_while_asleep, 0);
  EXPECT_EQ(w.trueState(), before);
  // With sleep off nothing sleeps.
  fixtures::SettledWorld awake(expressPallet(false), 7);
  EXPECT_EQ(awake.world.sleeper(), nullptr);
}

// Acts out `plan` (every action succeeds), watching each step when sleep is on.
struct Acted {
  State state;
  std::vector<std::array<mjtNum, 7>> poses;
  long sleeps = 0, wakes = 0;
};

Acted act(const std::string& plan, bool sleep) {
  fixtures::SettledWorld settled(expressPallet(sleep), 7);
  sim::World& w = settled.world;
  Actor actor(settled.s, w, 7);
  std::optional<SleepWatch> watch;
  if (sleep) watch.emplace(w);
  for (const Action& a : parsePlan(w.domain(), plan)) {
    const ActionReport r = actor.execute(a);
    EXPECT_TRUE(r.planned) << toString(w.domain(), a);
    EXPECT_FALSE(r.mismatch()) << toString(w.domain(), a);
  }
  Acted out{w.trueState(), {}, 0, 0};
  for (int x = 0; x < w.domain().numPayloads(); ++x) out.poses.push_back(pose(w, x));
  if (watch) {
    EXPECT_GT(watch->asleep_steps, 0);
    EXPECT_EQ(watch->moved_while_asleep, 0);
    EXPECT_EQ(watch->overlaps, 0);
    EXPECT_LT(watch->largest_step, sim::kWakeMargin / 2);
    std::printf("largest step of a colliding geom: %.2f mm\n", watch->largest_step * 1000);
    out.sleeps = w.sleeper()->sleeps();
    out.wakes = w.sleeper()->wakes();
  }
  return out;
}

std::vector<std::string> towerOn(const Towers& t, const std::string& landmark) {
  for (const auto& [l, payloads] : t.towers)
    if (l == landmark) return payloads;
  return {};
}

// Positions within 1 mm and orientations within 0.5 degrees.
void expectClose(const std::array<mjtNum, 7>& a, const std::array<mjtNum, 7>& b,
                 const std::string& what) {
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(a[k], b[k], 1e-3) << what;
  const mjtNum dot = std::abs(a[3] * b[3] + a[4] * b[4] + a[5] * b[5] + a[6] * b[6]);
  EXPECT_LE(2 * std::acos(std::min<mjtNum>(1, dot)), 0.5 * M_PI / 180) << what;
}

TEST(Sleep, APayloadPutOnASleepingTowerWakesItFirst) {
  const std::string plan = "goTo(p6); grasp(p6); moveTo(p6,p3); goTo(l0)";
  const Acted on = act(plan, true), off = act(plan, false);
  const Domain d = Domain::fromScenario(expressPallet(true));
  EXPECT_EQ(on.state.toString(d), off.state.toString(d));
  EXPECT_EQ(towerOn(on.state.toTowers(d), "l1"),
            (std::vector<std::string>{"p1", "p2", "p3", "p6"}));
  // l2's tower woke for the grasp, l1's before p6 came down on it.
  EXPECT_GE(on.wakes, 2);
  for (int x = 0; x < d.numPayloads(); ++x) expectClose(on.poses[x], off.poses[x], d.name(x));
}

TEST(Sleep, TheArmWorkingBesideSleepingTowersLeavesThemStanding) {
  // p3 is carried from l1 to l3 over l2's sleeping tower.
  const std::string plan = "goTo(p3); grasp(p3); moveTo(p3,l3); goTo(l0)";
  const Acted on = act(plan, true), off = act(plan, false);
  const Domain d = Domain::fromScenario(expressPallet(true));
  EXPECT_EQ(on.state.toString(d), off.state.toString(d));
  EXPECT_EQ(towerOn(on.state.toTowers(d), "l2"), (std::vector<std::string>{"p4", "p5", "p6"}));
  for (int x = 0; x < d.numPayloads(); ++x) expectClose(on.poses[x], off.poses[x], d.name(x));
}

TEST(Sleep, AKnockedTowerWakesBeforeTheArmReachesIt) {
  fixtures::SettledWorld settled(expressPallet(true), 7);
  sim::World& w = settled.world;
  const int top = *w.domain().find("p3");
  const sim::PayloadExtent e = w.payloadExtent(top);
  const std::array<mjtNum, 7> before = pose(w, top);
  SleepWatch watch(w);
  // The tool tip above the l1 tower, then driven down to the middle of p2.
  auto reach = [&](double z) {
    const auto q = sim::testing::toolDownIk(w.model(), {e.centre[0], e.centre[1], z}, w.armQpos());
    ASSERT_TRUE(q.has_value()) << z;
    w.setArmTarget(*q);
    w.step(750);
  };
  reach(e.top + 0.10);
  ASSERT_GT(w.sleeper()->asleepCount(), 0);
  const long woken = w.sleeper()->wakes();
  reach(e.top - 0.075);
  EXPECT_GT(w.sleeper()->wakes(), woken);
  EXPECT_EQ(watch.overlaps, 0);
  EXPECT_EQ(watch.moved_while_asleep, 0);
  const std::array<mjtNum, 7> after = pose(w, top);
  const double moved = std::hypot(after[0] - before[0], after[1] - before[1], after[2] - before[2]);
  EXPECT_GT(moved, 0.005) << "the arm knocked nothing";
}

}  // namespace
}  // namespace pegaso::physics
