// `pegaso sweep` (docs/design.md, "Sweeps"): what the sensor model and the
// second look buy under noise. The conditions (each depth sigma with rgb 0,
// each rgb sigma > 0 with depth 0, and pairs of both), the scenario of each condition and mode,
// and sweep.json's rows and sweep.md's table made from the modes' summaries.
#pragma once

#include <array>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench/scenario/scenario_file.h"
#include "reasoning/sensor_model.h"

namespace pegaso::report {

struct Condition {
  double rgb = 0, depth = 0;  // rgb_sigma (full scale), depth_sigma (m)
  // "rgb0_depth0.002": the name of its folder and sensor file.
  std::string name() const;
};

// A list of sigmas for `option` ("0,0.002,0.01"): numbers in [0, max], none
// twice. Throws InputError("<option>: ...") otherwise.
std::vector<double> parseSigmas(const std::string& text, const std::string& option, double max);

// A list of noises together for `option` ("0.05:0.005,0.1:0.01"): rgb and
// depth sigma pairs, each sigma in [0, max], none twice; "" is none.
// Throws InputError("<option>: ...") otherwise.
std::vector<Condition> parsePairs(const std::string& text, const std::string& option, double max);

// Each depth sigma with rgb 0, then each rgb sigma > 0 with depth 0, then
// each pair of `both` that is neither of those.
std::vector<Condition> conditions(const std::vector<double>& depth, const std::vector<double>& rgb,
                                  const std::vector<Condition>& both = {});

// zero_one: no sensor model; calibrated: the condition's; second_look: the
// condition's and the second look.
inline const std::array<const char*, 3> kModes{"zero_one", "calibrated", "second_look"};

struct Looks {
  double look_again_below = 0.9;
  int max_looks = 3;
};

// `s` with the condition's noise and mode `mode`'s sensor model and looks
// (one look, none again, but in second_look).
ScenarioFile conditioned(const ScenarioFile& s, const Condition& c, const std::string& mode,
                         const SensorModel& calibrated, const Looks& looks);

// A mode's row of sweep.json from its summary.json: runs, tasks, and
// state_accuracy, history_accuracy, optimal_history_accuracy, goal_rate
// and unexplained (tasks, rate) with their 95% intervals.
nlohmann::ordered_json modeRow(const nlohmann::ordered_json& summary);

// The comment of a condition's sensor model file: the scenario, the
// samples, the seed and the noise (`s` conditioned).
std::string sensorFileComment(const ScenarioFile& s, int64_t samples, uint64_t seed);

// sweep.md: a markdown table, one row per condition and mode.
std::string markdownTable(const nlohmann::ordered_json& sweep);

}  // namespace pegaso::report
