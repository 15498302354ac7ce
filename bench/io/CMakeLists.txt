# Small I/O helpers: atomic files, PNG, child processes.
pegaso_library(io reasoning PkgConfig::SPNG)
