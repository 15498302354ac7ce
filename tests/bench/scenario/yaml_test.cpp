// Reading scenarios: defaults, per-object success, colours, the goal forms,
// the task path, and the resolved form that loads back to the same scenario.
#include "bench/scenario/yaml.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "reasoning/error.h"

namespace pegaso {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

// Inline scenarios load as if they sat in scenarios/, so the default task
// library resolves to the shipped one.
const std::string kInlineFile =
    std::string(PEGASO_SOURCE_DIR) + "/scenarios/inline.yaml";  // doc_paths: ignore

const char* kWorld = R"(
world:
  landmarks:
    - {name: l1, at: [0.45, -0.10]}
    - {name: l2, at: [0.45,  0.10]}
    - {name: l3, at: [0.30,  0.00], size: [0.05, 0.03]}
  payloads:
    - {name: p1, shape: box, size: [0.025, 0.02, 0.015], color: red}
    - {name: p2, shape: cylinder, size: [0.02, 0.03], color: [0.2, 0.4, 0.6], mass: 0.3}
    - {name: p3, shape: sphere, size: [0.02], color: orange}
    - {name: p4, shape: ellipsoid, size: [0.02, 0.025, 0.01], color: cyan}
)";

ScenarioFile load(const std::string& rest) {
  return loadScenarioText(std::string(kWorld) + rest, kInlineFile);
}

const char* kSimple = R"(
initial: {l1: [p1, p2], l3: [p4], ground: [p3]}
goal: {towers: {l2: [p2, p1]}}
)";

TEST(ScenarioYaml, DefaultsFillEveryOptionalField) {
  ScenarioFile s = load(kSimple);
  EXPECT_EQ(s.name, "inline");  // the file's stem
  EXPECT_EQ(s.description, "");
  EXPECT_EQ(s.seed, 1u);
  EXPECT_EQ(s.pallet.at, (std::array<double, 2>{0.5, 0.0}));
  EXPECT_EQ(s.pallet.size, (std::array<double, 2>{0.7, 0.6}));
  EXPECT_EQ(s.landmarks[0].size, (std::array<double, 2>{0.04, 0.04}));
  EXPECT_EQ(s.landmarks[2].size, (std::array<double, 2>{0.05, 0.03}));
  EXPECT_DOUBLE_EQ(s.payloads[0].mass, 0.2);
  EXPECT_DOUBLE_EQ(s.payloads[1].mass, 0.3);
  EXPECT_EQ(s.tasks, "tasks/express_pallet.golog");
  EXPECT_EQ(s.tasks_path, std::string(PEGASO_SOURCE_DIR) + "/scenarios/tasks/express_pallet.golog");
  const ModelSpec& m = s.model;
  EXPECT_DOUBLE_EQ(m.goTo.p, 0.95);
  EXPECT_DOUBLE_EQ(m.grasp.p, 0.90);
  EXPECT_DOUBLE_EQ(m.moveTo.p, 0.90);
  EXPECT_TRUE(m.grasp.per_object.empty());
  EXPECT_DOUBLE_EQ(m.fall_after_grasp, 0.6);
  EXPECT_DOUBLE_EQ(m.shift_after_grasp, 0.1);
  EXPECT_DOUBLE_EQ(m.fall_after_moveTo, 0.4);
  EXPECT_DOUBLE_EQ(m.slip_after_moveTo, 0.2);
  EXPECT_DOUBLE_EQ(m.slip_after_goTo, 0.3);
  EXPECT_EQ(m.preference, "map");
  EXPECT_FALSE(s.injection.has_value());
  EXPECT_EQ(&s.injected(), &s.model);
  EXPECT_DOUBLE_EQ(s.controller.min_safety, 0.0);
  EXPECT_EQ(s.controller.max_tasks, 20);
  EXPECT_EQ(s.controller.max_depth, 12);
  EXPECT_EQ(s.controller.max_traces, 10000);
  EXPECT_EQ(s.controller.observe, "after_task");
  EXPECT_THAT(s.vision.cameras, ElementsAre("top", "side"));
  EXPECT_EQ(s.vision.width, 640);
  EXPECT_EQ(s.vision.height, 480);
  EXPECT_EQ(s.vision.noise.rgb_sigma, 0.0);
  EXPECT_EQ(s.vision.noise.depth_sigma, 0.0);
  EXPECT_DOUBLE_EQ(s.sim.timestep, 0.002);
  EXPECT_EQ(s.sim.gravity, (std::array<double, 3>{0, 0, -9.81}));
}

