// Sensor model files (bench/scenario/sensor_yaml.h) and the scenario keys
// that name them: a file loads to the rates it writes, its dump loads back
// to the same model, each bad file under tests/bench/scenario/data/sensor/
// is one message naming the file and its line, and vision.sensor_model and
// the controller's looks parse, round-trip and default as documented.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>

#include "bench/scenario/sensor_yaml.h"
#include "bench/scenario/yaml.h"
#include "reasoning/error.h"

namespace pegaso {
namespace {

using ::testing::HasSubstr;

const std::string kData = std::string(PEGASO_SOURCE_DIR) + "/tests/bench/scenario/data/";

std::string sensorFile(const std::string& name) { return kData + "sensor/" + name + ".yaml"; }

const SensorRates& ratesOf(const SensorModel& m, PerceptKind k, int bin) {
  return m.rates[static_cast<int>(k)][bin];
}

TEST(SensorModelFile, LoadsEveryRateAndCount) {
  const SensorModel m = loadSensorModel(sensorFile("good"));
  EXPECT_EQ(m.bin_edges, (std::vector<double>{0.6, 1.0}));
  EXPECT_EQ(ratesOf(m, PerceptKind::kIsOn, 1), (SensorRates{0.99, 0.001, 800, 9000}));
  // Counts left out are 0.
  EXPECT_EQ(ratesOf(m, PerceptKind::kIsClear, 0), (SensorRates{0.8, 0.1, 0, 0}));
  EXPECT_EQ(ratesOf(m, PerceptKind::kIsHolding, 1), (SensorRates{0.95, 0.003, 30, 600}));
  EXPECT_EQ(ratesOf(m, PerceptKind::kIsEEAt, 0), (SensorRates{0.7, 0.2, 3, 10}));
  EXPECT_FALSE(m.isExact());
}

TEST(SensorModelFile, DumpLoadsBackToTheSameModel) {
  SensorModel m = loadSensorModel(sensorFile("good"));
  m.rates[0][0].says_true_if_true = 1.0 / 3;  // shortest exact form round-trips
  const std::string text = dumpSensorModelYaml(m, "two lines\nof comment");
  EXPECT_EQ(text.rfind("# two lines\n# of comment\nbins: ", 0), 0u) << text;
  EXPECT_EQ(loadSensorModelText(text, "dumped.yaml"), m);
  EXPECT_EQ(loadSensorModelText(dumpSensorModelYaml(SensorModel::exact()), "exact.yaml"),
            SensorModel::exact());
}

struct BadSensor {
  const char* file;
  int line;
  std::vector<std::string> words;
};

void PrintTo(const BadSensor& b, std::ostream* os) { *os << b.file; }

const BadSensor kBadSensors[] = {
    {"missing_bins", 3, {"missing key \"bins\""}},
    {"rate_range", 8, {"isClear[1].says_true_if_false", "1.5", "outside [0, 1]"}},
    {"entries_count", 9, {"isHolding", "expected 2 entries, one per bin, got 1"}},
    {"bins_not_ascending", 2, {"bins[1]", "ascend", "0.4 is not above 0.6"}},
    {"last_edge", 2, {"bins[1]", "last bin edge is 1", "0.9"}},
    {"count_negative", 13, {"isEEAt[0].count_true", "whole number >= 0", "\"-3\""}},
    {"unknown_key", 7, {"unknown key \"says_false_if_false\"", "isClear[0]"}},
    {"rate_quoted", 7, {"isClear[0].says_true_if_true", "expected a number", "\"0.8\""}},
    {"empty", 1, {"empty", "a sensor model needs bins"}},
};

class SensorModelBadFile : public ::testing::TestWithParam<BadSensor> {};

TEST_P(SensorModelBadFile, RejectsWithFileLineAndReason) {
  const BadSensor& b = GetParam();
  const std::string file = sensorFile(b.file);
  try {
    loadSensorModel(file);
    ADD_FAILURE() << b.file << " was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), file);
    EXPECT_EQ(e.line(), b.line) << e.what();
    EXPECT_THAT(e.what(), HasSubstr(file + ":" + std::to_string(b.line) + ": "));
    for (const auto& w : b.words) EXPECT_THAT(e.message(), HasSubstr(w));
  }
}

INSTANTIATE_TEST_SUITE_P(Files, SensorModelBadFile, ::testing::ValuesIn(kBadSensors),
                         [](const auto& info) { return std::string(info.param.file); });

TEST(SensorModelBadFile, EveryBadFileHasItsCase) {
  std::set<std::string> cases;
  for (const BadSensor& b : kBadSensors) cases.insert(b.file);
  for (auto& e : std::filesystem::directory_iterator(kData + "sensor"))
    if (e.path().stem() != "good") {
      EXPECT_TRUE(cases.count(e.path().stem().string())) << e.path();
    }
}

// A scenario of tests/bench/scenario/data/ given as text, with `controller`
// and `vision` blocks of its own.
ScenarioFile scenarioWith(const std::string& blocks) {
  return loadScenarioText(R"(
world:
  landmarks: [{name: l1, at: [0.45, -0.1]}, {name: l2, at: [0.45, 0.1]}]
  payloads: [{name: p1, shape: box, size: [0.025, 0.025, 0.025], color: red}]
initial: {l1: [p1]}
goal: {towers: {l2: [p1]}}
tasks: ../../../../scenarios/tasks/express_pallet.golog
)" + blocks,
                          kData + "inline.yaml");  // doc_paths: ignore
}

TEST(SensorModelScenario, NoneIsTheExactModelAndOneLook) {
  const ScenarioFile s = scenarioWith("");
  EXPECT_EQ(s.vision.sensor_model_file, "");
  EXPECT_EQ(s.vision.sensor_model, SensorModel::exact());
  EXPECT_EQ(s.controller.look_again_below, 0);
  EXPECT_EQ(s.controller.max_looks, 1);
  EXPECT_EQ(dumpScenarioYaml(s).find("sensor_model"), std::string::npos);
}

TEST(SensorModelScenario, LoadsTheFileBesideTheScenarioAndRoundTrips) {
  const ScenarioFile s = scenarioWith(
      "vision: {sensor_model: sensor/good.yaml}\n"
      "controller: {look_again_below: 0.9, max_looks: 3}\n");
  EXPECT_EQ(s.vision.sensor_model_file, "sensor/good.yaml");
  EXPECT_EQ(s.vision.sensor_model, loadSensorModel(sensorFile("good")));
  EXPECT_EQ(s.controller.look_again_below, 0.9);
  EXPECT_EQ(s.controller.max_looks, 3);
  const std::string dumped = dumpScenarioYaml(s);
  EXPECT_THAT(dumped, HasSubstr("sensor_model: sensor/good.yaml"));
  EXPECT_EQ(loadScenarioText(dumped, kData + "inline.yaml"), s);  // doc_paths: ignore
}

TEST(SensorModelScenario, ABadSensorFileIsReportedAtItsOwnLine) {
  try {
    scenarioWith("vision: {sensor_model: sensor/rate_range.yaml}\n");
    ADD_FAILURE() << "a bad sensor model was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), sensorFile("rate_range"));
    EXPECT_EQ(e.line(), 8) << e.what();
  }
}

TEST(SensorModelScenario, AnEmptyPathIsRejected) {
  try {
    scenarioWith("vision: {sensor_model: \"\"}\n");
    ADD_FAILURE() << "an empty sensor_model was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), kData + "inline.yaml");  // doc_paths: ignore
    EXPECT_EQ(e.line(), 8) << e.what();
    EXPECT_THAT(e.message(), HasSubstr("vision.sensor_model: must not be empty"));
  }
}

}  // namespace
}  // namespace pegaso
