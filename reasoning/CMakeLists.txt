pegaso_library(reasoning)
# The headers only reasoning/ and its tests include, and their sources.
file(GLOB reasoning_internal_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/internal/*.cpp)
target_sources(reasoning PRIVATE ${reasoning_internal_srcs})
