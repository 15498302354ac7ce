#include "sim/box_box.h"

#include <gtest/gtest.h>

#include <string>

#include "sim/mujoco_handles.h"

namespace pegaso::sim {
namespace {

// Two 50 g boxes of a tower, bottom and middle, as physics had them one step
// before the middle one was thrown 2.7 cm up (a stack of three at (0.75,
// -0.25), 274 steps into settling).
const char* const kStack = R"(<mujoco>
  <worldbody>
    <body pos="0.74999998555722713 -0.25000007162188453 0.021920301214781963"
          quat="0.99999999999926292 1.163944050458692e-06 3.4581803755262132e-07 -3.2519408099011557e-10">
      <freejoint/><geom type="box" size="0.025 0.025 0.022"/></body>
    <body pos="0.74999989391112665 -0.25000044937596888 0.065814342743557852"
          quat="0.99999999999201683 3.9698120225446543e-06 4.5475973167212764e-07 1.313670898295624e-08">
      <freejoint/><geom type="box" size="0.025 0.025 0.022"/></body>
  </worldbody>
</mujoco>)";

struct Stack {
  ModelPtr m = loadModel({{"stack.xml", kStack}}, "stack.xml");
  DataPtr d = makeData(m.get());
  Stack() { mj_forward(m.get(), d.get()); }
};

TEST(BoxBox, MuJocosColliderReturnsAPhantomPointForTheseBoxes) {
  // What the guard is for: if MuJoCo's collider stops doing this, the guard
  // may go.
  Stack s;
  mjContact con[mjMAXCONPAIR];
  const int n = unguardedBoxBox()(s.m.get(), s.d.get(), con, 0, 1, 0);
  int phantoms = 0;
  for (int i = 0; i < n; ++i) phantoms += -con[i].dist > 0.01;
  EXPECT_EQ(phantoms, 1) << n << " points";
  EXPECT_EQ(n, 5);
}

TEST(BoxBox, TheGuardKeepsTheTrueCornersAndDropsThePhantom) {
  Stack s;
  ASSERT_EQ(s.d->ncon, 4);
  for (int i = 0; i < s.d->ncon; ++i) {
    const mjContact& c = s.d->contact[i];
    EXPECT_GT(-c.dist, 0.00005) << i;
    EXPECT_LT(-c.dist, 0.0002) << i;
    EXPECT_LE(-c.dist, boxOverlapAlong(s.m.get(), s.d.get(), c.geom1, c.geom2, c.frame) + 1e-9);
    // At a corner of the boxes' shared face.
    EXPECT_NEAR(std::abs(c.pos[0] - 0.75), 0.025, 1e-4) << i;
    EXPECT_NEAR(std::abs(c.pos[1] + 0.25), 0.025, 1e-4) << i;
  }
}

TEST(BoxBox, OverlapAlongAnAxisIsTheProjectionsOverlap) {
  Stack s;
  const mjtNum up[3] = {0, 0, 1}, side[3] = {1, 0, 0};
  // 0.0219 + 0.022 (bottom's top) against 0.0658 - 0.022 (middle's bottom).
  EXPECT_NEAR(boxOverlapAlong(s.m.get(), s.d.get(), 0, 1, up), 0.0219203 + 0.044 - 0.0658143, 1e-6);
  // Side by side along x: the two 5 cm faces overlap almost entirely.
  EXPECT_NEAR(boxOverlapAlong(s.m.get(), s.d.get(), 0, 1, side), 0.05, 1e-5);
}

}  // namespace
}  // namespace pegaso::sim
