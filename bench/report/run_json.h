// The record of a closed-loop run (`pegaso run`) and its report.json, whose
// keys docs/scenario-format.md lists ("What each command writes"). The monitor's
// view of each task (controller/monitor/monitor.h) sits beside the world's
// truth after it, which the monitor never reads: the report scores the one
// against the other.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench/scenario/scenario_file.h"
#include "controller/golog/goal.h"
#include "controller/monitor/monitor.h"
#include "controller/monitor/world.h"
#include "reasoning/domain.h"

namespace pegaso::report {

// One camera's frames after a task, as paths relative to the output folder.
struct CameraFrames {
  std::string camera;
  std::string raw;        // the rendered image
  std::string annotated;  // the vision's annotation of it
};

// What the bench read of the world after one task.
struct TaskTruth {
  monitor::Truth truth;              // the world's truth right after the task
  std::vector<CameraFrames> frames;  // empty for the model world
  // The task's clips as report.json holds them (bench/cli/clip_files.h),
  // null when none were filmed (the model world, `run --no-clips`).
  nlohmann::json clips;
};

struct RunRecord {
  std::string world;  // "physics" or "model"
  uint64_t seed = 0;
  State initial;         // the believed initial state
  State true_initial;    // the world's (physics: read once it settled)
  monitor::Truth start;  // the world's truth before the first task
  monitor::RunResult result;
  std::vector<TaskTruth> after;     // one per task of result.tasks
  monitor::Truth final;             // the world's truth when the monitor stopped
  nlohmann::json unfinished_clips;  // after the last task (a fault's), or null
};

// The content of report.json.
nlohmann::json reportJson(const ScenarioFile& s, const Domain& d, const golog::Goal& goal,
                          const RunRecord& r);

// One line: why the monitor stopped, with what a user needs to act on it
// (the fault's message, the best refused instance, the task bound).
std::string stopDetail(const ScenarioFile& s, const Domain& d, const monitor::RunResult& r);

}  // namespace pegaso::report
