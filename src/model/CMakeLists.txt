# model layer: the MJCF chair loaded into MuJoCo (body, joint and geom ids, plant changes, the
# platform parameters derived from it) and the chassis state read from mjData; below contact
# and sim, which both use it
file(GLOB WHEELTWIN_MODEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(wheeltwin_model ${WHEELTWIN_MODEL_SOURCES})
target_include_directories(wheeltwin_model PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(wheeltwin_model PUBLIC wheeltwin::controllers mujoco::mujoco PRIVATE wheeltwin_input)
target_compile_options(wheeltwin_model PRIVATE ${WHEELTWIN_WARNINGS})
