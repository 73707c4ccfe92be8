# simulation layer: the chair's sensors, the step loop with its contact model, collisions
file(GLOB WHEELTWIN_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(wheeltwin_sim ${WHEELTWIN_SIM_SOURCES})
target_include_directories(wheeltwin_sim PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(wheeltwin_sim PUBLIC wheeltwin::controllers wheeltwin_scenario wheeltwin_model
  wheeltwin_contact wheeltwin_common mujoco::mujoco)
target_compile_options(wheeltwin_sim PRIVATE ${WHEELTWIN_WARNINGS})
