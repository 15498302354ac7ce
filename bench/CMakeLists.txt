pegaso_library(bench reasoning sim vision controller yaml-cpp nlohmann_json::nlohmann_json
               CLI11::CLI11 spdlog::spdlog Threads::Threads)
target_compile_definitions(bench PUBLIC PEGASO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
pegaso_precompile(bench <CLI/CLI.hpp> <nlohmann/json.hpp> <yaml-cpp/yaml.h> <fcl/fcl.h> <Eigen/Dense>
                  <opencv2/core.hpp>)

add_executable(pegaso main.cpp)
target_link_libraries(pegaso PRIVATE bench)

if(PEGASO_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
