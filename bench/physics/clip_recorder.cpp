#include "bench/physics/clip_recorder.h"

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>

#include "bench/io/clip.h"
#include "reasoning/clock.h"

namespace pegaso::physics {
namespace {

// A clip's renderer: no multisampling, round geoms in 12 slices and 6
// stacks (the model's 28 and 16 are for vision's frames), boxes' faces
// whole, planes in at most 10 x 10 squares: the scene's lights are
// directional, so the pixels hardly change and a frame costs a third less.
// docs/design.md ("Clips") has the measurements.
sim::RenderOptions clipRendering(int width, int height) {
  sim::RenderOptions o;
  o.width = width;
  o.height = height;
  o.samples = 0;
  o.slices = 12;
  o.stacks = 6;
  o.quads = 1;
  o.plane_squares = 10;
  return o;
}

int evenScaled(int pixels, double scale) {
  return std::max(2, static_cast<int>(pixels * scale) / 2 * 2);
}

// Frames waiting to be drawn at most: about a second of clip.
constexpr size_t kQueued = 12;

// One frame of every camera, as captured.
struct Job {
  std::vector<sim::SceneSnapshot> views;
  double time = 0;
};

}  // namespace

// The drawing thread owns the renderer (its OpenGL context is current there
// alone) and, while frames are queued, the encoders; the filming thread
// touches the encoders only when every queued frame is done.
struct ClipRecorder::Drawing {
  std::mutex mutex;
  std::condition_variable changed;
  std::deque<Job> jobs;
  long queued = 0, done = 0;
  bool ready = false, closing = false;
  std::exception_ptr error;
  const mjModel* model = nullptr;  // the renderer's, once ready
  std::vector<std::unique_ptr<io::ClipEncoder>> encoders;
  std::thread thread;

  Drawing(const mjModel* m, const std::vector<std::string>& cameras, int width, int height,
          const ClipOptions& options) {
    thread = std::thread([=, this, &options] { run(m, cameras, width, height, options); });
    std::unique_lock lock(mutex);
    changed.wait(lock, [this] { return ready; });
    if (error) {
      lock.unlock();
      close();
      std::rethrow_exception(error);
    }
  }
  ~Drawing() { close(); }

  void close() {
    {
      std::lock_guard lock(mutex);
      closing = true;
    }
    changed.notify_all();
    if (thread.joinable()) thread.join();
  }

  void run(const mjModel* m, std::vector<std::string> cameras, int width, int height,
           const ClipOptions& options) {
    std::unique_ptr<sim::Renderer> renderer;
    try {
      renderer = std::make_unique<sim::Renderer>(m, clipRendering(width, height));
    } catch (...) {
      error = std::current_exception();
    }
    std::unique_lock lock(mutex);
    model = renderer ? renderer->model() : nullptr;
    ready = true;
    changed.notify_all();
    while (renderer) {
      changed.wait(lock, [this] { return closing || !jobs.empty(); });
      if (jobs.empty()) break;
      Job job = std::move(jobs.front());
      jobs.pop_front();
      const bool failed = static_cast<bool>(error);  // the frames after a failure are dropped
      lock.unlock();
      try {
        for (size_t i = 0; i < job.views.size() && !failed; ++i) {
          const sim::Frame f = renderer->draw(job.views[i], width, height);
          if (options.tap) options.tap(cameras[i], f, job.time);
          encoders[i]->add(f.rgb.data());
        }
      } catch (...) {
        lock.lock();
        error = std::current_exception();
        lock.unlock();
      }
      lock.lock();
      ++done;
      changed.notify_all();
    }
  }

  void add(Job job) {
    std::unique_lock lock(mutex);
    changed.wait(lock, [this] { return jobs.size() < kQueued; });
    jobs.push_back(std::move(job));
    ++queued;
    changed.notify_all();
  }

  // Waits until every queued frame is drawn; rethrows what failed there.
  void drain() {
    std::unique_lock lock(mutex);
    changed.wait(lock, [this] { return done == queued; });
    if (error) std::rethrow_exception(error);
  }
};

ClipRecorder::ClipRecorder(sim::World& world, std::vector<std::string> cameras, int width,
                           int height, ClipOptions options)
    : world_(world),
      cameras_(std::move(cameras)),
      width_(evenScaled(width, options.scale)),
      height_(evenScaled(height, options.scale)),
      period_(std::max(1, static_cast<int>(std::lround(options.frame_seconds / world.timestep())))),
      options_(std::move(options)),
      drawing_(std::make_unique<Drawing>(world.model(), cameras_, width_, height_, options_)),
      capture_(std::make_unique<sim::SceneCapture>(drawing_->model)) {}

ClipRecorder::~ClipRecorder() = default;

void ClipRecorder::start() {
  const auto t0 = Clock::now();
  drawing_->drain();
  const auto frame_us = std::llround(period_ * world_.timestep() * 1e6);
  drawing_->encoders.clear();
  for (size_t i = 0; i < cameras_.size(); ++i)
    drawing_->encoders.push_back(std::make_unique<io::ClipEncoder>(width_, height_, frame_us));
  marks_.clear();
  filming_ = true;
  start_ = world_.steps();
  seconds_ += secondsSince(t0);
  frame();
}

void ClipRecorder::onStep() {
  if (filming_ && (world_.steps() - start_) % period_ == 0) frame();
}

void ClipRecorder::mark(const ActionReport& r, long at) {
  const Event steps = r.steps();
  for (size_t i = 0; i < steps.size(); ++i) {
    const long began = i == 0 ? at : at + r.control_steps;
    marks_.push_back({static_cast<double>(began - start_) * world_.timestep(), steps[i]});
  }
}

void ClipRecorder::frame() {
  const auto t0 = Clock::now();
  Job job;
  job.time = static_cast<double>(world_.steps() - start_) * world_.timestep();
  for (const std::string& camera : cameras_)
    job.views.push_back(capture_->capture(world_.data(), camera));
  drawing_->add(std::move(job));
  seconds_ += secondsSince(t0);
}

TaskClips ClipRecorder::finish() {
  const auto t0 = Clock::now();
  TaskClips out;
  out.frame_seconds = period_ * world_.timestep();
  out.sim_seconds = static_cast<double>(world_.steps() - start_) * world_.timestep();
  filming_ = false;
  drawing_->drain();
  for (size_t i = 0; i < drawing_->encoders.size(); ++i) {
    io::ClipEncoder& e = *drawing_->encoders[i];
    out.cameras.push_back(
        {cameras_[i], {}, e.frames(), e.width(), e.height(), e.frames() * out.frame_seconds});
    out.cameras.back().webm = e.finish();
  }
  drawing_->encoders.clear();
  out.marks = std::move(marks_);
  marks_.clear();
  seconds_ += secondsSince(t0);
  return out;
}

}  // namespace pegaso::physics
