// Clips of a run in physics, as plain data: every camera filmed while the
// arm acts, one WebM clip a camera a task, with the true history's steps
// marked at their simulated times (bench/physics/clip_recorder.h films).
// docs/scenario-format.md ("What each command writes") says what `run` and
// `exec` write of them.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "reasoning/event.h"
#include "sim/frame.h"

namespace pegaso::physics {

struct ClipOptions {
  // A frame every this long in simulated time (s): 12.5 frames a simulated
  // second, enough to follow a slip or a fall (one lasts a few tenths of a
  // second), rounded to whole physics steps.
  double frame_seconds = 0.08;
  // A clip's frames are the vision frames' size times this, in even pixels.
  double scale = 0.5;
  // When set, each frame as rendered, with its time from the clip's start,
  // before it is encoded (for tests that compare decoded frames).
  std::function<void(const std::string& camera, const sim::Frame&, double time)> tap;
};

// One camera's clip of a task.
struct CameraClip {
  std::string camera;
  std::string webm;  // the file's bytes
  int frames = 0;
  int width = 0, height = 0;
  double duration = 0;  // s: frames x frame_seconds
};

// A step of the true history and when it began, in seconds from the clip's
// start (a control step when its motion began, nature's when it was realised).
struct ClipMark {
  double time = 0;
  Step step;
};

struct TaskClips {
  std::vector<CameraClip> cameras;
  std::vector<ClipMark> marks;
  double frame_seconds = 0;  // a frame's duration, in whole physics steps
  double sim_seconds = 0;    // simulated time from the clip's start to its end
};

}  // namespace pegaso::physics
