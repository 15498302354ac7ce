# The physics world behind the controller's World seam: MuJoCo, the planner
# and vision together.
pegaso_library(physics loop monitor scenario sim vision planner io reasoning Threads::Threads)
pegaso_precompile(physics <fcl/fcl.h> <Eigen/Dense> <opencv2/core.hpp> <nlohmann/json.hpp>)
