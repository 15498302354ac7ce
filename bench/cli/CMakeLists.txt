# The pegaso command line: one file a command.
pegaso_library(cli report physics mc loop scenario monitor golog io reasoning
               nlohmann_json::nlohmann_json CLI11::CLI11 spdlog::spdlog Threads::Threads)
pegaso_precompile(cli <CLI/CLI.hpp> <nlohmann/json.hpp> <opencv2/core.hpp>)

# The shipped task library, which `pegaso generate` copies beside the
# scenarios it writes, is compiled in, so the command never depends on the
# working directory or an installed path.
set(PEGASO_SHIPPED_TASKS ${PROJECT_SOURCE_DIR}/scenarios/tasks/express_pallet.golog)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PEGASO_SHIPPED_TASKS})
file(READ ${PEGASO_SHIPPED_TASKS} PEGASO_SHIPPED_TASKS_TEXT)
configure_file(shipped_tasks.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/shipped_tasks.cpp @ONLY)
target_sources(cli PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/shipped_tasks.cpp)
