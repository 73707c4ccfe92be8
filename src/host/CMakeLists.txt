# host layer: wheeltwin-host, the program that drives a chair over the authenticated link from
# a scenario's reference or from the keyboard. The host's side of the chair's software: it
# links the runtime (link, payloads, flight-log writer) and the scenario layer (YAML), never
# MuJoCo nor a twin layer; the twin's deployed loop streams references through its
# ReferenceStream.
add_library(wheeltwin_host STATIC host_link.cpp host_log.cpp reference_stream.cpp
  scenario_plan.cpp teleop.cpp)
target_include_directories(wheeltwin_host PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(wheeltwin_host PUBLIC wheeltwin_runtime wheeltwin_scenario)
target_compile_options(wheeltwin_host PRIVATE ${WHEELTWIN_WARNINGS})

add_executable(wheeltwin-host main.cpp)
target_link_libraries(wheeltwin-host PRIVATE wheeltwin_host PkgConfig::SODIUM)
target_compile_options(wheeltwin-host PRIVATE ${WHEELTWIN_WARNINGS})
install(TARGETS wheeltwin-host RUNTIME DESTINATION bin COMPONENT host)
