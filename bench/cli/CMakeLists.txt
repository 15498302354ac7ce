# The pegaso command line: one file a command.
pegaso_library(cli report physics mc loop scenario monitor golog io reasoning
               nlohmann_json::nlohmann_json CLI11::CLI11 spdlog::spdlog Threads::Threads)
pegaso_precompile(cli <CLI/CLI.hpp> <nlohmann/json.hpp> <opencv2/core.hpp>)
