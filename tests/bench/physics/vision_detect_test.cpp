// Detection on rendered clouds of shipped scenes, and on an empty cloud:
// the scene's distinct geometries, one detection per payload, what each
// stands on and where.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/bench/physics/vision_fixtures.h"
#include "tests/fixtures/world.h"
#include "vision/detect.h"

namespace pegaso::vision {
namespace {

using testing::Rig;

// The rendered scene's cloud, detected as the perceiver does.
struct Detected {
  explicit Detected(const std::string& file)
      : rig(loadScenario(fixtures::shippedScenarioPath(file)), 1),
        spec(physics::visionScene(rig.s, rig.world)),
        classes(spec),
        views(rig.views()),
        cloud(buildCloud(views, classes, spec)),
        d(detect(cloud, views, spec, classes)) {}
  Rig rig;
  SceneSpec spec;
  ColorClasses classes;
  std::vector<View> views;
  Cloud cloud;
  Detections d;
};

TEST(Detect, AnEmptyCloudHasTheScenesDistinctGeometriesAndNothingElse) {
  PayloadSpec box;
  box.name = "p1";
  box.size = {0.025, 0.025, 0.025};
  box.color = {1, 0, 0};
  PayloadSpec cylinder = box, other = box;
  cylinder.name = "p2", cylinder.shape = Shape::kCylinder, cylinder.color = {0, 0, 1};
  other.name = "p3", other.color = {0, 1, 0};
  SceneSpec spec;
  spec.payloads = {box, cylinder, other};
  spec.domain = Domain({"p1", "p2", "p3"}, {"l1"}, {{1, 0, 0}, {0, 0, 1}, {0, 1, 0}});
  spec.landmarks = {{"l1", {0.4, 0}, {0.04, 0.04}}};
  const ColorClasses classes(spec);
  const Detections d = detect(Cloud{}, {}, spec, classes);
  ASSERT_EQ(d.geometries.size(), 2u);  // in order of first use
  EXPECT_EQ(d.geometries[0], Geon::of(spec.payloads[0]));
  EXPECT_EQ(d.geometries[1], Geon::of(spec.payloads[1]));
  EXPECT_TRUE(d.objects.empty());
  EXPECT_FALSE(d.effector.seen);
}

// One box on l1: one detection on the pallet, a box, where physics has it.
TEST(Detect, ABoxOnThePalletIsOneDetectionWherePhysicsHasIt) {
  Detected s("single.yaml");
  ASSERT_EQ(s.d.objects.size(), 1u);
  const Detection& e = s.d.objects[0];
  EXPECT_EQ(e.base, Base::kPallet);
  EXPECT_EQ(e.below, -1);
  EXPECT_EQ(e.shape, Shape::kBox);
  EXPECT_EQ(e.geometry, 0);
  EXPECT_FALSE(e.bottom_hidden);
  EXPECT_TRUE(e.top_seen);
  EXPECT_NEAR(e.bottom, s.spec.pallet_top, 0.004);
  EXPECT_NEAR(e.top, s.spec.pallet_top + 0.05, 0.004);
  const auto truth = s.rig.world.payloadExtent(0).centre;
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(e.fit.centre[k], truth[k], 0.004) << k;
  EXPECT_EQ(e.points, static_cast<int>(e.point_ids.size()));
  EXPECT_GE(e.points, DetectOptions{}.min_points);
  EXPECT_TRUE(std::isfinite(e.cost[0]));
}

// The express pallet's towers: one detection per payload; each tower's
// bottom on the pallet, every other on the detection under it, bottom to top.
TEST(Detect, TowersAreDetectedLevelByLevelEachOnTheOneBelow) {
  Detected s("express_pallet.yaml");
  const auto& objs = s.d.objects;
  ASSERT_EQ(objs.size(), s.rig.s.payloads.size());
  size_t on_pallet = 0;
  for (size_t i = 0; i < objs.size(); ++i) {
    SCOPED_TRACE(i);
    if (objs[i].base == Base::kPallet) {
      ++on_pallet;
      EXPECT_NEAR(objs[i].bottom, s.spec.pallet_top, 0.004);
      continue;
    }
    ASSERT_EQ(objs[i].base, Base::kDetection);
    ASSERT_GE(objs[i].below, 0);
    ASSERT_LT(objs[i].below, static_cast<int>(i));
    EXPECT_NEAR(objs[i].bottom, objs[objs[i].below].top, DetectOptions{}.rest_tolerance);
    EXPECT_EQ(objs[i].color == objs[objs[i].below].color,
              objs[i].cluster == objs[objs[i].below].cluster);
  }
  EXPECT_EQ(on_pallet, s.rig.s.initial_towers.size() + s.rig.s.initial_ground.size());
}

}  // namespace
}  // namespace pegaso::vision
