# libFuzzer harnesses (clang only) with AddressSanitizer and
# UndefinedBehaviorSanitizer; tests/fuzz/run.sh builds and runs them.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "PEGASO_FUZZ needs clang (libFuzzer): configure with CXX=clang++-14")
endif()

set(_sanitize address,undefined)
set(_instrument -fsanitize=fuzzer-no-link,${_sanitize} -fno-sanitize-recover=all
                -fno-omit-frame-pointer)
# The libraries the harnesses reach, instrumented for coverage and checked.
foreach(lib reasoning golog scenario)
  target_compile_options(${lib} PRIVATE ${_instrument})
endforeach()

# One harness per fuzz_<name>.cpp.
file(GLOB _harnesses CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(src ${_harnesses})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE scenario golog reasoning)
  target_compile_options(${name} PRIVATE ${_instrument})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,${_sanitize})
  target_compile_definitions(${name} PRIVATE PEGASO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
