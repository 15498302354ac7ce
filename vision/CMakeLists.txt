pegaso_library(vision reasoning ${OpenCV_LIBS})
pegaso_precompile(vision <opencv2/core.hpp> <opencv2/imgproc.hpp>)
