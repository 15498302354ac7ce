#The closed loop needs the task language and the theory alone : no MuJoCo,
#OpenCV or FCL.The physics world plugs in from bench /.
pegaso_library(monitor golog reasoning)
