# The chair's runtime: a static library (loop, hardware abstraction, safety supervisor,
# link) and the executable wheeltwin-controller. Links the controller library, libsodium,
# yaml-cpp and the input layer (files, strict YAML) only: never MuJoCo nor a twin layer.
add_library(wheeltwin_runtime STATIC
  chair_controller.cpp
  command_link.cpp
  frame.cpp
  link_endpoint.cpp
  link_hardware.cpp
  link_key.cpp
  link_session.cpp
  motor_model.cpp
  motor_thermal.cpp
  payloads.cpp
  realtime_loop.cpp
  runtime_config.cpp
  safety_supervisor.cpp
  sensor_monitor.cpp
  simulated_hardware.cpp)
target_include_directories(wheeltwin_runtime PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(wheeltwin_runtime PUBLIC wheeltwin::controllers PkgConfig::SODIUM
  PRIVATE wheeltwin_input yaml-cpp)
find_package(Threads REQUIRED)
target_link_libraries(wheeltwin_runtime PUBLIC Threads::Threads)
target_compile_options(wheeltwin_runtime PRIVATE ${WHEELTWIN_WARNINGS})
set_target_properties(wheeltwin_runtime PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_executable(wheeltwin-controller main.cpp)
target_link_libraries(wheeltwin-controller PRIVATE wheeltwin_runtime)
target_compile_options(wheeltwin-controller PRIVATE ${WHEELTWIN_WARNINGS})

# install and .deb packaging (amd64 here; arm64 with scripts/package_debs.sh)
install(TARGETS wheeltwin-controller RUNTIME DESTINATION bin COMPONENT runtime)
install(FILES ${WHEELTWIN_SOURCE_DIR}/config/chair.yaml DESTINATION share/wheeltwin
  COMPONENT runtime)
include(${WHEELTWIN_SOURCE_DIR}/cmake/packaging.cmake)
