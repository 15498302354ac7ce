find_package(benchmark REQUIRED)
# One Google Benchmark program per *_bench.cpp file.
file(GLOB BENCHMARK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src ${BENCHMARK_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE cli benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE PEGASO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
