#include "vision/identify.h"

#include <gtest/gtest.h>

#include <limits>

#include "reasoning/percept.h"

namespace pegaso::vision {
namespace {

// Two red boxes alike and a blue cylinder, three landmarks.
SceneSpec lookAlikes() {
  SceneSpec s;
  auto payload = [](const char* name, Shape shape, Rgb c) {
    PayloadSpec p;
    p.name = name;
    p.shape = shape;
    p.size = {0.025, 0.025, shape == Shape::kBox ? 0.025 : 0};
    p.color = c;
    return p;
  };
  s.payloads = {payload("p1", Shape::kBox, {1, 0, 0}), payload("p2", Shape::kBox, {1, 0, 0}),
                payload("p3", Shape::kCylinder, {0, 0, 1})};
  s.landmarks = {{"l1", {0.4, -0.2}, {0.04, 0.04}},
                 {"l2", {0.4, 0}, {0.04, 0.04}},
                 {"l3", {0.4, 0.2}, {0.04, 0.04}}};
  std::vector<std::string> p{"p1", "p2", "p3"}, l{"l1", "l2", "l3"};
  s.domain = Domain(p, l, {{1, 0, 0}, {1, 0, 0}, {0, 0, 1}});
  return s;
}

// Detections of both red boxes (on l1 and l2) and the blue cylinder on the
// box on l2; the tool is out of sight and its home out of every view.
Detections scene(const SceneSpec& spec) {
  Detections d;
  d.geometries = {Geon::of(spec.payloads[0]), Geon::of(spec.payloads[2])};
  const double inf = std::numeric_limits<double>::infinity();
  auto det = [&](int color, int geometry, double x, double y, double bottom, Base base, int below) {
    Detection e;
    e.color = color;
    e.geometry = geometry;
    e.shape = d.geometries[geometry].shape;
    e.cost = geometry == 0 ? std::vector<double>{1e-5, inf} : std::vector<double>{inf, 1e-5};
    e.fit.centre = {x, y, bottom + 0.025};
    e.bottom = bottom;
    e.top = bottom + 0.05;
    e.base = base;
    e.below = below;
    e.top_seen = true;
    e.points = 500;
    return e;
  };
  d.objects = {det(0, 0, 0.4, -0.2, 0, Base::kPallet, -1), det(0, 0, 0.4, 0, 0, Base::kPallet, -1),
               det(1, 1, 0.4, 0, 0.05, Base::kDetection, 1)};
  d.objects[1].top_seen = false;
  return d;
}

PerceptValue valueOf(const SceneSpec& spec, const Percepts& ps, const std::string& atom) {
  const Percept want = parsePercept(spec.domain, atom, PerceptValue::kUnknown);
  for (const Percept& p : ps)
    if (p.kind == want.kind && p.x == want.x && p.y == want.y) return p.value;
  ADD_FAILURE() << "no percept " << atom;
  return PerceptValue::kUnknown;
}

class Identify : public ::testing::Test {
 protected:
  Percepts perceive(const State* belief, Identification* id = nullptr) {
    Identification i = identify(d, r, spec, classes, belief);
    std::vector<Percepts> each;
    for (const Naming& n : i.namings) each.push_back(perceptsOf(d, r, spec, n));
    if (id) *id = i;
    return agreed(each);
  }
  State believe(const char* json_towers_p1, const char* json_towers_p2) {
    Towers t;
    t.towers = {{json_towers_p1, {"p1"}}, {json_towers_p2, {"p2", "p3"}}};
    return State::fromTowers(spec.domain, t);
  }

  SceneSpec spec = lookAlikes();
  ColorClasses classes{spec};
  Detections d = scene(spec);
  Relations r = relate(d, spec, {});
};

TEST_F(Identify, TheBeliefNamesLookAlikesAndEveryPerceptIsKnown) {
  const State belief = believe("l1", "l2");
  Identification id;
  const Percepts ps = perceive(&belief, &id);
  EXPECT_TRUE(id.ambiguous.empty());
  EXPECT_TRUE(consistent(spec.domain, belief, ps));
  ASSERT_TRUE(stateFromPercepts(spec.domain, ps).has_value());
  EXPECT_EQ(*stateFromPercepts(spec.domain, ps), belief);
}

TEST_F(Identify, ABeliefWithTheBoxesSwappedSwapsTheirNames) {
  const State belief = believe("l2", "l1");  // p1 on l2, p2 on l1 (p3 on p2)
  const Percepts ps = perceive(&belief);
  EXPECT_EQ(valueOf(spec, ps, "isOn(p1,l2)"), PerceptValue::kTrue);
  EXPECT_EQ(valueOf(spec, ps, "isOn(p2,l1)"), PerceptValue::kTrue);
  // The cylinder stands on the box on l2: p1 by this naming.
  EXPECT_EQ(valueOf(spec, ps, "isOn(p3,p1)"), PerceptValue::kTrue);
}

TEST_F(Identify, WithoutABeliefTheLookAlikesAreReportedAndWhatTheyDecideIsUnknown) {
  Identification id;
  const Percepts ps = perceive(nullptr, &id);
  EXPECT_EQ(id.ambiguous, (std::vector<int>{0, 1}));
  EXPECT_EQ(id.namings.size(), 2u);
  EXPECT_EQ(valueOf(spec, ps, "isOn(p1,l1)"), PerceptValue::kUnknown);
  EXPECT_EQ(valueOf(spec, ps, "isOn(p3,p2)"), PerceptValue::kUnknown);
  // What both namings agree on stays known.
  EXPECT_EQ(valueOf(spec, ps, "isOn(p1,ground)"), PerceptValue::kFalse);
  EXPECT_EQ(valueOf(spec, ps, "isClear(l3)"), PerceptValue::kTrue);
  EXPECT_EQ(valueOf(spec, ps, "isClear(p3)"), PerceptValue::kTrue);
  EXPECT_EQ(valueOf(spec, ps, "isHolding(p1)"), PerceptValue::kFalse);
  EXPECT_EQ(valueOf(spec, ps, "isEEAt(l0)"), PerceptValue::kTrue);
  EXPECT_FALSE(stateFromPercepts(spec.domain, ps).has_value());
}

TEST_F(Identify, AGeometryThatFitsNoPayloadOfItsColourIsLeftUnnamed) {
  // A third red detection: two red payloads only.
  Detection extra = d.objects[0];
  extra.fit.centre = {0.4, 0.2, 0.025};
  extra.cost = {0.003, std::numeric_limits<double>::infinity()};
  d.objects.push_back(extra);
  r = relate(d, spec, {});
  const State belief = believe("l1", "l2");
  Identification id;
  perceive(&belief, &id);
  ASSERT_FALSE(id.namings.empty());
  EXPECT_EQ(id.namings[0][3], -1);
  EXPECT_EQ(id.namings[0][0], 0);
  EXPECT_EQ(id.namings[0][1], 1);
}

}  // namespace
}  // namespace pegaso::vision
