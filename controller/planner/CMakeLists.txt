pegaso_library(planner reasoning sim Eigen3::Eigen mujoco::mujoco fcl)
pegaso_precompile(planner <fcl/fcl.h> <Eigen/Dense>)
