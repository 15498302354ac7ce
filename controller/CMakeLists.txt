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

pegaso_library(controller reasoning Eigen3::Eigen mujoco::mujoco fcl)
pegaso_precompile(controller <fcl/fcl.h> <Eigen/Dense>)
