// sim::arrange (through bench's arrangeScene): the world ends physically in
// the state it was given, read back from physics.
#include <gtest/gtest.h>

#include <ostream>

#include "bench/physics/arrange_scene.h"
#include "bench/scenario/yaml.h"
#include "reasoning/error.h"
#include "sim/arrange.h"

namespace pegaso::physics {
namespace {

ScenarioFile expressPallet() {
  return loadScenario(std::string(PEGASO_SOURCE_DIR) + "/scenarios/express_pallet.yaml");
}

struct Case {
  const char* name;
  Towers towers;
};
// GoogleTest prints a parameter it cannot print as its raw bytes.
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class ArrangeTest : public ::testing::TestWithParam<Case> {};

TEST_P(ArrangeTest, TrueStateIsTheArrangedState) {
  const ScenarioFile s = expressPallet();
  sim::World w(s, s.sim, s.vision, 3);
  const Towers& t = GetParam().towers;
  arrangeScene(w, s, t, 17);
  EXPECT_EQ(w.trueTowers(), t) << w.trueState().toString(w.domain());
  EXPECT_FALSE(w.unstable());
}

INSTANTIATE_TEST_SUITE_P(
    ExpressPallet, ArrangeTest,
    ::testing::Values(
        Case{"initial", {{{"l1", {"p1", "p2", "p3"}}, {"l2", {"p4", "p5", "p6"}}}, {}, "", "l0"}},
        Case{"at_top", {{{"l1", {"p1", "p2", "p3"}}, {"l2", {"p4", "p5", "p6"}}}, {}, "", "p3"}},
        Case{"at_landmark", {{{"l1", {"p1", "p2"}}, {"l2", {"p4", "p5", "p6"}}}, {"p3"}, "", "l3"}},
        Case{"at_ground", {{{"l1", {"p1", "p2"}}, {"l2", {"p4", "p5", "p6"}}}, {"p3"}, "", "p3"}},
        Case{"holding", {{{"l1", {"p1", "p2"}}, {"l2", {"p4", "p5", "p6"}}}, {}, "p3", "p3"}},
        Case{"holding_lost", {{{"l1", {"p1", "p2"}}, {"l4", {"p4", "p5"}}}, {"p3"}, "p6", "lost"}},
        Case{"lost", {{{"l3", {"p3", "p1", "p5"}}, {"l4", {"p4", "p6", "p2"}}}, {}, "", "lost"}},
        Case{"goal_at_top",
             {{{"l3", {"p3", "p1", "p5"}}, {"l4", {"p4", "p6", "p2"}}}, {}, "", "p2"}}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(Arrange, SameSeedSamePoses) {
  const ScenarioFile s = expressPallet();
  const Towers t{{{"l1", {"p1", "p2"}}}, {"p3", "p4", "p5", "p6"}, "", "l0"};
  sim::World a(s, s.sim, s.vision, 3), b(s, s.sim, s.vision, 3);
  sim::placePayloads(a, t, 5);
  sim::placePayloads(b, t, 5);
  for (int i = 0; i < a.model()->nq; ++i) EXPECT_EQ(a.data()->qpos[i], b.data()->qpos[i]);
  sim::World c(s, s.sim, s.vision, 3);
  sim::placePayloads(c, t, 6);
  EXPECT_NE(a.payloadExtent(2).centre, c.payloadExtent(2).centre);
}

TEST(Arrange, RejectsANonState) {
  const ScenarioFile s = expressPallet();
  sim::World w(s, s.sim, s.vision, 3);
  const Towers t{{{"l1", {"p1", "p2", "p1"}}}, {"p3", "p4", "p5", "p6"}, "", "l0"};
  EXPECT_THROW(arrangeScene(w, s, t, 1), InputError);
}

}  // namespace
}  // namespace pegaso::physics
