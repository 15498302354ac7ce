pegaso_library(sim reasoning mujoco::mujoco PkgConfig::OSMESA Eigen3::Eigen)
