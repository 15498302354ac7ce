# Scenario files: load, validate, dump resolved; states as JSON. No MuJoCo.
pegaso_library(scenario reasoning golog yaml-cpp nlohmann_json::nlohmann_json)
pegaso_precompile(scenario <nlohmann/json.hpp> <yaml-cpp/yaml.h>)
