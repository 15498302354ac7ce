# The task language needs the theory alone: no MuJoCo, FCL or Eigen.
pegaso_library(golog reasoning)
