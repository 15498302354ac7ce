#include "bench/physics_world.h"

#include <algorithm>
#include <chrono>
#include <opencv2/imgproc.hpp>
#include <utility>

#include "bench/output.h"
#include "bench/perceive_scene.h"
#include "sim/mujoco_handles.h"
#include "vision/annotate.h"

namespace pegaso {
namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// The sensor noise's stream is derived from the run's seed, apart from the
// injector's (seeded with the seed itself) and the realisation's
// (docs/design.md, "Determinism").
constexpr uint64_t kNoiseStream = 0x6a09e667f3bcc909ull;

// The world of `s`, built and settled; `setup` gets both times.
sim::World settledWorld(const ScenarioFile& s, uint64_t seed, SetupSeconds& setup) {
  auto t0 = Clock::now();
  sim::World w(s, s.sim, s.vision, seed);
  setup.build = since(t0);
  t0 = Clock::now();
  w.settle();
  setup.settle = since(t0);
  return w;
}

// An 8-bit BGR image as PNG bytes.
std::string pngOfBgr(const cv::Mat& bgr) {
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  return encodePng(rgb.cols, rgb.rows, rgb.ptr<uint8_t>());
}

// The action executed `index`-th (from 0) in words, for a fault's message.
std::string actionWords(const Domain& d, const Action& a, int index) {
  return toString(d, a) + " (action " + std::to_string(index + 1) + ")";
}

}  // namespace

PhysicsWorld::PhysicsWorld(const ScenarioFile& s, uint64_t seed)
    : s_(s),
      seed_(seed),
      world_(settledWorld(s_, seed, setup_)),
      actor_(s_, world_, seed),
      renderer_(world_.model()),
      perceiver_(visionScene(s_, world_)),
      noise_rng_(seed ^ kNoiseStream) {
  if (world_.unstable()) throw controller::WorldFault("physics diverged while the world settled");
}

void PhysicsWorld::execute(const Action& a) {
  const std::string what = actionWords(domain(), a, counts_.actions);
  const auto t0 = Clock::now();
  ActionReport r;
  try {
    r = actor_.execute(a);
  } catch (const sim::MujocoError& e) {
    throw controller::WorldFault("MuJoCo failed during " + what + ": " + e.what());
  }
  const double wall = since(t0);
  // Physics: stepping, realising nature's action and reading the true state;
  // the planner's own time is planning.
  seconds_.planning += r.planner_seconds;
  seconds_.physics += wall - r.planner_seconds;
  counts_.physics_steps += r.physics_steps;
  ++counts_.actions;
  reports_.push_back(r);
  if (world_.unstable()) throw controller::WorldFault("physics diverged during " + what);
  if (!r.planned) throw controller::WorldFault("no path for a motion of " + what);
}

controller::Observation PhysicsWorld::observe() {
  LastObservation o;
  auto t0 = Clock::now();
  o.views = renderViews(renderer_, world_, s_, &noise_rng_);
  seconds_.render += since(t0);
  t0 = Clock::now();
  // No belief: see the file comment of bench/physics_world.h.
  o.perception = perceiver_.perceive(o.views);
  seconds_.vision += since(t0);
  ++counts_.observations;
  counts_.frames += static_cast<int>(o.views.size());
  controller::Observation out{o.perception.percepts, o.perception.state};
  last_ = std::move(o);
  return out;
}

controller::Truth PhysicsWorld::truth() const {
  controller::Truth t;
  t.history = actor_.history();
  t.state = world_.trueState();
  for (const Mismatch& m : actor_.mismatches()) t.mismatches.push_back(toSeamMismatch(domain(), m));
  t.seconds = seconds_;
  return t;
}

std::vector<CameraImages> PhysicsWorld::lastImages() const {
  std::vector<CameraImages> out;
  if (!last_) return out;
  const cv::Mat all = vision::annotate(last_->views, last_->perception, perceiver_.spec());
  // annotate puts the views side by side, in order, above its panel.
  int x = 0;
  for (const vision::View& v : last_->views) {
    const cv::Mat mine = all(cv::Rect(x, 0, v.bgr.cols, v.bgr.rows));
    out.push_back({v.name, pngOfBgr(v.bgr), pngOfBgr(mine.clone())});
    x += v.bgr.cols;
  }
  return out;
}

std::string PhysicsWorld::lastAnnotatedPng() const {
  if (!last_) return {};
  return pngOfBgr(vision::annotate(last_->views, last_->perception, perceiver_.spec()));
}

controller::Mismatch toSeamMismatch(const Domain& d, const Mismatch& m) {
  controller::Mismatch out;
  out.action = m.action;
  for (int x = 0; x < d.numPayloads(); ++x) {
    const bool held_e = m.expected.holding() == x, held_p = m.physical.holding() == x;
    if (held_e != held_p || m.expected.support(x) != m.physical.support(x))
      out.payloads.push_back(d.name(x));
  }
  std::string moved;
  for (const std::string& x : m.moved) {
    moved += (moved.empty() ? "" : ", ") + x;
    if (std::find(out.payloads.begin(), out.payloads.end(), x) == out.payloads.end())
      out.payloads.push_back(x);
  }
  out.message = "after " + m.action + " (action " + std::to_string(m.index + 1) + "): ";
  if (!(m.expected == m.physical))
    out.message += "the true history reaches " + m.expected.toString(d) + ", physics shows " +
                   m.physical.toString(d) + (moved.empty() ? "" : "; ");
  if (!moved.empty()) out.message += moved + " moved with no step naming them";
  return out;
}

}  // namespace pegaso
