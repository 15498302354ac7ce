# OSMesa is opened when the first Renderer starts (osmesa.h): headers only here.
pegaso_library(sim reasoning mujoco::mujoco Eigen3::Eigen ${CMAKE_DL_LIBS})
target_include_directories(sim PRIVATE ${OSMESA_INCLUDE_DIRS})

# assets/arm.xml is compiled into the library, so a model never depends on
# the working directory or an installed asset path.
set(PEGASO_ARM_XML ${PROJECT_SOURCE_DIR}/assets/arm.xml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PEGASO_ARM_XML})
file(READ ${PEGASO_ARM_XML} PEGASO_ARM_XML_TEXT)
configure_file(arm_xml.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/arm_xml.cpp @ONLY)
target_sources(sim PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/arm_xml.cpp)
