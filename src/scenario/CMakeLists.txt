# scenario layer: YAML -> validated Scenario
file(GLOB WHEELTWIN_SCENARIO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(wheeltwin_scenario ${WHEELTWIN_SCENARIO_SOURCES})
target_include_directories(wheeltwin_scenario PUBLIC ${WHEELTWIN_SOURCE_DIR}/src)
target_link_libraries(wheeltwin_scenario PUBLIC wheeltwin::controllers yaml-cpp PRIVATE PkgConfig::SODIUM)
target_compile_definitions(wheeltwin_scenario PRIVATE WHEELTWIN_MODEL_DIR="${WHEELTWIN_SOURCE_DIR}/models")
target_compile_options(wheeltwin_scenario PRIVATE ${WHEELTWIN_WARNINGS})
# the sensor model of scenarios that name none (scenario `sensors.model`): ideal or chair
set(WHEELTWIN_DEFAULT_SENSOR_MODEL "chair" CACHE STRING "Sensor model of scenarios that name none: ideal or chair")
set_property(CACHE WHEELTWIN_DEFAULT_SENSOR_MODEL PROPERTY STRINGS ideal chair)
if(NOT WHEELTWIN_DEFAULT_SENSOR_MODEL MATCHES "^(ideal|chair)$")
  message(FATAL_ERROR "WHEELTWIN_DEFAULT_SENSOR_MODEL must be ideal or chair, not '${WHEELTWIN_DEFAULT_SENSOR_MODEL}'")
endif()
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/sensors_loader.cpp PROPERTIES
  COMPILE_DEFINITIONS WHEELTWIN_DEFAULT_SENSOR_MODEL="${WHEELTWIN_DEFAULT_SENSOR_MODEL}")
