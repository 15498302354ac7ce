# Small I/O helpers: atomic files, PNG, WebM clips, child processes.
pegaso_library(io reasoning PkgConfig::SPNG PkgConfig::FFMPEG)
