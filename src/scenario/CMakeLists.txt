# scenario layer: YAML -> validated Scenario
file(GLOB WHEELTWIN_SCENARIO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(wheeltwin_scenario ${WHEELTWIN_SCENARIO_SOURCES})
target_include_directories(wheeltwin_scenario PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(wheeltwin_scenario PUBLIC wheeltwin::controllers wheeltwin_gains wheeltwin_input yaml-cpp PRIVATE PkgConfig::SODIUM)
target_compile_definitions(wheeltwin_scenario PRIVATE WHEELTWIN_MODEL_DIR="${WHEELTWIN_SOURCE_DIR}/models")
target_compile_options(wheeltwin_scenario PRIVATE ${WHEELTWIN_WARNINGS})
