# The pages and JSON of run, mc and sweep; gnuplot's plots.
pegaso_library(report mc scenario monitor golog io reasoning nlohmann_json::nlohmann_json)
pegaso_precompile(report <nlohmann/json.hpp>)
