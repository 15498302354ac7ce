# The Monte Carlo over the closed loop: any controller::World, built per run
# by a factory the caller gives (the physics world plugs in from bench/).
pegaso_library(mc loop monitor scenario golog reasoning nlohmann_json::nlohmann_json Threads::Threads)
