// Sensor model files (docs/scenario-format.md, "Sensor model files"): the
// rates of reasoning/sensor_model.h as YAML, read with every value checked
// at its line, and written back so that they load to the same model.
#pragma once

#include <filesystem>
#include <string>

#include "reasoning/sensor_model.h"

namespace pegaso {

// The percept kinds as a sensor file names them, in the file's order.
struct SensorKindName {
  const char* name;
  PerceptKind kind;
};
inline constexpr SensorKindName kSensorKinds[] = {{"isOn", PerceptKind::kIsOn},
                                                  {"isClear", PerceptKind::kIsClear},
                                                  {"isHolding", PerceptKind::kIsHolding},
                                                  {"isEEAt", PerceptKind::kIsEEAt}};

// Loads and validates; throws InputError("message", file, line).
SensorModel loadSensorModel(const std::filesystem::path& file);
// The same from `yaml`, as if it were the content of `file` (not read).
SensorModel loadSensorModelText(const std::string& yaml, const std::filesystem::path& file);

// The model as a sensor file: `comment` (each line written after "# "), then
// every key, numbers in their shortest exact form.
std::string dumpSensorModelYaml(const SensorModel& m, const std::string& comment = "");

}  // namespace pegaso
