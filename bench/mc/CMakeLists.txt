# The Monte Carlo over the closed loop (bench/loop/): any monitor::World,
# built per run by a factory the caller gives (the physics world's from
# bench/physics/); its runs files in zstd frames (libzstd).
pegaso_library(mc loop monitor scenario golog reasoning nlohmann_json::nlohmann_json Threads::Threads
  PkgConfig::ZSTD)
