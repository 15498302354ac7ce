// The clips of a physics world (bench/physics/clips.h): filming changes
// nothing of the run; each clip decodes (bench/io/clip.h) to as many frames
// as the simulated time holds, each close to the frame rendered at its
// step; the true history's steps are marked at the steps they began.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "bench/io/clip.h"
#include "bench/physics/internal/physics_world_impl.h"
#include "bench/physics/physics_world.h"
#include "bench/scenario/yaml.h"
#include "tests/fixtures/paths.h"

namespace pegaso::physics {
namespace {

// express_pallet where p3's grasp always fails and p3 falls: a control
// failure and nature's action in two actions.
ScenarioFile fallingScenario() {
  ScenarioFile s = loadScenario(fixtures::shippedScenarioPath("express_pallet.yaml"));
  s.injection = s.model;
  s.injection->goTo = SuccessSpec{1.0, {}};
  s.injection->grasp = SuccessSpec{0.0, {}};
  s.injection->fall_after_grasp = 1;
  s.injection->shift_after_grasp = 0;
  return s;
}

const char* const kPlan = "goTo(p3); grasp(p3); goTo(l0)";

double meanAbsError(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
  double sum = 0;
  for (size_t i = 0; i < a.size(); ++i) sum += std::abs(int(a[i]) - int(b[i]));
  return sum / a.size();
}

// The fraction of pixels where some channel differs by more than 48 levels.
double farOff(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
  int far = 0;
  for (size_t i = 0; i < a.size(); i += 3)
    far += std::abs(int(a[i]) - int(b[i])) > 48 || std::abs(int(a[i + 1]) - int(b[i + 1])) > 48 ||
           std::abs(int(a[i + 2]) - int(b[i + 2])) > 48;
  return 3.0 * far / a.size();
}

TEST(Clips, FilmingChangesNothingOfTheRun) {
  const ScenarioFile s = fallingScenario();
  PhysicsWorld plain(s, 11), filmed(s, 11);
  filmed.recordClips();
  const Plan plan = parsePlan(plain.domain(), kPlan);
  for (const Action& a : plan) {
    plain.execute(a);
    filmed.execute(a);
  }
  const monitor::Observation seen_plain = plain.observe(), seen_filmed = filmed.observe();
  const Domain& d = plain.domain();
  EXPECT_EQ(toString(d, plain.truth().history), toString(d, filmed.truth().history));
  EXPECT_EQ(plain.truth().state.toString(d), filmed.truth().state.toString(d));
  // Bit for bit: every joint of the arm and every payload's pose.
  EXPECT_EQ(PhysicsWorldInternals::simWorld(plain).qpos(),
            PhysicsWorldInternals::simWorld(filmed).qpos());
  EXPECT_EQ(seen_plain.percepts, seen_filmed.percepts);
  EXPECT_EQ(plain.lastImages()[0].raw_png, filmed.lastImages()[0].raw_png);
  EXPECT_FALSE(plain.takeClips());
  EXPECT_TRUE(filmed.takeClips());
}

TEST(Clips, EachClipDecodesToTheFramesRenderedAtItsSteps) {
  // The tap runs on the recorder's drawing thread, which goes on with the
  // next clips' frame 0 after a take: what it keeps is guarded, and
  // outlives the world.
  std::mutex tapped;
  std::map<std::string, std::vector<std::vector<uint8_t>>> drawn;
  std::map<std::string, std::vector<double>> drawn_at;
  ClipOptions o;
  o.tap = [&](const std::string& camera, const sim::Frame& f, double time) {
    const std::lock_guard lock(tapped);
    drawn[camera].push_back(f.rgb);
    drawn_at[camera].push_back(time);
  };
  const ScenarioFile s = fallingScenario();
  PhysicsWorld w(s, 11);
  w.recordClips(o);
  const Domain& d = w.domain();
  for (const Action& a : parsePlan(d, kPlan)) w.execute(a);
  const TaskClips c = *w.takeClips();
  std::map<std::string, std::vector<std::vector<uint8_t>>> rendered;
  std::map<std::string, std::vector<double>> times;
  {
    const std::lock_guard lock(tapped);
    rendered = drawn;
    times = drawn_at;
  }

  long steps = 0;
  for (const ActionReport& r : w.reports()) steps += r.physics_steps;
  const double dt = PhysicsWorldInternals::simWorld(w).timestep();
  EXPECT_NEAR(c.sim_seconds, steps * dt, 1e-9);
  EXPECT_NEAR(c.frame_seconds, 0.08, dt / 2);
  const long period = std::lround(c.frame_seconds / dt);
  ASSERT_EQ(c.cameras.size(), s.vision.cameras.size());
  for (const CameraClip& clip : c.cameras) {
    SCOPED_TRACE(clip.camera);
    // Frame 0 as the clip began, then one every period: the clip lasts the
    // simulated time to within a frame.
    EXPECT_EQ(clip.frames, 1 + steps / period);
    EXPECT_EQ(clip.width, s.vision.width / 2);
    EXPECT_EQ(clip.height, s.vision.height / 2);
    EXPECT_GE(clip.duration, c.sim_seconds);
    EXPECT_LT(clip.duration, c.sim_seconds + 1.5 * c.frame_seconds);
    const io::DecodedClip decoded = io::decodeClip(clip.webm);
    EXPECT_EQ(decoded.width, clip.width);
    EXPECT_EQ(decoded.height, clip.height);
    EXPECT_NEAR(decoded.duration, clip.duration, 1e-3);
    const auto& frames = rendered[clip.camera];
    ASSERT_EQ(decoded.rgb.size(), static_cast<size_t>(clip.frames));
    // Taking the clips began the next ones: their frame 0 may be drawn too.
    ASSERT_GE(frames.size(), decoded.rgb.size());
    ASSERT_LE(frames.size(), decoded.rgb.size() + 1);
    int moving = 0;
    for (size_t k = 0; k < decoded.rgb.size(); ++k) {
      SCOPED_TRACE("frame " + std::to_string(k));
      EXPECT_NEAR(decoded.times[k], times[clip.camera][k], 1e-3);
      EXPECT_NEAR(times[clip.camera][k], k * c.frame_seconds, 1e-9);
      // The codec's loss: at most 3 levels of 255 on average over a frame,
      // and at most 1% of the pixels off by more than 48 levels.
      EXPECT_LT(meanAbsError(decoded.rgb[k], frames[k]), 3.0);
      const double off = farOff(decoded.rgb[k], frames[k]);
      EXPECT_LT(off, 0.01);
      // Where the arm moved in half a second, frame k is nearer its own
      // step's render than the render half a second before.
      if (k >= 6 && farOff(frames[k], frames[k - 6]) > 3 * off + 0.002) {
        ++moving;
        EXPECT_LT(off, farOff(decoded.rgb[k], frames[k - 6]));
      }
    }
    EXPECT_GT(moving, 0) << "the arm was never seen moving";
  }

  // The true history's steps, in order, each where its action's steps began.
  const std::vector<std::string> history = toStrings(d, w.truth().history);
  ASSERT_EQ(c.marks.size(), history.size());
  std::vector<double> expected;
  long at = 0;
  for (const ActionReport& r : w.reports()) {
    expected.push_back(at * dt);
    if (r.outcome.exogenous.type != ExogenousType::kNone)
      expected.push_back((at + r.control_steps) * dt);
    at += r.physics_steps;
  }
  ASSERT_EQ(expected.size(), history.size());
  for (size_t i = 0; i < history.size(); ++i) {
    EXPECT_EQ(toString(d, c.marks[i].step), history[i]);
    EXPECT_NEAR(c.marks[i].time, expected[i], 1e-9);
  }
  EXPECT_EQ(history[2].rfind("fall(p3", 0), 0u) << history[2];
  EXPECT_GT(c.marks[2].time, c.marks[1].time);

  // The next clip begins where this one ended, with frame 0 of the scene now.
  w.execute(parsePlan(d, "goTo(p2)")[0]);
  const TaskClips next = *w.takeClips();
  ASSERT_EQ(next.marks.size(), 1u);
  EXPECT_EQ(next.marks[0].time, 0.0);
  EXPECT_NEAR(next.sim_seconds, w.reports().back().physics_steps * dt, 1e-9);
}

// What a run that faulted filmed is still there to take: the faulted
// action's frames and its steps (run writes them as its unfinished clips).
TEST(Clips, AFaultedActionIsFilmedToo) {
  const ScenarioFile s = fallingScenario();
  PhysicsWorld w(s, 11);
  w.recordClips();
  PhysicsWorldInternals::simWorld(w).data()->qvel[0] = std::nan("");
  EXPECT_THROW(w.execute(parsePlan(w.domain(), "goTo(p3)")[0]), monitor::WorldFault);
  const TaskClips c = *w.takeClips();
  ASSERT_EQ(c.marks.size(), 1u);
  EXPECT_EQ(toString(w.domain(), c.marks[0].step), "<1,goTo(p3)>");
  for (const CameraClip& clip : c.cameras) {
    EXPECT_GT(clip.frames, 1);
    EXPECT_EQ(io::decodeClip(clip.webm).rgb.size(), static_cast<size_t>(clip.frames));
  }
}

}  // namespace
}  // namespace pegaso::physics
