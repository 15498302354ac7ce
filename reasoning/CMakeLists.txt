pegaso_library(reasoning)
