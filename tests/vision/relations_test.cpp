// Relations between detections built by hand: supports by the rules of the
// true state, the held detection, and where the end effector is, each with
// its confidence; with no views, nothing is seen free and home is unseen.
#include "vision/relations.h"

#include <gtest/gtest.h>

#include <limits>
#include <vector>

namespace pegaso::vision {
namespace {

using Kind = Place::Kind;

// Two landmarks 4 cm in half-extent, the pallet's surface at 0, the tool's
// home at (0, 0, 0.5).
SceneSpec twoSlots() {
  SceneSpec s;
  s.landmarks = {{"l1", {0.4, -0.1}, {0.04, 0.04}}, {"l2", {0.4, 0.1}, {0.04, 0.04}}};
  return s;
}

// A 5 cm tall detection centred over (x, y), its bottom at `bottom`.
Detection at(double x, double y, double bottom, Base base, int below = -1) {
  Detection e;
  e.fit.centre = {x, y, bottom + 0.025};
  e.bottom = bottom;
  e.top = bottom + 0.05;
  e.base = base;
  e.below = below;
  return e;
}

Detections tool(std::vector<Detection> objects, bool seen = false, cv::Vec3d tip = {0, 0, 0}) {
  Detections d;
  d.objects = std::move(objects);
  d.effector.seen = seen;
  d.effector.tip = tip;
  return d;
}

class RelationsTest : public ::testing::Test {
 protected:
  Relations relateHere(const Detections& d) { return relate(d, spec, {}); }
  SceneSpec spec = twoSlots();
};

TEST_F(RelationsTest, APalletDetectionIsOnTheSlotHoldingItsCentreElseOnGround) {
  const Relations r =
      relateHere(tool({at(0.4, -0.1, 0, Base::kPallet), at(0.6, 0.25, 0, Base::kPallet)}));
  ASSERT_EQ(r.support.size(), 2u);
  EXPECT_EQ(r.support[0], (Place{Kind::kLandmark, 0, 0}));
  EXPECT_DOUBLE_EQ(r.support[0].confidence, 1.0);  // 4 cm inside: certain
  EXPECT_EQ(r.support[1], (Place{Kind::kGround, -1, 0}));
  EXPECT_DOUBLE_EQ(r.support[1].confidence, 1.0);
  EXPECT_EQ(r.held, -1);
}

// Confidence grows from 0 within `undecided` of the slot's edge to 1 at
// `certain` from it.
TEST_F(RelationsTest, ACentreNearASlotsEdgeIsUnsure) {
  const RelationOptions o;
  const double edge = 0.4 + 0.04;
  Relations r = relateHere(tool({at(edge - 0.001, -0.1, 0, Base::kPallet)}));
  EXPECT_EQ(r.support[0].kind, Kind::kLandmark);
  EXPECT_EQ(r.support[0].confidence, 0.0);
  r = relateHere(tool({at(edge + 0.001, -0.1, 0, Base::kPallet)}));
  EXPECT_EQ(r.support[0].kind, Kind::kGround);
  EXPECT_EQ(r.support[0].confidence, 0.0);
  const double m = 0.5 * (o.undecided + o.certain);
  r = relateHere(tool({at(edge - m, -0.1, 0, Base::kPallet)}));
  EXPECT_NEAR(r.support[0].confidence, 0.75, 1e-9);
}

TEST_F(RelationsTest, AStackedDetectionIsOnTheOneBelowAndAHiddenBottomLowersConfidence) {
  Detections d = tool({at(0.4, -0.1, 0, Base::kPallet), at(0.4, -0.1, 0.05, Base::kDetection, 0)});
  Relations r = relateHere(d);
  EXPECT_EQ(r.support[1], (Place{Kind::kDetection, 0, 0}));
  EXPECT_DOUBLE_EQ(r.support[1].confidence, 1.0);
  d.objects[1].bottom_hidden = true;
  r = relateHere(d);
  EXPECT_DOUBLE_EQ(r.support[1].confidence, 0.7);
}

TEST_F(RelationsTest, OfTwoOnOneSlotTheNearerItsCentreKeepsIt) {
  const Relations r =
      relateHere(tool({at(0.42, -0.1, 0, Base::kPallet), at(0.39, -0.1, 0, Base::kPallet)}));
  EXPECT_EQ(r.support[0], (Place{Kind::kGround, -1, 0}));
  EXPECT_DOUBLE_EQ(r.support[0].confidence, 0.5);
  EXPECT_EQ(r.support[1], (Place{Kind::kLandmark, 0, 0}));
}

TEST_F(RelationsTest, AStackOnAGroundPayloadIsOnGroundAndOnAnUnknownSupportUnknown) {
  Detections d =
      tool({at(0.7, 0.25, 0, Base::kPallet), at(0.7, 0.25, 0.05, Base::kDetection, 0),
            at(0.7, -0.25, 0.2, Base::kNothing), at(0.7, -0.25, 0.25, Base::kDetection, 2)},
           true, {0.1, 0.1, 0.8});
  const Relations r = relateHere(d);
  EXPECT_EQ(r.support[0].kind, Kind::kGround);
  EXPECT_EQ(r.support[1], (Place{Kind::kGround, -1, 0}));
  EXPECT_DOUBLE_EQ(r.support[1].confidence, 0.5);
  EXPECT_EQ(r.support[2].kind, Kind::kUnknown);  // in the air, away from the tool
  EXPECT_EQ(r.support[3].kind, Kind::kUnknown);
}

// In the air just under the tip: held; the tool is at it while its bottom
// is in the band over the surface under it, else lost.
TEST_F(RelationsTest, TheDetectionUnderTheTipIsHeldAndTheToolIsAtItOrLost) {
  const double bottom = 0.05;
  Relations r = relateHere(
      tool({at(0.4, 0.1, bottom, Base::kNothing)}, true, {0.4, 0.1, bottom + 0.05 + 0.005}));
  EXPECT_EQ(r.held, 0);
  EXPECT_EQ(r.support[0], (Place{Kind::kHeld, -1, 0}));
  EXPECT_DOUBLE_EQ(r.support[0].confidence, 1.0);
  EXPECT_EQ(r.effector, (Place{Kind::kDetection, 0, 0}));
  // Far above the pallet: the effector is lost, though the payload is held.
  r = relateHere(tool({at(0.4, 0.1, 0.3, Base::kNothing)}, true, {0.4, 0.1, 0.355}));
  EXPECT_EQ(r.held, 0);
  EXPECT_EQ(r.effector.kind, Kind::kLost);
  // A tip 3 cm above the top holds nothing.
  r = relateHere(tool({at(0.4, 0.1, bottom, Base::kNothing)}, true, {0.4, 0.1, bottom + 0.08}));
  EXPECT_EQ(r.held, -1);
  EXPECT_EQ(r.support[0].kind, Kind::kUnknown);
}

TEST_F(RelationsTest, WithTheToolOutOfSightAPayloadInTheAirIsHeldLessSurely) {
  const Relations r =
      relateHere(tool({at(0.4, 0.1, 0.05, Base::kNothing), at(0.5, 0.1, 0.05, Base::kNothing)}));
  EXPECT_EQ(r.held, 0);  // the first
  EXPECT_DOUBLE_EQ(r.support[0].confidence, 0.6);
  EXPECT_EQ(r.support[1].kind, Kind::kUnknown);
}

TEST_F(RelationsTest, AnEmptyToolIsHomeOverADetectionOverALandmarkOrLost) {
  const std::vector<Detection> one{at(0.4, -0.1, 0, Base::kPallet)};
  Relations r = relateHere(tool(one, true, spec.effector.home_tip));
  EXPECT_EQ(r.effector, (Place{Kind::kHome, -1, 0}));
  r = relateHere(tool(one, true, {0.4, -0.1, 0.05 + 0.03}));
  EXPECT_EQ(r.effector, (Place{Kind::kDetection, 0, 0}));
  r = relateHere(tool(one, true, {0.4, 0.1, 0.03}));
  EXPECT_EQ(r.effector, (Place{Kind::kLandmark, 1, 0}));
  r = relateHere(tool(one, true, {0.9, 0.4, 0.3}));
  EXPECT_EQ(r.effector, (Place{Kind::kLost, -1, 0}));
  EXPECT_GT(r.effector.confidence, 0.0);
}

// Of two detections in the tip's band, the one whose top is nearest under it.
TEST_F(RelationsTest, TheToolIsAtTheHighestDetectionInItsBand) {
  const Relations r =
      relateHere(tool({at(0.4, -0.1, 0, Base::kPallet), at(0.4, -0.1, 0.05, Base::kDetection, 0)},
                      true, {0.4, -0.1, 0.12}));
  EXPECT_EQ(r.effector, (Place{Kind::kDetection, 1, 0}));
}

TEST_F(RelationsTest, WithNoViewsNothingIsSeenAndAnUnseenToolIsHome) {
  const Relations r = relateHere(tool({}));
  EXPECT_EQ(r.landmark_seen_free, (std::vector<bool>{false, false}));
  EXPECT_FALSE(r.home_visible);
  EXPECT_EQ(r.effector, (Place{Kind::kHome, -1, 0}));
  EXPECT_DOUBLE_EQ(r.effector.confidence, 0.9);
}

}  // namespace
}  // namespace pegaso::vision
