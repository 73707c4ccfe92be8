# deploy layer: the twin as the chair's I/O, and the scenario loop through the chair runtime,
# in process (SIL) or as a separate wheeltwin-controller over the link (HIL)
file(GLOB WHEELTWIN_DEPLOY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(wheeltwin_deploy ${WHEELTWIN_DEPLOY_SOURCES})
target_include_directories(wheeltwin_deploy PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(wheeltwin_deploy PUBLIC wheeltwin_sim wheeltwin_runtime wheeltwin_scenario wheeltwin_host wheeltwin_common)
target_compile_definitions(wheeltwin_deploy PRIVATE
  WHEELTWIN_CONFIG_DIR="${WHEELTWIN_SOURCE_DIR}/chair/config"
  WHEELTWIN_CONTROLLER_BUILD_PATH="$<TARGET_FILE:wheeltwin-controller>")
target_compile_options(wheeltwin_deploy PRIVATE ${WHEELTWIN_WARNINGS})
