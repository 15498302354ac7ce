# bench/ in rooms, each a library of its own (bench/README.md); the arrows
# between them point down the list.
add_subdirectory(io)
add_subdirectory(scenario)
add_subdirectory(loop)
add_subdirectory(mc)
add_subdirectory(physics)
add_subdirectory(report)
add_subdirectory(cli)

add_executable(pegaso cli/main.cpp)
target_link_libraries(pegaso PRIVATE cli)

if(PEGASO_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
