# run layer: one run of a scenario, its metrics and its output files
file(GLOB WHEELTWIN_RUN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(wheeltwin_run ${WHEELTWIN_RUN_SOURCES})
target_include_directories(wheeltwin_run PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(wheeltwin_run PUBLIC wheeltwin_sim wheeltwin_scenario nlohmann_json::nlohmann_json PRIVATE wheeltwin_common)
target_compile_options(wheeltwin_run PRIVATE ${WHEELTWIN_WARNINGS})
# deployed runs (SIL, HIL) through the chair runtime, faults plugged into its hook
target_link_libraries(wheeltwin_run PUBLIC wheeltwin_deploy wheeltwin_faults)
