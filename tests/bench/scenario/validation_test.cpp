// One test per validation rule of docs/scenario-format.md: each bad file under
// tests/bench/scenario/data/ is rejected with its file, the offending line and a message
// that says what is wrong.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <ostream>
#include <set>
#include <string>
#include <vector>

#include "bench/scenario/yaml.h"
#include "reasoning/error.h"

namespace pegaso {
namespace {

using ::testing::HasSubstr;

std::string badFile(const std::string& name) {
  return std::string(PEGASO_SOURCE_DIR) + "/tests/bench/scenario/data/" + name + ".yaml";
}

// One rule: tests/bench/scenario/data/<file>.yaml is rejected at `line`, with every one of
// `words` in the message.
struct Rule {
  const char* file;
  int line;
  std::vector<std::string> words;
};

// gtest names a rule by its file in test listings.
void PrintTo(const Rule& r, std::ostream* os) { *os << r.file; }

const Rule kRules[] = {
    // YAML syntax and document shape.
    {"syntax", 8, {"YAML syntax"}},
    {"not_utf8", 3, {"not UTF-8"}},
    {"empty", 1, {"empty"}},
    {"not_a_mapping", 2, {"mapping"}},
    {"two_documents", 32, {"one YAML document"}},
    {"stray_comma", 2, {"mapping"}},
    // Unknown, missing and duplicate keys, at every level.
    {"unknown_key_top", 19, {"unknown key \"goals\"", "top level"}},
    {"unknown_key_payload", 13, {"unknown key \"colour\"", "world.payloads[1]", "color"}},
    {"unknown_key_exogenous",
     25,
     {"unknown key \"slide\"", "model.exogenous.after_failed_grasp", "fall, shift"}},
    {"missing_key_top", 2, {"missing key \"goal\""}},
    {"missing_key_payload", 13, {"world.payloads[1]", "missing key \"shape\""}},
    {"duplicate_key", 4, {"duplicate key \"seed\"", "line 3"}},
    // Names.
    {"duplicate_name", 13, {"duplicate payload name \"p1\"", "line 12"}},
    {"payload_and_landmark", 13, {"\"l2\"", "both a payload and a landmark", "line 8"}},
    {"reserved_name", 10, {"\"ground\"", "reserved"}},
    {"not_a_name", 13, {"\"p 2\"", "not a name"}},
    // Landmarks: reach, pallet, overlap.
    {"out_of_reach", 10, {"landmark l4", "out of the arm's reach", "0.816", "[0.15, 0.8]"}},
    {"off_pallet",
     10,
     {"landmark l4", "falls off the pallet", "y spans [0.24, 0.32]", "[-0.3, 0.3]"}},
    {"overlap", 8, {"landmarks l2 and l1", "overlap"}},
    {"pallet_over_base",
     4,
     {"the pallet comes 0 m from the arm's base axis", "keep 0.08 m clear of it"}},
    // Payloads and their slots.
    {"payload_too_large",
     17,
     {"payload p2", "larger than its slot l1", "[0.05, 0.05]", "[0.04, 0.04]"}},
    // Nothing rests on a round payload.
    {"round_support_initial",
     13,
     {"initial tower on l1 puts p2 on p1, a sphere",
      "nothing may rest on a sphere or an ellipsoid"}},
    {"round_support_goal", 17, {"goal tower on l1 puts p2 on p1, an ellipsoid"}},
    // What the arm can do (sim/arm_geometry.h).
    {"mass_over_limit", 9, {"mass: 3 kg is outside [0, 1.5] kg", "sets on any tower"}},
    {"half_size_out_of_range", 9, {"half-size 0.01 m", "for a cylinder: [0.02, 0.1] m"}},
    {"landmarks_too_close",
     7,
     {"landmarks l2 and l1 (line 6) are 0.11 m apart", "the planner needs 0.15 m"}},
    {"stack_too_high",
     6,
     {"landmark l1 holds stacks up to 0.230656 m high (0.282843 m from the base)",
      "the goal tower on l1 is 0.25 m high"}},
    {"stack_in_front",
     7,
     {"landmark l1 holds stacks up to 0.2 m high",
      "in front of l2, 0.2 m nearer the base on the arm's way to it",
      "the initial tower on l1 is 0.25 m high"}},
    {"size_count", 13, {"world.payloads[1].size", "cylinder takes 2 half-sizes", "got 3"}},
    {"size_not_positive", 13, {"size[1]", "> 0"}},
    {"mass_not_positive", 13, {"mass", "> 0", "-0.2"}},
    {"shape_unknown", 13, {"\"cone\"", "box, cylinder, sphere, ellipsoid"}},
    {"color_unknown", 13, {"unknown colour \"purple\"", "[r, g, b]"}},
    {"color_rgb_range", 13, {"color[2]", "255", "[0, 1]"}},
    {"color_rgb_count", 13, {"color", "3 numbers", "got 2"}},
    // The initial state.
    {"tower_unknown_payload", 18, {"initial tower", "\"p9\"", "unknown payload"}},
    {"tower_payload_twice", 19, {"payload p2 appears twice", "line 17"}},
    {"ground_payload_twice", 19, {"payload p1 appears twice", "line 17"}},
    {"initial_missing_payload", 16, {"payload p4 is missing"}},
    {"initial_unknown_landmark", 18, {"\"l7\"", "not a landmark"}},
    {"initial_on_payload", 18, {"\"p2\"", "is a payload"}},
    // Probabilities.
    {"probability_range", 23, {"model.success.grasp", "1.2", "outside [0, 1]"}},
    {"exogenous_sum", 25, {"after_failed_grasp", "sum above 1", "fall 0.8 + shift 0.3 = 1.1"}},
    {"exogenous_sum_default", 26, {"after_failed_moveTo", "fall 0.9 + slip 0.2 = 1.1"}},
    {"success_unknown_object", 23, {"model.success.grasp", "\"p9\"", "not a payload"}},
    {"success_landmark_grasp", 23, {"model.success.grasp", "\"l2\"", "not a payload"}},
    {"success_no_default", 23, {"model.success.grasp", "missing key \"default\""}},
    {"injection_unknown", 29, {"injection", "\"model\""}},
    {"injection_bad_block", 30, {"injection.success.grasp", "1.5", "outside [0, 1]"}},
    // The goal.
    {"goal_unknown_object", 20, {"goal tower", "\"p8\"", "unknown payload"}},
    {"goal_unknown_landmark", 20, {"goal towers", "\"l9\"", "not a landmark"}},
    {"goal_on_ground", 20, {"goal towers", "\"ground\""}},
    {"goal_on_itself", 20, {"payload p3 on itself"}},
    {"goal_cycle", 21, {"cycle", "p1 on p3 on p1"}},
    {"goal_unreachable",
     19,
     {"cannot reach the goal", "only lead back among the 5297 states",
      "at l1: [p5, p2], l2: [p3], l3: [p4, p1]", "3 of 5 goal payloads"}},
    {"goal_two_on_one", 22, {"two payloads directly on p1", "p3 (line 21)", "p2"}},
    {"goal_payload_twice", 22, {"goal", "payload p3 appears twice", "line 21"}},
    {"goal_both", 21, {"exactly one of towers, formula", "both"}},
    {"goal_neither", 19, {"exactly one of towers, formula", "neither"}},
    {"goal_empty_tower", 20, {"goal tower on l4 is empty"}},
    {"goal_formula_syntax", 20, {"goal.formula: ", "expected a variable or an object"}},
    {"goal_formula_unknown", 20, {"goal.formula: ", "unknown variable or object 'p9'"}},
    // Types.
    {"type_number_for_list", 8, {"world.landmarks[1].at", "list of 2 numbers", "\"0.45\""}},
    {"type_list_for_number", 13, {"mass", "expected a number", "a list"}},
    {"type_string_for_number", 13, {"mass", "expected a number", "\"0.20\""}},
    {"type_map_for_list", 6, {"world.landmarks", "expected a list", "a mapping"}},
    {"type_not_finite", 13, {"mass", "finite"}},
    {"seed_negative", 3, {"seed", "whole number >= 0"}},
    // Settings: enumerations and ranges.
    {"preference_unknown", 28, {"preference", "\"best\"", "map, paper"}},
    {"observe_unknown", 30, {"controller.observe", "\"always\""}},
    {"camera_unknown", 31, {"vision.cameras[1]", "\"front\"", "top, side"}},
    {"camera_twice", 31, {"camera \"top\" listed twice"}},
    {"width_not_positive", 31, {"vision.width", "> 0"}},
    {"height_not_integer", 31, {"vision.height", "whole number", "480.5"}},
    {"max_tasks_not_positive", 30, {"controller.max_tasks", "> 0"}},
    {"min_safety_range", 30, {"controller.min_safety", "1.5", "[0, 1]"}},
    {"noise_negative", 31, {"vision.noise.depth_sigma", ">= 0"}},
    {"timestep_not_positive", 32, {"sim.timestep", "> 0"}},
    {"gravity_count", 32, {"sim.gravity", "3 numbers", "got 2"}},
    // Settings beyond what the simulator, renderer and search honour.
    {"timestep_too_small", 32, {"sim.timestep", "1e-06 s", "outside [0.0001, 0.01] s"}},
    {"timestep_too_large", 32, {"sim.timestep", "0.05 s", "outside [0.0001, 0.01] s"}},
    {"gravity_too_strong", 32, {"sim.gravity", "magnitude 1000", "above 20"}},
    {"width_too_large", 31, {"vision.width", "100000 px", "outside [16, 4096] px"}},
    {"height_too_small", 31, {"vision.height", "8 px", "outside [16, 4096] px"}},
    {"max_tasks_too_large", 30, {"controller.max_tasks", "1000000000", "outside [1, 1000]"}},
    {"max_depth_too_large", 30, {"controller.max_depth", "100000", "outside [1, 100]"}},
    {"max_traces_too_large", 30, {"controller.max_traces", "10000000", "outside [1, 100000]"}},
    {"look_again_below_range", 30, {"controller.look_again_below", "1.5", "[0, 1]"}},
    {"look_again_once",
     30,
     {"controller.look_again_below", "max_looks 2 or more", "max_looks is 1"}},
    {"max_looks_not_positive", 30, {"controller.max_looks", "> 0"}},
    {"max_looks_too_large", 30, {"controller.max_looks", "1000", "outside [1, 100]"}},
    {"doubt_ratio_negative", 30, {"controller.doubt_ratio", ">= 0, got -1"}},
    {"sensor_model_missing",
     31,
     {"vision.sensor_model", "sensor model file \"sensor/no_such_model.yaml\" not found",
      "tests/bench/scenario/data/sensor/no_such_model.yaml"}},
    {"payload_size_too_large", 15, {"world.payloads[3].size[0]", "10 m", "outside [0, 0.1] m"}},
    {"mass_too_large", 13, {"world.payloads[1].mass", "1000 kg", "outside [0, 1.5] kg"}},
    {"pallet_too_large", 5, {"world.pallet.size[0]", "100 m", "outside [0, 2] m"}},
    // A scenario's name names its output folder: never a path.
    {"name_escapes", 2, {"\"../../escaped\" is not a scenario name", "out/<name>"}},
    {"name_dot", 2, {"\"..\" is not a scenario name"}},
    {"name_absolute", 2, {"\"/tmp/escaped\" is not a scenario name"}},
    // The task file.
    {"tasks_missing",
     21,
     {"task file \"tasks/no_such_library.golog\" not found",
      "tests/bench/scenario/data/tasks/no_such_library.golog"}},
};

class ScenarioValidation : public ::testing::TestWithParam<Rule> {};

TEST_P(ScenarioValidation, RejectsWithFileLineAndReason) {
  const Rule& rule = GetParam();
  std::string file = badFile(rule.file);
  try {
    loadScenario(file);
    ADD_FAILURE() << rule.file << " was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), file);
    EXPECT_EQ(e.line(), rule.line) << e.what();
    // "file:line: message", or "file:line:column: message" for a formula.
    const std::string at = file + ":" + std::to_string(rule.line) + ":";
    EXPECT_THAT(e.what(),
                HasSubstr(e.column() > 0 ? at + std::to_string(e.column()) + ": " : at + " "));
    for (const auto& w : rule.words) EXPECT_THAT(e.message(), HasSubstr(w));
  }
}

INSTANTIATE_TEST_SUITE_P(Rules, ScenarioValidation, ::testing::ValuesIn(kRules),
                         [](const auto& info) { return std::string(info.param.file); });

// Every bad file under tests/bench/scenario/data/ is a rule above.
TEST(ScenarioValidationData, EveryBadFileHasItsRule) {
  std::set<std::string> rules;
  for (const Rule& r : kRules) rules.insert(r.file);
  const std::string data = std::string(PEGASO_SOURCE_DIR) + "/tests/bench/scenario/data";
  for (auto& e : std::filesystem::directory_iterator(data)) {
    if (e.path().extension() != ".yaml") continue;
    EXPECT_TRUE(rules.count(e.path().stem().string())) << e.path();
  }
}

// A goal formula's error is placed at its column in the scenario file:
// `  formula: "on(p1, l3) & on(p9, p1)"`, the text from column 13, p9 at 29.
TEST(ScenarioValidationData, GoalFormulaErrorAtItsColumn) {
  try {
    loadScenario(badFile("goal_formula_unknown"));
    ADD_FAILURE() << "an unknown object in the goal formula was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 20);
    EXPECT_EQ(e.column(), 29) << e.what();
  }
}

TEST(ScenarioValidationData, ScenarioFileMissing) {
  try {
    loadScenario(badFile("no_such_scenario"));
    ADD_FAILURE() << "a missing file was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), badFile("no_such_scenario"));
    EXPECT_THAT(e.message(), HasSubstr("cannot read"));
  }
}

}  // namespace
}  // namespace pegaso
