#include "bench/physics/physics_world.h"

#include <algorithm>
#include <chrono>
#include <deque>
#include <mutex>
#include <opencv2/imgproc.hpp>
#include <string>
#include <utility>

#include "bench/io/output.h"
#include "bench/physics/internal/physics_world_impl.h"
#include "bench/physics/perceive_scene.h"
#include "reasoning/clock.h"
#include "sim/mjcf.h"
#include "sim/mujoco_handles.h"
#include "vision/annotate.h"

namespace pegaso::physics {
namespace {

// The sensor noise's stream is derived from the run's seed, apart from the
// injector's (seeded with the seed itself) and the realisation's
// (docs/design.md, "Determinism").
constexpr uint64_t kNoiseStream = 0x6a09e667f3bcc909ull;

// Settled worlds kept for the process (docs/design.md, "Monte Carlo"):
// settling is a pure function of the model and of what else a World reads
// from its scenario (the sleep switch, the landmarks' stack limits), so a
// run whose model is a settled one's gets a copy of it. The oldest goes
// when kSettledKept are kept (ground payloads placed by the seed make a
// model per run).
constexpr size_t kSettledKept = 8;

std::string settledKey(const ScenarioFile& s, uint64_t seed) {
  std::string key = sim::buildMjcf(s, s.sim, s.vision, seed);
  key += s.sim.sleep ? "\nsleep" : "\nawake";
  for (const LandmarkSpec& l : s.landmarks)
    key += "\n" + l.name + ' ' + std::to_string(l.max_stack);
  return key;
}

// The world of `s`, built and settled, or copied from the one settled
// before; `setup` gets the times (a copy's is its build, with no settle).
sim::World settledWorld(const ScenarioFile& s, uint64_t seed, SetupSeconds& setup) {
  static std::mutex mutex;
  static std::deque<std::pair<std::string, sim::World>> kept;
  auto t0 = Clock::now();
  std::string key = settledKey(s, seed);
  {
    std::lock_guard lock(mutex);
    for (const auto& [k, w] : kept)
      if (k == key) {
        sim::World copy(w);
        setup.build = secondsSince(t0);
        return copy;
      }
  }
  sim::World w(s, s.sim, s.vision, seed);
  setup.build = secondsSince(t0);
  t0 = Clock::now();
  w.settle();
  setup.settle = secondsSince(t0);
  std::lock_guard lock(mutex);
  if (kept.size() == kSettledKept) kept.pop_front();
  kept.emplace_back(std::move(key), w);
  return w;
}

// An 8-bit BGR image as PNG bytes.
std::string pngOfBgr(const cv::Mat& bgr) {
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  return io::encodePng(rgb.cols, rgb.rows, rgb.ptr<uint8_t>());
}

// The action executed `index`-th (from 0) in words, for a fault's message.
std::string actionWords(const Domain& d, const Action& a, int index) {
  return toString(d, a) + " (action " + std::to_string(index + 1) + ")";
}

}  // namespace

PhysicsWorld::Impl::Impl(const ScenarioFile& scenario, uint64_t run_seed)
    : s(scenario),
      seed(run_seed),
      world(settledWorld(s, seed, setup)),
      actor(s, world, seed),
      renderer(world.model(), viewRendering(s)),
      perceiver(visionScene(s, world)),
      noise_rng(seed ^ kNoiseStream) {}

PhysicsWorld::PhysicsWorld(const ScenarioFile& s, uint64_t seed)
    : impl_(std::make_unique<Impl>(s, seed)) {
  if (impl_->world.unstable())
    throw monitor::WorldFault("physics diverged while the world settled");
}

PhysicsWorld::~PhysicsWorld() = default;

const ScenarioFile& PhysicsWorld::scenario() const { return impl_->s; }
uint64_t PhysicsWorld::seed() const { return impl_->seed; }
const Domain& PhysicsWorld::domain() const { return impl_->world.domain(); }
const State& PhysicsWorld::trueInitial() const { return impl_->actor.initial(); }
const std::vector<ActionReport>& PhysicsWorld::reports() const { return impl_->reports; }
const std::vector<monitor::Mismatch>& PhysicsWorld::mismatches() const {
  return impl_->actor.mismatches();
}
const PhysicsWorldCounts& PhysicsWorld::counts() const { return impl_->counts; }
const SetupSeconds& PhysicsWorld::setupSeconds() const { return impl_->setup; }
const Percepts* PhysicsWorld::lastPercepts() const {
  return impl_->last ? &impl_->last->perception.percepts : nullptr;
}

void PhysicsWorld::execute(const Action& a) {
  Impl& m = *impl_;
  const std::string what = actionWords(domain(), a, m.counts.actions);
  const auto t0 = Clock::now();
  ActionReport r;
  const long at = m.world.steps();
  const double filmed = m.clips ? m.clips->seconds() : 0;
  try {
    r = m.actor.execute(a);
  } catch (const sim::MujocoError& e) {
    throw monitor::WorldFault("MuJoCo failed during " + what + ": " + e.what());
  }
  const double wall = secondsSince(t0);
  // Physics: stepping, realising nature's action and reading the true state;
  // the planner's own time is planning, filming's is rendering.
  const double filming = m.clips ? m.clips->seconds() - filmed : 0;
  m.seconds.planning += r.planner_seconds;
  m.seconds.render += filming;
  m.seconds.physics += wall - r.planner_seconds - filming;
  m.counts.physics_steps += r.physics_steps;
  ++m.counts.actions;
  m.reports.push_back(r);
  if (m.clips) m.clips->mark(r, at);
  if (m.world.unstable()) throw monitor::WorldFault("physics diverged during " + what);
  if (!r.planned) throw monitor::WorldFault("no path for a motion of " + what);
}

monitor::Observation PhysicsWorld::observe() {
  Impl& m = *impl_;
  LastObservation o;
  auto t0 = Clock::now();
  o.views = renderViews(m.renderer, m.world, m.s, &m.noise_rng);
  m.seconds.render += secondsSince(t0);
  t0 = Clock::now();
  // No belief: see the file comment of bench/physics/physics_world.h.
  o.perception = m.perceiver.perceive(o.views);
  m.seconds.vision += secondsSince(t0);
  ++m.counts.observations;
  m.counts.frames += static_cast<int>(o.views.size());
  monitor::Observation out{o.perception.percepts, o.perception.state};
  m.last = std::move(o);
  return out;
}

monitor::Truth PhysicsWorld::truth() const {
  const Impl& m = *impl_;
  monitor::Truth t;
  t.history = m.actor.history();
  t.state = m.world.trueState();
  t.mismatches = m.actor.mismatches();
  for (int x = 0; x < m.world.domain().numPayloads(); ++x)
    t.poses.push_back(m.world.payloadPose(x));
  t.seconds = m.seconds;
  return t;
}

void PhysicsWorld::recordClips(ClipOptions options) {
  Impl& m = *impl_;
  m.world.watchSteps({});
  m.clips = std::make_unique<ClipRecorder>(m.world, m.s.vision.cameras, m.s.vision.width,
                                           m.s.vision.height, std::move(options));
  m.clips->start();
  m.world.watchSteps([&m](sim::World&) { m.clips->onStep(); });
}

std::optional<TaskClips> PhysicsWorld::takeClips() {
  Impl& m = *impl_;
  if (!m.clips) return std::nullopt;
  const double filmed = m.clips->seconds();
  TaskClips out = m.clips->finish();
  m.clips->start();
  m.seconds.render += m.clips->seconds() - filmed;
  return out;
}

double PhysicsWorld::filmingSeconds() const { return impl_->clips ? impl_->clips->seconds() : 0; }

std::vector<CameraImages> PhysicsWorld::lastImages() const {
  const Impl& m = *impl_;
  std::vector<CameraImages> out;
  if (!m.last) return out;
  const cv::Mat all = vision::annotate(m.last->views, m.last->perception, m.perceiver.spec());
  // annotate puts the views side by side, in order, above its panel.
  int x = 0;
  for (const vision::View& v : m.last->views) {
    const cv::Mat mine = all(cv::Rect(x, 0, v.bgr.cols, v.bgr.rows));
    out.push_back({v.name, pngOfBgr(v.bgr), pngOfBgr(mine.clone())});
    x += v.bgr.cols;
  }
  return out;
}

std::string PhysicsWorld::lastAnnotatedPng() const {
  const Impl& m = *impl_;
  if (!m.last) return {};
  return pngOfBgr(vision::annotate(m.last->views, m.last->perception, m.perceiver.spec()));
}

}  // namespace pegaso::physics
