// What the loader accepts, physics can do: each limit of sim/arm_geometry.h
// acted out at the limit, every success probability 1 (as `pegaso exec`
// acts, the planner, the executor and the truth check). A plan passes when
// every motion planned and no realisation mismatch was recorded. The
// failure points in the comments were measured the same way, past the
// limits (scenarios the loader refuses, built here in code).
#include <gtest/gtest.h>

#include <string>

#include "bench/physics/acting.h"
#include "sim/arm_geometry.h"
#include "sim/realise_ground.h"
#include "tests/fixtures/world.h"

namespace pegaso::physics {
namespace {

struct Spot {
  const char* name;
  double x, y, half = 0.04;
};

PayloadSpec payload(const std::string& name, Shape shape, std::array<double, 3> size,
                    double mass = 0.2) {
  PayloadSpec p;
  p.name = name;
  p.shape = shape;
  p.size = size;
  p.mass = mass;
  p.color = {0.2 + 0.1 * (name.size() % 5), 0.3, 0.8};
  return p;
}

ScenarioFile scene(const std::vector<Spot>& spots, std::vector<PayloadSpec> payloads,
                   std::vector<Tower> towers, PalletSpec pallet = {{0.49, 0.0}, {0.8, 0.9}}) {
  ScenarioFile s;
  s.name = "limits";
  s.pallet = pallet;
  for (const Spot& l : spots) s.landmarks.push_back({l.name, {l.x, l.y}, {l.half, l.half}});
  s.payloads = std::move(payloads);
  s.initial_towers = std::move(towers);
  return s;
}

// Acts the plan out; "" when every motion planned and nothing mismatched,
// else the first action that did not.
std::string act(const ScenarioFile& s, const std::string& plan) {
  fixtures::SettledWorld world(s, 1);
  const Domain d = Domain::fromScenario(world.s);
  ModelSpec certain;
  for (SuccessSpec* p : {&certain.goTo, &certain.grasp, &certain.moveTo}) *p = {1.0, {}};
  Actor actor(world.s, world.world, 1, FailureModel::fromSpec(d, certain));
  for (const Action& a : parsePlan(d, plan.substr(0, plan.rfind(';')))) {
    const ActionReport r = actor.execute(a);
    if (!r.planned || r.mismatch()) return toString(d, a);
  }
  return "";
}

// goTo(x); grasp(x); moveTo(x, y); goTo(l0).
std::string carry(const std::string& x, const std::string& y) {
  return "goTo(" + x + "); grasp(" + x + "); moveTo(" + x + "," + y + "); goTo(l0); ";
}

const std::array<double, 3> kBox{0.025, 0.025, 0.025};

// Landmarks spanning the reach: both ends (0.15 and 0.80 m), straight out
// and at 30 degrees, and between.
TEST(ArmLimits, APayloadAtTheMassLimitIsCarriedToEveryLandmark) {
  // Measured: 3.4 kg is carried everywhere; 3.6 kg lands off l4 (0.80 m at
  // 30 degrees); 5 kg finds no path from the first moveTo on.
  const ScenarioFile s =
      scene({{"l1", 0.13, -0.075},
             {"l2", 0.80, 0.0},
             {"l3", 0.45, 0.0},
             {"l4", 0.692, 0.4},
             {"l5", 0.13, 0.075},
             {"l6", 0.30, -0.35}},
            {payload("p1", Shape::kBox, kBox, sim::kMaxPayloadMass)}, {{"l3", {"p1"}}});
  std::string plan;
  for (const char* l : {"l1", "l2", "l4", "l5", "l6", "l3"}) plan += carry("p1", l);
  EXPECT_EQ(act(s, plan), "");
}

// A payload of `shape` at the mass limit, on l2, put on a tower of three 50 g
// payloads of `support` on l1 at `at`, then on the bare l3.
std::string heavyOnLightTower(Shape shape, Shape support, std::array<double, 2> at) {
  auto sized = [](Shape k) {
    return k == Shape::kSphere      ? std::array{0.024, 0.0, 0.0}
           : k == Shape::kCylinder  ? std::array{0.025, 0.022, 0.0}
           : k == Shape::kEllipsoid ? std::array{0.028, 0.024, 0.022}
                                    : std::array{0.025, 0.025, 0.022};
  };
  std::vector<PayloadSpec> payloads;
  for (const char* p : {"p1", "p2", "p3"})
    payloads.push_back(payload(p, support, sized(support), 0.05));
  payloads.push_back(payload("p4", shape, sized(shape), sim::kMaxPayloadMass));
  const ScenarioFile s =
      scene({{"l1", at[0], at[1]}, {"l2", 0.60, -0.15}, {"l3", 0.65, 0.10}}, payloads,
            {{"l1", {"p1", "p2", "p3"}}, {"l2", {"p4"}}}, {{0.5, 0.0}, {0.7, 0.6}});
  return act(s, carry("p4", "p3") + carry("p4", "l3"));
}

TEST(ArmLimits, APayloadAtTheMassLimitIsSetOnTowersOfLightPayloads) {
  // Measured: at 2 kg, a box or a cylinder put on three 50 g cylinders at
  // 0.80 m straight out crushes them (the impact of the 2-3 mm drop at
  // release); at 1.5 kg every shape stands on them everywhere here.
  const std::array<double, 2> spots[] = {{0.80, 0.0},   {0.30, 0.0},  {0.60, 0.28},
                                         {0.45, -0.28}, {0.20, 0.25}, {0.75, -0.25}};
  for (Shape shape : {Shape::kBox, Shape::kCylinder, Shape::kSphere, Shape::kEllipsoid})
    for (Shape support : {Shape::kBox, Shape::kCylinder})
      for (const auto& at : spots)
        EXPECT_EQ(heavyOnLightTower(shape, support, at), "")
            << shapeName(shape) << " on " << shapeName(support) << "s at (" << at[0] << ", "
            << at[1] << ")";
}

// Two of one shape and size: one carried to l3, the other onto it (flat tops
// only), then to l1.
std::string sizePlan(Shape shape, double h) {
  const double half = std::max(0.04, h + 0.01);
  const std::array<double, 3> size = shape == Shape::kSphere      ? std::array{h, 0.0, 0.0}
                                     : shape == Shape::kCylinder  ? std::array{h, h, 0.0}
                                     : shape == Shape::kEllipsoid ? std::array{h, h, 0.8 * h}
                                                                  : std::array{h, h, h};
  const ScenarioFile s =
      scene({{"l1", 0.35, -0.3, half}, {"l2", 0.35, 0.3, half}, {"l3", 0.66, 0.0, half}},
            {payload("p1", shape, size), payload("p2", shape, size)},
            {{"l1", {"p1"}}, {"l2", {"p2"}}}, {{0.55, 0.0}, {0.8, 0.9}});
  std::string plan = carry("p1", "l3");
  if (hasFlatTop(shape)) plan += carry("p2", "p1");
  return act(s, plan + carry("p2", "l1"));
}

TEST(ArmLimits, PayloadsAtTheSizeLimitsAreGraspedStackedAndPlaced) {
  for (Shape shape : {Shape::kBox, Shape::kCylinder, Shape::kSphere, Shape::kEllipsoid}) {
    const int k = static_cast<int>(shape);
    EXPECT_EQ(sizePlan(shape, sim::kMinHalfSize[k]), "") << shapeName(shape) << " smallest";
    EXPECT_EQ(sizePlan(shape, sim::kMaxHalfSize[k]), "") << shapeName(shape) << " largest";
  }
}

TEST(ArmLimits, NeighboursAtTheSpacingLimitBothPlan) {
  // Radially, at 0.45 m: a tower of four 5 cm boxes on the inner landmark,
  // a fifth box put on the bare outer one and taken back; at 13 cm no path.
  const double d = sim::kLandmarkSpacing;
  std::vector<PayloadSpec> boxes;
  for (const char* p : {"p1", "p2", "p3", "p4", "p5"})
    boxes.push_back(payload(p, Shape::kBox, kBox));
  const ScenarioFile s =
      scene({{"l1", 0.45 - d / 2, 0.05}, {"l2", 0.45 + d / 2, 0.05}, {"l3", 0.45, -0.33}}, boxes,
            {{"l1", {"p1", "p2", "p3", "p4"}}, {"l3", {"p5"}}}, {{0.5, 0.0}, {0.7, 0.8}});
  EXPECT_EQ(act(s, carry("p5", "l2") + carry("p5", "l3")), "");
  // Towers of two on both, tangentially: onto each top.
  const ScenarioFile both =
      scene({{"l1", 0.45, -d / 2}, {"l2", 0.45, d / 2}, {"l3", 0.45, -0.33}}, boxes,
            {{"l1", {"p1", "p2"}}, {"l2", {"p3", "p4"}}, {"l3", {"p5"}}}, {{0.5, 0.0}, {0.7, 0.8}});
  EXPECT_EQ(act(both, carry("p5", "p2") + carry("p5", "p4") + carry("p5", "l3")), "");
}

// A tower of 5 cm boxes on l1 at (x, y) with one more put on its top and taken off.
std::string stackPlan(double x, double y, double stack) {
  const int n = static_cast<int>(std::lround(stack / 0.05)) - 1;
  std::vector<PayloadSpec> boxes;
  Tower tower{"l1", {}};
  for (int i = 1; i <= n + 1; ++i) {
    boxes.push_back(payload("p" + std::to_string(i), Shape::kBox, kBox));
    if (i <= n) tower.second.push_back("p" + std::to_string(i));
  }
  const std::string top = "p" + std::to_string(n), last = "p" + std::to_string(n + 1);
  const ScenarioFile s = scene({{"l1", x, y}, {"l2", 0.45, -0.25}}, boxes, {tower, {"l2", {last}}});
  return act(s, carry(last, top) + carry(last, "l2"));
}

TEST(ArmLimits, TheHighestStackIsPlacedAtBothEndsOfTheReach) {
  // Measured: 0.25 m fails at the near end (0.15 m), 0.40 m at the far end.
  EXPECT_EQ(stackPlan(0.13, 0.075, sim::maxStackAt(0.15)), "");
  EXPECT_EQ(stackPlan(0.80, 0.0, sim::maxStackAt(0.80)), "");
}

// A tower of n 5 cm boxes `along` metres nearer the base than a bare
// landmark `r` from it (straight out), `aside` metres off the line; a box
// put on the bare landmark and taken back.
std::string pastATower(double r, double along, double aside, int n) {
  std::vector<PayloadSpec> boxes;
  Tower tower{"l1", {}};
  for (int i = 1; i <= n + 1; ++i) {
    boxes.push_back(payload("p" + std::to_string(i), Shape::kBox, kBox));
    if (i <= n) tower.second.push_back("p" + std::to_string(i));
  }
  const std::string last = "p" + std::to_string(n + 1);
  std::vector<Tower> towers{{"l3", {last}}};
  if (n > 0) towers.push_back(tower);
  const ScenarioFile s =
      scene({{"l1", r - along, aside}, {"l2", r, 0.0}, {"l3", 0.3, -0.42}}, boxes, towers);
  return act(s, carry(last, "l2") + carry(last, "l3"));
}

TEST(ArmLimits, ATowerInFrontAtItsShadowHeightLeavesTheArmItsWay) {
  struct Cell {
    double r, along, aside;
  };
  // Points of sim::kShadowHeight across its bands, radii and distances: the
  // tower at the table's height leaves the arm its way, one box more blocks it.
  for (const Cell& c :
       {Cell{0.80, 0.14, 0.0}, Cell{0.80, 0.25, 0.0}, Cell{0.70, 0.50, 0.0}, Cell{0.60, 0.45, 0.0},
        Cell{0.80, 0.60, 0.04}, Cell{0.70, 0.14, 0.12}, Cell{0.80, 0.20, 0.16}}) {
    const double h = sim::shadowHeight(c.r, c.along, c.aside);
    const int n = static_cast<int>(std::lround(h / 0.05));
    const std::string where = std::to_string(c.r) + " m, " + std::to_string(c.along) + " along, " +
                              std::to_string(c.aside) + " aside";
    EXPECT_EQ(pastATower(c.r, c.along, c.aside, n), "") << where << ", " << n << " boxes";
    EXPECT_NE(pastATower(c.r, c.along, c.aside, n + 1), "") << where << ", " << n + 1;
  }
  // A landmark 0.15 m out, straight in front of one at 0.80 m, holds nothing.
  EXPECT_EQ(sim::shadowHeight(0.80, 0.65, 0.0), 0.0);
  EXPECT_NE(pastATower(0.80, 0.65, 0.0, 1), "");
  // 20 cm aside, nothing blocks.
  EXPECT_EQ(sim::shadowHeight(0.80, 0.60, 0.20), sim::kNoShadow);
  EXPECT_EQ(pastATower(0.80, 0.60, 0.20, 4), "");
}

// The pallet's near edge straight in front of the base, at `edge` metres:
// a payload carried to a landmark at 0.15 m and to one at 0.45 m.
std::string nearEdge(double edge) {
  const ScenarioFile s =
      scene({{"l1", 0.45, -0.1}, {"l2", 0.45, 0.1}, {"l3", 0.15, 0.0}},
            {payload("p1", Shape::kBox, kBox)}, {{"l1", {"p1"}}}, {{edge + 0.45, 0.0}, {0.9, 0.9}});
  return act(s, carry("p1", "l3") + carry("p1", "l2"));
}

TEST(ArmLimits, APalletAtTheBaseClearanceLeavesTheArmFree) {
  EXPECT_EQ(nearEdge(sim::kPalletBaseClearance), "");
  EXPECT_NE(nearEdge(0.06), "");  // the pallet under the pedestal
}

// A bare spot (a landmark of 3 cm half-size standing in for free ground)
// `d` from the centre of a tower of five 5 cm boxes at 0.45 m: beside it
// (tangentially) or nearer the base. A box put there and taken back.
std::string besideATower(bool nearer, double d) {
  std::vector<PayloadSpec> boxes;
  for (const char* p : {"p1", "p2", "p3", "p4", "p5", "p6"})
    boxes.push_back(payload(p, Shape::kBox, kBox));
  const ScenarioFile s = scene({{"l1", 0.45, 0.0, 0.03},
                                {"l2", nearer ? 0.45 - d : 0.45, nearer ? 0.0 : d, 0.03},
                                {"l3", 0.3, -0.42}},
                               boxes, {{"l1", {"p1", "p2", "p3", "p4", "p5"}}, {"l3", {"p6"}}});
  return act(s, carry("p6", "l2") + carry("p6", "l3"));
}

TEST(ArmLimits, FreeGroundLeavesTheGripperRoomBesideATower) {
  // freeGroundSpot's nearest ground centre to a 4 cm slot's: the slot, the
  // tool's radius and the grasp room (sim/realise_ground.h).
  const double nearest = 0.04 + sim::kToolRadius + sim::kGraspRoom;
  EXPECT_EQ(besideATower(false, nearest), "");
  EXPECT_EQ(besideATower(true, nearest), "");
  EXPECT_NE(besideATower(false, 0.08), "");
  EXPECT_NE(besideATower(true, 0.08), "");
}

}  // namespace
}  // namespace pegaso::physics
