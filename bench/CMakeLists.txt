add_subdirectory(scenario)
add_subdirectory(mc)

pegaso_library(bench scenario mc reasoning sim vision golog planner monitor
               nlohmann_json::nlohmann_json CLI11::CLI11 spdlog::spdlog PkgConfig::SPNG Threads::Threads)
pegaso_precompile(bench <CLI/CLI.hpp> <nlohmann/json.hpp> <fcl/fcl.h> <Eigen/Dense>
                  <opencv2/core.hpp>)

add_executable(pegaso main.cpp)
target_link_libraries(pegaso PRIVATE bench)

if(PEGASO_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
