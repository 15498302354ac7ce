# The closed loop of a scenario: monitor, settings and the world of a run.
pegaso_library(loop monitor scenario golog reasoning)