TEST(ScenarioYaml, ShapesAndSizes) {
  ScenarioFile s = load(kSimple);
  ASSERT_EQ(s.payloads.size(), 4u);
  EXPECT_EQ(s.payloads[0].shape, Shape::kBox);
  EXPECT_EQ(s.payloads[0].size, (std::array<double, 3>{0.025, 0.02, 0.015}));
  EXPECT_EQ(s.payloads[1].shape, Shape::kCylinder);
  EXPECT_EQ(s.payloads[1].size, (std::array<double, 3>{0.02, 0.03, 0}));
  EXPECT_EQ(s.payloads[2].shape, Shape::kSphere);
  EXPECT_EQ(s.payloads[2].size, (std::array<double, 3>{0.02, 0, 0}));
  EXPECT_EQ(s.payloads[3].shape, Shape::kEllipsoid);
}

TEST(ScenarioYaml, ColoursByNameAndByRgb) {
  ScenarioFile s = load(kSimple);
  EXPECT_EQ(s.payloads[0].color, (Rgb{1, 0, 0}));
  EXPECT_EQ(s.payloads[0].color_name, "red");
  EXPECT_EQ(s.payloads[1].color, (Rgb{0.2, 0.4, 0.6}));
  EXPECT_EQ(s.payloads[1].color_name, "");
  EXPECT_EQ(s.payloads[2].color, (Rgb{1, 0.5, 0}));
  EXPECT_EQ(s.payloads[3].color, (Rgb{0, 1, 1}));
}

TEST(ScenarioYaml, EveryColourNameIsKnown) {
  const std::pair<const char*, Rgb> names[] = {
      {"red", {1, 0, 0}},  {"green", {0, 1, 0}},   {"blue", {0, 0, 1}},     {"yellow", {1, 1, 0}},
      {"cyan", {0, 1, 1}}, {"magenta", {1, 0, 1}}, {"orange", {1, 0.5, 0}}, {"white", {1, 1, 1}}};
  for (auto& [name, rgb] : names) {
    std::string text = std::string(R"(
world:
  landmarks: [{name: l1, at: [0.45, 0.0]}, {name: l2, at: [0.45, 0.2]}]
  payloads: [{name: p1, shape: box, size: [0.02, 0.02, 0.02], color: )") +
                       name + R"(}]
initial: {l1: [p1]}
goal: {towers: {l2: [p1]}}
)";
    ScenarioFile s = loadScenarioText(text, kInlineFile);
    EXPECT_EQ(s.payloads[0].color, rgb) << name;
    EXPECT_EQ(s.payloads[0].color_name, name);
  }
}

TEST(ScenarioYaml, InitialTowersInLandmarkOrderAndGround) {
  ScenarioFile s = load(R"(
initial: {l3: [p4], l2: [], l1: [p1, p2], ground: [p3]}
goal: {towers: {l2: [p2, p1]}}
)");
  ASSERT_EQ(s.initial_towers.size(), 2u);  // the empty tower on l2 is dropped
  EXPECT_EQ(s.initial_towers[0], (Tower{"l1", {"p1", "p2"}}));
  EXPECT_EQ(s.initial_towers[1], (Tower{"l3", {"p4"}}));
  EXPECT_THAT(s.initial_ground, ElementsAre("p3"));
  ASSERT_EQ(s.goal_towers.size(), 1u);
  EXPECT_EQ(s.goal_towers[0], (Tower{"l2", {"p2", "p1"}}));
  EXPECT_EQ(s.goal_formula, "");
}

TEST(ScenarioYaml, GoalFormulaIsStoredAsWritten) {
  ScenarioFile s = load(R"(
initial: {l1: [p1, p2], ground: [p3, p4]}
goal: {formula: 'on(p1, l2) & on(p2, p1)'}
)");
  EXPECT_EQ(s.goal_formula, "on(p1, l2) & on(p2, p1)");
  EXPECT_TRUE(s.goal_towers.empty());
}

TEST(ScenarioYaml, PerObjectSuccess) {
  ScenarioFile s = load(std::string(kSimple) + R"(
model:
  success: {goTo: {default: 0.95, l2: 0.8, l0: 0.99, p1: 0.9}, grasp: {default: 0.9, p3: 0.7}, moveTo: 0.85}
)");
  EXPECT_DOUBLE_EQ(s.model.goTo.p, 0.95);
  EXPECT_EQ(s.model.goTo.per_object,
            (std::map<std::string, double>{{"l0", 0.99}, {"l2", 0.8}, {"p1", 0.9}}));
  EXPECT_DOUBLE_EQ(s.model.grasp.p, 0.9);
  EXPECT_EQ(s.model.grasp.per_object, (std::map<std::string, double>{{"p3", 0.7}}));
  EXPECT_DOUBLE_EQ(s.model.moveTo.p, 0.85);
  EXPECT_TRUE(s.model.moveTo.per_object.empty());
}

TEST(ScenarioYaml, ModelKeysLeftOutKeepTheirDefaults) {
  ScenarioFile s = load(std::string(kSimple) + R"(
model:
  success: {grasp: 0.8}
  exogenous: {after_failed_grasp: {fall: 0.5}}
  diagnosis: {preference: paper}
)");
  EXPECT_DOUBLE_EQ(s.model.grasp.p, 0.8);
  EXPECT_DOUBLE_EQ(s.model.goTo.p, 0.95);
  EXPECT_DOUBLE_EQ(s.model.fall_after_grasp, 0.5);
  EXPECT_DOUBLE_EQ(s.model.shift_after_grasp, 0.1);
  EXPECT_EQ(s.model.preference, "paper");
}

TEST(ScenarioYaml, InjectionBlockStartsFromTheModel) {
  ScenarioFile s = load(std::string(kSimple) + R"(
model:
  success: {goTo: 0.9, grasp: {default: 0.8, p2: 0.6}}
  exogenous: {after_failed_goTo: {slip: 0.1}}
injection:
  success: {grasp: 0.5}
)");
  ASSERT_TRUE(s.injection.has_value());
  const ModelSpec& inj = s.injected();
  EXPECT_DOUBLE_EQ(inj.grasp.p, 0.5);
  EXPECT_TRUE(inj.grasp.per_object.empty());
  EXPECT_DOUBLE_EQ(inj.goTo.p, 0.9);
  EXPECT_DOUBLE_EQ(inj.slip_after_goTo, 0.1);
  EXPECT_DOUBLE_EQ(s.model.grasp.per_object.at("p2"), 0.6);
}

TEST(ScenarioYaml, InjectionModelMeansTheBelievedModel) {
  ScenarioFile s = load(std::string(kSimple) + "injection: model\n");
  EXPECT_FALSE(s.injection.has_value());
}

TEST(ScenarioYaml, AbsoluteTaskPathIsKept) {
  std::string tasks = std::string(PEGASO_SOURCE_DIR) + "/scenarios/tasks/express_pallet.golog";
  ScenarioFile s = load(std::string(kSimple) + "tasks: " + tasks + "\n");
  EXPECT_EQ(s.tasks, tasks);
  EXPECT_EQ(s.tasks_path, tasks);
}

TEST(ScenarioYaml, ErrorsNameTheFileGiven) {
  try {
    loadScenarioText("world: 1\n", "some/where.yaml");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "some/where.yaml");
    EXPECT_EQ(e.line(), 1);
    EXPECT_THAT(e.what(), HasSubstr("some/where.yaml:1: missing key \"initial\""));
  }
}

