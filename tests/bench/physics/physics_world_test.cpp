// The physics world behind the monitor (bench/physics/physics_world.h): with nothing
// failing, the closed loop reaches the goal of every shipped scenario along
// ideal histories, vision explaining every task and the belief staying true;
// the last observation's images; the faults that stop the monitor.
#include "bench/physics/physics_world.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "bench/physics/internal/physics_world_impl.h"
#include "bench/scenario/state_json.h"
#include "bench/scenario/yaml.h"
#include "tests/fixtures/closed_loop.h"
#include "tests/fixtures/paths.h"

namespace pegaso::physics {
namespace {

// Every step of the plan succeeding.
Event idealHistory(const Plan& plan) {
  Event e;
  for (const Action& a : plan) e.push_back(Step::ok(a));
  return e;
}

class NothingFails : public ::testing::TestWithParam<const char*> {};

TEST_P(NothingFails, TheLoopReachesTheGoalAlongIdealHistories) {
  const fixtures::ClosedLoop loop(
      fixtures::withoutFailures(loadScenario(fixtures::shippedScenarioPath(GetParam()))));
  const Domain& d = loop.d;
  PhysicsWorld world(loop.s, loop.s.seed);
  ASSERT_EQ(world.trueInitial().toString(d), loop.initial.toString(d));
  Event ideal_so_far;
  const monitor::RunResult r = loop.run(world, [&](const monitor::TaskRecord& t) {
    SCOPED_TRACE("task " + std::to_string(t.index) + ": " + toString(d, t.chosen.trace));
    const monitor::Truth truth = world.truth();
    const Event ideal = idealHistory(t.chosen.trace);
    ideal_so_far.insert(ideal_so_far.end(), ideal.begin(), ideal.end());
    EXPECT_TRUE(t.diagnosis.consistent);
    EXPECT_EQ(t.belief_source, monitor::BeliefSource::kExplained);
    EXPECT_EQ(toString(d, t.diagnosis.best.event), toString(d, ideal));
    EXPECT_EQ(toString(d, truth.history), toString(d, ideal_so_far));
    EXPECT_EQ(t.believed_after.toString(d), truth.state.toString(d));
    EXPECT_EQ(t.believed_after.toString(d), t.chosen.ideal.toString(d));
    EXPECT_TRUE(truth.mismatches.empty()) << truth.mismatches.front().message(d);
    EXPECT_TRUE(mistaken(d, truth.state, t.observation.percepts).empty());
  });
  EXPECT_EQ(monitor::stopReasonName(r.stop), std::string("goal")) << r.fault;
  EXPECT_FALSE(r.tasks.empty());
  const monitor::Truth truth = world.truth();
  EXPECT_TRUE(loop.goal.holds(truth.state)) << truth.state.toString(d);
  const int looks =
      loop.settings.observe_each_action ? world.counts().actions : static_cast<int>(r.tasks.size());
  EXPECT_EQ(world.counts().observations, looks);
  EXPECT_EQ(world.counts().frames, looks * static_cast<int>(loop.s.vision.cameras.size()));
  EXPECT_GT(truth.seconds.physics, 0);
  EXPECT_GT(truth.seconds.planning, 0);
  EXPECT_GT(truth.seconds.render, 0);
  EXPECT_GT(truth.seconds.vision, 0);
  EXPECT_EQ(truth.seconds.reasoning, 0);  // the monitor's, not the world's
}

INSTANTIATE_TEST_SUITE_P(Shipped, NothingFails, ::testing::ValuesIn(fixtures::kShippedScenarios),
                         [](const auto& info) {
                           return std::filesystem::path(info.param).stem().string();
                         });

// Percepts in words, with their values and confidences.
std::string text(const Domain& d, const Percepts& ps) {
  std::string out;
  for (const Percept& p : ps)
    out += toString(d, p) + "=" + std::to_string(static_cast<int>(p.value)) + "@" +
           std::to_string(p.confidence) + " ";
  return out;
}

// A PNG's width and height from its header (signature, then the IHDR chunk).
std::pair<uint32_t, uint32_t> pngSize(const std::string& png) {
  EXPECT_GE(png.size(), 24u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  EXPECT_EQ(png.substr(12, 4), "IHDR");
  auto word = [&](size_t at) {
    uint32_t v = 0;
    for (size_t i = at; i < at + 4; ++i) v = v << 8 | static_cast<uint8_t>(png[i]);
    return v;
  };
  return {word(16), word(20)};
}

const ScenarioFile& expressPallet() {
  static const ScenarioFile s = loadScenario(fixtures::shippedScenarioPath("express_pallet.yaml"));
  return s;
}

TEST(PhysicsWorld, KeepsTheLastObservationsFramesRawAndAnnotated) {
  const ScenarioFile& s = expressPallet();
  PhysicsWorld world(s, s.seed);
  EXPECT_EQ(world.lastPercepts(), nullptr);
  EXPECT_TRUE(world.lastImages().empty());
  EXPECT_TRUE(world.lastAnnotatedPng().empty());
  const monitor::Observation o = world.observe();
  ASSERT_NE(world.lastPercepts(), nullptr);
  EXPECT_EQ(text(world.domain(), *world.lastPercepts()), text(world.domain(), o.percepts));
  const std::vector<CameraImages> images = world.lastImages();
  ASSERT_EQ(images.size(), s.vision.cameras.size());
  for (size_t i = 0; i < images.size(); ++i) {
    EXPECT_EQ(images[i].camera, s.vision.cameras[i]);
    const auto size = std::make_pair(static_cast<uint32_t>(s.vision.width),
                                     static_cast<uint32_t>(s.vision.height));
    EXPECT_EQ(pngSize(images[i].raw_png), size);
    EXPECT_EQ(pngSize(images[i].annotated_png), size);
    EXPECT_NE(images[i].raw_png, images[i].annotated_png);  // outlines and labels drawn
  }
  const auto [width, height] = pngSize(world.lastAnnotatedPng());
  EXPECT_EQ(width, s.vision.width * s.vision.cameras.size());
  EXPECT_GT(height, static_cast<uint32_t>(s.vision.height));  // the panel of relations
}

TEST(PhysicsWorld, OneSeedGivesOneRunAndObservation) {
  const ScenarioFile& s = expressPallet();
  const Plan plan = parsePlan(Domain::fromScenario(s), "goTo(p3); grasp(p3); moveTo(p3,l3)");
  std::vector<std::string> histories, looks;
  for (int run = 0; run < 2; ++run) {
    PhysicsWorld world(s, 3);
    for (const Action& a : plan) world.execute(a);
    const monitor::Observation o = world.observe();
    histories.push_back(toString(world.domain(), world.truth().history));
    looks.push_back(text(world.domain(), o.percepts));
  }
  EXPECT_EQ(histories[0], histories[1]);
  EXPECT_EQ(looks[0], looks[1]);
}

TEST(PhysicsWorld, DivergedPhysicsIsAWorldFaultNamingTheAction) {
  const ScenarioFile& s = expressPallet();
  PhysicsWorld world(s, s.seed);
  PhysicsWorldInternals::simWorld(world).data()->qvel[0] = std::nan("");
  try {
    world.execute(Action::goTo(*world.domain().find("p3")));
    FAIL() << "no fault";
  } catch (const monitor::WorldFault& e) {
    EXPECT_NE(std::string(e.what()).find("goTo(p3) (action 1)"), std::string::npos) << e.what();
  }
}

TEST(PhysicsWorld, AMotionWithNoPathIsAWorldFaultNamingTheAction) {
  ScenarioFile s = fixtures::withoutFailures(expressPallet());
  s.landmarks.back().at = {1.6, 0.0};  // l5, far out of the arm's reach
  PhysicsWorld world(s, s.seed);
  try {
    world.execute(Action::goTo(*world.domain().find("l5")));
    FAIL() << "no fault";
  } catch (const monitor::WorldFault& e) {
    EXPECT_EQ(std::string(e.what()), "no path for a motion of goTo(l5) (action 1)");
  }
  EXPECT_FALSE(world.reports().back().planned);
}

}  // namespace
}  // namespace pegaso::physics
