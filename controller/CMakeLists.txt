pegaso_library(controller reasoning Eigen3::Eigen)
