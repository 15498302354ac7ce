// Free ground (sim/realise_ground.h) on plain geometry: a spot behind a
// tower taller than the arm reaches past (sim::shadowHeight) is not free;
// the same spot behind a lower tower, or beside the line to it, is.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/arm_geometry.h"
#include "sim/realise_ground.h"

namespace pegaso::sim {
namespace {

// A pallet of 0.7 x 0.7 m centred 0.5 m out, one 4 cm slot l1 at (0.4, -0.2).
Places places() {
  Places p;
  p.pallet = {0.5, 0.0, 0.35, 0.35};
  p.landmarks.push_back({0.4, -0.2, 0.04, 0.04});
  return p;
}

// A tower of `n` 5 cm boxes on l1, as payloadFootprints gives it.
std::vector<Disc> tower(int n) {
  std::vector<Disc> out;
  for (int i = 1; i <= n; ++i) out.push_back({0.4, -0.2, std::hypot(0.025, 0.025), 0.05 * i});
  return out;
}

TEST(FreeGround, NotInTheShadowOfATallerTower) {
  // On the line from the base through l1, 0.19 m farther out: the arm
  // reaches past 0.20 m there.
  const double x = 0.4 * 1.425, y = -0.2 * 1.425, r = 0.025;
  const double along = std::hypot(x, y) - std::hypot(0.4, -0.2);
  ASSERT_NEAR(shadowHeight(std::hypot(x, y), along, 0.0), 0.20, 1e-12);
  EXPECT_TRUE(isFreeGround(places(), r, tower(4), x, y));
  EXPECT_FALSE(isFreeGround(places(), r, tower(5), x, y));
  // 0.20 m aside of the line through l1, the tall tower no longer blocks it.
  EXPECT_TRUE(isFreeGround(places(), r, tower(5), 0.62, 0.0));
}

}  // namespace
}  // namespace pegaso::sim
