# simulation layer: chair model, contact models (src/contact), the step loop
file(GLOB WHEELTWIN_SIM_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${WHEELTWIN_SOURCE_DIR}/src/contact/*.cpp)
add_library(wheeltwin_sim ${WHEELTWIN_SIM_SOURCES})
target_include_directories(wheeltwin_sim PUBLIC ${WHEELTWIN_SOURCE_DIR}/src)
target_link_libraries(wheeltwin_sim PUBLIC wheeltwin::controllers wheeltwin_scenario wheeltwin_common mujoco::mujoco)
target_compile_options(wheeltwin_sim PRIVATE ${WHEELTWIN_WARNINGS})
