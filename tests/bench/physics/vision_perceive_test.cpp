// Vision on rendered scenes: the shipped scenarios' initial scenes, every
// geon, look-alikes named by the belief, and sensor noise.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "bench/physics/arrange_scene.h"
#include "reasoning/percept.h"
#include "tests/bench/physics/vision_fixtures.h"
#include "vision/cloud.h"
#include "vision/noise.h"

namespace pegaso::vision {
namespace {

using testing::Rig;

// The atoms whose perceived value differs from the true one, as text.
std::string wrong(const Domain& d, const State& truth, const Percepts& ps) {
  std::string out;
  const Percepts ref = pegaso::perceptsOf(d, truth);
  for (size_t i = 0; i < ref.size(); ++i)
    if (ref[i].value != ps[i].value)
      out += toString(d, ref[i]) + (ps[i].known() ? " wrong; " : " unknown; ");
  return out;
}

TEST(Perceive, EveryShippedInitialSceneIsPerceivedExactly) {
  for (const auto& path : testing::shippedScenarios()) {
    SCOPED_TRACE(path.filename().string());
    Rig rig(loadScenario(path), 1);
    const Domain& d = rig.world.domain();
    const State truth = rig.world.trueState();
    const State belief = State::initial(d, rig.s);
    ASSERT_EQ(truth, belief) << "the world did not settle into its initial state";
    const Perception p = rig.perceive(&belief);
    EXPECT_EQ(wrong(d, truth, p.percepts), "");
    ASSERT_TRUE(p.state.has_value());
    EXPECT_EQ(*p.state, truth);
    EXPECT_EQ(p.detections.objects.size(), rig.s.payloads.size());
  }
}

TEST(Perceive, EveryGeonIsRecognisedWhateverItsColour) {
  Rig rig(testing::geonScenario(), 1);
  const Domain& d = rig.world.domain();
  const State truth = rig.world.trueState();
  const Perception p = rig.perceive(&truth);
  EXPECT_EQ(wrong(d, truth, p.percepts), "");
  std::map<std::string, Shape> seen;
  for (size_t k = 0; k < p.detections.objects.size(); ++k)
    if (p.naming[k] >= 0) seen[d.name(p.naming[k])] = p.detections.objects[k].shape;
  for (const auto& spec : rig.s.payloads) {
    ASSERT_TRUE(seen.count(spec.name)) << spec.name << " not detected";
    EXPECT_EQ(shapeName(seen[spec.name]), std::string(shapeName(spec.shape))) << spec.name;
  }
}

TEST(Perceive, LookAlikesAreNamedAsTheBeliefHasThem) {
  Rig rig(loadScenario(PEGASO_SOURCE_DIR "/scenarios/express_pallet.yaml"), 1);
  const Domain& d = rig.world.domain();
  // p1 and p5 are red boxes, p2 and p6 blue cylinders: a belief that swaps
  // the boxes is as good a reading of the images as the truth.
  Towers swapped;
  swapped.towers = {{"l1", {"p5", "p2", "p3"}}, {"l2", {"p4", "p1", "p6"}}};
  const State belief = State::fromTowers(d, swapped);
  const Perception p = rig.perceive(&belief);
  ASSERT_TRUE(p.state.has_value());
  EXPECT_EQ(*p.state, belief);
  EXPECT_TRUE(p.identification.ambiguous.empty());

  // With no belief, the look-alikes are reported, and what their names decide is unknown.
  const Perception q = rig.perceive(nullptr);
  EXPECT_EQ(q.identification.ambiguous, (std::vector<int>{0, 1, 4, 5}));
  EXPECT_FALSE(q.state.has_value());
  const State truth = rig.world.trueState();
  for (const Percept& x : q.percepts) {
    if (!x.known()) continue;
    EXPECT_EQ(x.value == PerceptValue::kTrue, atomHolds(d, truth, x)) << toString(d, x);
  }
  for (const char* atom : {"isOn(p3,p2)", "isOn(p1,l1)", "isOn(p5,p4)"}) {
    const Percept want = parsePercept(d, atom, PerceptValue::kUnknown);
    for (const Percept& x : q.percepts) {
      if (x.kind == want.kind && x.x == want.x && x.y == want.y) {
        EXPECT_FALSE(x.known()) << atom;
      }
    }
  }
}

TEST(Perceive, AHeldPayloadAndALostToolArePerceived) {
  ScenarioFile s = loadScenario(PEGASO_SOURCE_DIR "/scenarios/express_pallet.yaml");
  Rig rig(s, 1);
  const Domain& d = rig.world.domain();
  for (const char* ee : {"p3", "lost"}) {
    Towers t;
    t.towers = {{"l1", {"p1", "p2"}}, {"l2", {"p4", "p5", "p6"}}};
    t.holding = "p3";
    t.ee = ee;
    physics::arrangeScene(rig.world, s, t, 7);
    const State truth = rig.world.trueState();
    ASSERT_EQ(truth, State::fromTowers(d, t));
    const Perception p = rig.perceive(&truth);
    EXPECT_EQ(wrong(d, truth, p.percepts), "") << "ee " << ee;
  }
}

TEST(Noise, TheSameSeedGivesTheSameImagesAndAnotherSeedOthers) {
  ScenarioFile s = loadScenario(PEGASO_SOURCE_DIR "/scenarios/single.yaml");
  s.vision.noise = {0.01, 0.001};
  Rig rig(s, 1);
  std::mt19937_64 a(42), b(42), c(43);
  const auto va = rig.views(&a), vb = rig.views(&b), vc = rig.views(&c), clean = rig.views();
  ASSERT_EQ(va.size(), 2u);
  for (size_t i = 0; i < va.size(); ++i) {
    EXPECT_EQ(cv::norm(va[i].bgr, vb[i].bgr, cv::NORM_INF), 0);
    EXPECT_EQ(cv::norm(va[i].depth, vb[i].depth, cv::NORM_INF), 0);
    EXPECT_GT(cv::norm(va[i].bgr, vc[i].bgr, cv::NORM_INF), 0);
    // Noise of sigma 0.01 of full scale: the mean absolute change is about 2 levels.
    cv::Mat diff;
    cv::absdiff(va[i].bgr, clean[i].bgr, diff);
    const double mean = cv::mean(diff.reshape(1))[0];
    EXPECT_GT(mean, 1.0);
    EXPECT_LT(mean, 3.5);
  }
  // A copy of a view shares its pixels: the noise goes into new images.
  std::vector<View> shared = clean;
  for (auto& v : shared) addNoise(v, s.vision.noise, a);
  const auto again = rig.views();
  for (size_t i = 0; i < clean.size(); ++i) {
    EXPECT_GT(cv::norm(shared[i].bgr, clean[i].bgr, cv::NORM_INF), 0);
    EXPECT_GT(cv::norm(shared[i].depth, clean[i].depth, cv::NORM_INF), 0);
    EXPECT_EQ(cv::norm(clean[i].bgr, again[i].bgr, cv::NORM_INF), 0);
    EXPECT_EQ(cv::norm(clean[i].depth, again[i].depth, cv::NORM_INF), 0);
  }
  // Mild noise leaves the initial scene's percepts as they are.
  const State truth = rig.world.trueState();
  const Perception p = rig.perceiver.perceive(va, &truth);
  EXPECT_EQ(wrong(rig.world.domain(), truth, p.percepts), "");
}

// Root mean square of a - b over every pixel and channel (levels of 255).
double rms(const cv::Mat& a, const cv::Mat& b) {
  return cv::norm(a, b, cv::NORM_L2) / std::sqrt(static_cast<double>(a.total() * a.channels()));
}

TEST(Noise, ColourIsFilteredOnlyUnderHeavyNoise) {
  for (const auto& path : testing::shippedScenarios(testing::kMostPayloadsScored)) {
    Rig rig(loadScenario(path), 1);
    std::mt19937_64 rng(7);
    const auto clean = rig.views();
    std::vector<View> mild = clean, heavy = clean;
    for (auto& v : mild) addNoise(v, {0.05, 0}, rng);
    for (auto& v : heavy) addNoise(v, {0.1, 0}, rng);
    for (size_t i = 0; i < clean.size(); ++i) {
      // A render, whose shading varies smoothly, and mild noise are left bit
      // for bit.
      EXPECT_EQ(cv::norm(denoiseColor(clean[i].bgr), clean[i].bgr, cv::NORM_INF), 0)
          << path.filename() << " view " << i;
      EXPECT_EQ(cv::norm(denoiseColor(mild[i].bgr), mild[i].bgr, cv::NORM_INF), 0)
          << path.filename() << " view " << i;
      // Noise of sigma 0.1 (25.5 levels): the filtered image is at least 2
      // times nearer the render than the noisy one.
      const double before = rms(heavy[i].bgr, clean[i].bgr);
      const double after = rms(denoiseColor(heavy[i].bgr), clean[i].bgr);
      EXPECT_GT(before, 20) << path.filename();
      EXPECT_LT(after * 2, before) << path.filename() << " view " << i;
    }
  }
}

}  // namespace
}  // namespace pegaso::vision
