# contact layer: the tyre models MuJoCo's step calls (LuGre, relaxation, native friction), the
# road map of patches, and the factory that picks one from the scenario's road
file(GLOB WHEELTWIN_CONTACT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(wheeltwin_contact ${WHEELTWIN_CONTACT_SOURCES})
target_include_directories(wheeltwin_contact PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(wheeltwin_contact PUBLIC wheeltwin_model wheeltwin_scenario mujoco::mujoco
  PRIVATE wheeltwin_input)
target_compile_options(wheeltwin_contact PRIVATE ${WHEELTWIN_WARNINGS})
