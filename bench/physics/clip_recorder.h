// Filming a world: every camera's scene captured every few physics steps,
// from the world's step watcher, and drawn and encoded (bench/io/clip.h) on
// a thread of its own while physics goes on.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "bench/physics/action_report.h"
#include "bench/physics/clips.h"
#include "reasoning/event.h"
#include "sim/renderer.h"
#include "sim/world.h"

namespace pegaso::physics {

class ClipRecorder {
 public:
  // Films `cameras` of `world` (vision's size width x height, scaled) with
  // a renderer of its own, whose buffer is the clip's size. The world must
  // outlive the recorder. Throws sim::MujocoError when the renderer cannot
  // start.
  ClipRecorder(sim::World& world, std::vector<std::string> cameras, int width, int height,
               ClipOptions options);
  ~ClipRecorder();
  ClipRecorder(const ClipRecorder&) = delete;
  ClipRecorder& operator=(const ClipRecorder&) = delete;

  // New clips from the scene as it is now (frame 0); frame k comes after k
  // periods of physics steps, from the world's step watcher.
  void start();
  void onStep();
  // The steps of the action `r` reports, which began at the world's step
  // `at` (sim::World::steps()): its control step then, nature's after the
  // control motion's steps.
  void mark(const ActionReport& r, long at);
  // The clips since start(), finished (every frame drawn and encoded);
  // the next clips begin at start(). Throws std::runtime_error when drawing
  // or encoding failed.
  TaskClips finish();
  // Time this thread spent filming so far: capturing the scenes, waiting
  // for the drawing thread, finishing the clips (s).
  double seconds() const { return seconds_; }

 private:
  void frame();

  sim::World& world_;
  std::vector<std::string> cameras_;
  int width_, height_, period_;
  ClipOptions options_;
  // The drawing thread: its renderer, the clips' encoders, the frames queued.
  struct Drawing;
  std::unique_ptr<Drawing> drawing_;
  std::unique_ptr<sim::SceneCapture> capture_;
  bool filming_ = false;
  long start_ = 0;
  std::vector<ClipMark> marks_;
  double seconds_ = 0;
};

}  // namespace pegaso::physics
