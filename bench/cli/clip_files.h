// The clips of a task (`run`) or of an action (`exec --frames`) as the files
// the command writes and as the JSON of report.json and exec.json
// (docs/scenario-format.md, "What each command writes").
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "bench/physics/clips.h"
#include "reasoning/domain.h"

namespace pegaso::cli {

using Files = std::vector<std::pair<std::string, std::string>>;  // relative path, bytes

// Adds `<stem>_<camera>.webm` to `files` for each camera and returns
// {"frame_seconds", "sim_seconds", "cameras": {camera: {"path", "frames",
// "width", "height", "duration"}}, "marks": [{"time", "step"}]}.
nlohmann::json clipFiles(const Domain& d, physics::TaskClips clips, const std::string& stem,
                         Files& files);

}  // namespace pegaso::cli