TEST(ScenarioYaml, WithoutANameTheFilesStemNamesItWhenItIsAName) {
  EXPECT_EQ(load(kSimple).name, "inline");
  const std::string text = std::string(kWorld) + kSimple;
  for (const char* stem : {"two words", ".hidden", "caf\xc3\xa9"}) {
    const std::string file =
        std::string(PEGASO_SOURCE_DIR) + "/scenarios/" + stem + ".yaml";  // doc_paths: ignore
    try {
      loadScenarioText(text, file);
      ADD_FAILURE() << stem << " accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), file);
      EXPECT_THAT(e.message(), HasSubstr("is not a scenario name")) << e.what();
      EXPECT_THAT(e.message(), HasSubstr("give the scenario a name")) << e.what();
    }
  }
}

// dump -> load -> dump: the same text and an equal scenario.
void expectRoundTrip(const ScenarioFile& s) {
  std::string once = dumpScenarioYaml(s);
  ScenarioFile again = loadScenarioText(once, s.file);
  EXPECT_EQ(again, s) << once;
  EXPECT_EQ(dumpScenarioYaml(again), once);
}

TEST(ScenarioYaml, ResolvedFormRoundTripsWithEveryFeature) {
  expectRoundTrip(load(R"(
name: every-feature
description: "Colons: quotes \" and # hashes, all kept"
seed: 18446744073709551615
initial: {l1: [p1, p2], ground: [p3, p4]}
goal: {formula: 'on(p1, l2) & !holding(p3)'}
model:
  success: {goTo: {default: 0.95, l0: 0.99}, grasp: {default: 0.9, p3: 0.7}, moveTo: 0.123456789}
  diagnosis: {preference: paper}
injection:
  exogenous: {after_failed_grasp: {fall: 0.3, shift: 0.0}}
controller: {min_safety: 0.25, max_tasks: 3, max_depth: 5, max_traces: 7, observe: after_action}
vision: {cameras: [side], width: 320, height: 240, noise: {rgb_sigma: 2.5, depth_sigma: 0.001}}
sim: {timestep: 0.001, gravity: [0.1, -0.2, -9.80665]}
)"));
}

TEST(ScenarioYaml, ResolvedFormRoundTripsWithDefaults) { expectRoundTrip(load(kSimple)); }

TEST(ScenarioYaml, ShippedScenariosRoundTrip) {
  for (const char* name : {"express_pallet", "express_pallet_mismatch", "single", "large"}) {
    SCOPED_TRACE(name);
    expectRoundTrip(loadScenario(std::string(PEGASO_SOURCE_DIR) + "/scenarios/" + name + ".yaml"));
  }
}

}  // namespace
}  // namespace pegaso
