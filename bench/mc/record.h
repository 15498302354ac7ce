// The record of one Monte Carlo run (docs/scenario-format.md, "Outputs of
// mc and merge"): what the monitor did and believed against the world's truth, task by
// task, the injected events against the injection model's expectation, and
// the seconds by stage. One JSON object on one line of runs.jsonl; the
// summary and merge read it back.
#pragma once

#include <array>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "controller/monitor/truth.h"

namespace pegaso::mc {

// One executed task, scored against the world's truth after it.
struct TaskResult {
  std::string task;                       // the procedure's name (its type)
  double ep = 0;                          // the chosen instance's EP (predicted)
  std::vector<std::string> true_history;  // the world's steps during the task
  // The preferred explanation; none when the observation was unexplained.
  std::optional<std::vector<std::string>> diagnosed_history;
  bool history_correct = false;  // the explanation is the true history
  bool state_correct = false;    // the belief after the task is the true state
  bool ideal_reached = false;    // the ideal outcome's On atoms and Holding hold in truth
  double optimal = 0;            // the Bayes-optimal history accuracy, believed model
  double optimal_true = 0;       // the same under the injection model (the true one)
  int mismatches = 0;            // realisation mismatches during the task
  // The looks of a task that looked again (docs/design.md, "The second
  // look"); none, and no key in its line, when it looked once at each point.
  std::optional<int> looks;
  // The belief after the task (beliefJson) when it holds several states;
  // none, and no key in its line, when it is one known state.
  std::optional<nlohmann::json> belief;
};

// Kinds of injected events: a failed control action by type, then nature's.
enum class Kind { kGoToFailure, kGraspFailure, kMoveToFailure, kSlip, kFall, kShift };
constexpr int kKinds = 6;
// "goTo_failure", "grasp_failure", "moveTo_failure", "slip", "fall", "shift".
const char* kindName(Kind k);

// The injected events of one kind: how many happened, and the injection
// model's expectation and variance of that count (sums over the executed
// actions of p and p(1 - p), p the kind's probability in the true state
// before the action).
struct Tally {
  int64_t observed = 0;
  double expected = 0, variance = 0;
  Tally& operator+=(const Tally& o);
};
using Tallies = std::array<Tally, kKinds>;

// Seconds of one run: the world's stages and the monitor's reasoning
// (controller/monitor/truth.h), and the wall-clock time of the whole run
// (building the world included).
struct RunSeconds : monitor::StageSeconds {
  double total = 0;
  using StageSeconds::operator+=;
  RunSeconds& operator+=(const RunSeconds& o);
};
// {"physics", "planning", "render", "vision", "reasoning", "total"}.
nlohmann::ordered_json toJson(const RunSeconds& s);

struct RunRecord {
  int64_t run = 0;            // the index
  uint64_t seed = 0;          // runSeed(S, run)
  bool goal_reached = false;  // the monitor stopped believing the goal holds
  bool goal_true = false;     // the goal holds in the world's true final state
  std::string stop_reason;    // "goal", "no_task", "no_safe_task", "max_tasks", "sim_fault"
  std::vector<TaskResult> tasks;
  Tallies injected;
  int mismatches = 0;                    // over the run
  std::optional<std::string> sim_fault;  // the message, for stop_reason sim_fault
  // In a physical world, each payload's pose when the run ended, by name:
  // [x, y, z, qw, qx, qy, qz] (m, unit quaternion), each rounded to 1e-6;
  // none, and no key in its line, in a model world or after a sim fault.
  std::optional<nlohmann::json> final_poses;
  RunSeconds seconds;  // the only field that varies between runs of one seed
};

// The record as one line of JSON (no line break), keys in a fixed order with
// "seconds" last: dropping it leaves the bytes that depend on (S, i) alone.
std::string toJsonLine(const RunRecord& r);
// Reads a record back; throws std::runtime_error (nlohmann's, or naming the
// missing key) when the JSON is not one.
RunRecord fromJson(const nlohmann::json& j);

}  // namespace pegaso::mc
