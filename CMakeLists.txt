cmake_minimum_required(VERSION 3.22)
project(pegaso VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# OFF; ON or address: AddressSanitizer and UndefinedBehaviorSanitizer;
# thread: ThreadSanitizer (it cannot be combined with the others).
set(PEGASO_SANITIZE OFF CACHE STRING "Sanitizers: OFF, ON (= address), address or thread")
set_property(CACHE PEGASO_SANITIZE PROPERTY STRINGS OFF ON address thread)
option(PEGASO_WERROR "Treat warnings as errors" OFF)
option(PEGASO_BENCHMARKS "Build the Google Benchmark programs" ON)
option(PEGASO_PRECOMPILE "Precompile the heavy third-party headers" ON)
include(CTest)

add_compile_options(-Wall -Wextra)
if(PEGASO_WERROR)
  add_compile_options(-Werror)
endif()
string(TOLOWER "${PEGASO_SANITIZE}" _sanitize)
if(_sanitize STREQUAL "thread")
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
elseif(_sanitize MATCHES "^(on|address|true|yes|1)$")
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
elseif(NOT _sanitize MATCHES "^(off|false|no|0|)$")
  message(FATAL_ERROR "PEGASO_SANITIZE is '${PEGASO_SANITIZE}': use OFF, ON, address or thread")
endif()

find_package(Threads REQUIRED)
find_package(mujoco 2.2 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc)
find_package(fcl REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
# PNG output: a small encoder instead of OpenCV's image codecs (which load
# GDAL and a hundred more libraries at every start).
pkg_check_modules(SPNG REQUIRED IMPORTED_TARGET spng)
# Clips: VP9 in WebM through FFmpeg's libraries (bench/io/clip.h).
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
# The MC's runs files: lines in zstd frames (bench/mc/zstd_frames.h).
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
# Debian's mujoco target names /usr/include/libqhull_r/, which exists only with
# libqhull-dev; keep the include directories that exist.
get_target_property(_mujoco_includes mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
set(_existing)
foreach(dir ${_mujoco_includes})
  if(EXISTS "${dir}")
    list(APPEND _existing "${dir}")
  endif()
endforeach()
set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_existing}")

# One library per folder from its *.cpp files (main.cpp excepted).
function(pegaso_library name)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  list(FILTER srcs EXCLUDE REGEX "/main\\.cpp$")
  if(srcs)
    add_library(${name} STATIC ${srcs})
    target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
    target_link_libraries(${name} PUBLIC ${ARGN})
  else()
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE ${PROJECT_SOURCE_DIR})
    target_link_libraries(${name} INTERFACE ${ARGN})
  endif()
endfunction()

# Heavy third-party headers, compiled once per target instead of once per
# file (a build on two cores is mostly header parsing otherwise). With them
# precompiled, GCC 12 reports its middle-end string warnings inside
# libstdc++'s inlined copies (false positives, GCC bugs 105545, 105651);
# AddressSanitizer checks bounds for real in the second CI build.
function(pegaso_precompile target)
  if(PEGASO_PRECOMPILE)
    target_precompile_headers(${target} PRIVATE ${ARGN})
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      target_compile_options(${target} PRIVATE -Wno-array-bounds -Wno-stringop-overflow
                                               -Wno-stringop-overread -Wno-restrict)
    endif()
  endif()
endfunction()

add_subdirectory(reasoning)
add_subdirectory(sim)
add_subdirectory(vision)
add_subdirectory(controller)
add_subdirectory(bench)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
option(PEGASO_FUZZ "Build the libFuzzer harnesses of tests/fuzz (clang)" OFF)
if(PEGASO_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
