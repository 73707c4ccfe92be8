# fault injection for the deployed twin (SIL, HIL): the hook of src/deploy/fault_hook.hpp
# built from a scenario's `faults:` list
file(GLOB WHEELTWIN_FAULTS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(wheeltwin_faults ${WHEELTWIN_FAULTS_SOURCES})
target_include_directories(wheeltwin_faults PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(wheeltwin_faults PUBLIC wheeltwin_scenario wheeltwin_runtime wheeltwin_deploy PRIVATE wheeltwin_common)
target_compile_options(wheeltwin_faults PRIVATE ${WHEELTWIN_WARNINGS})
