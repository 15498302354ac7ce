pegaso_library(vision reasoning ${OpenCV_LIBS})
