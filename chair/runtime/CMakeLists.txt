# The flight-log format, writer and reader: standard library and threads only, so that the
# runtime, its tools and the twin all link the same code (docs/log-format.md).
add_library(wheeltwin_flightlog STATIC log_format.cpp log_reader.cpp log_summary.cpp log_writer.cpp)
target_include_directories(wheeltwin_flightlog PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
find_package(Threads REQUIRED)
target_link_libraries(wheeltwin_flightlog PUBLIC Threads::Threads)
target_compile_options(wheeltwin_flightlog PRIVATE ${WHEELTWIN_WARNINGS})
set_target_properties(wheeltwin_flightlog PROPERTIES POSITION_INDEPENDENT_CODE ON)

# the build id written into flight logs: version and commit when CMake configured
execute_process(COMMAND git -C ${WHEELTWIN_SOURCE_DIR} rev-parse --short=12 HEAD
  OUTPUT_VARIABLE WHEELTWIN_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
execute_process(COMMAND git -C ${WHEELTWIN_SOURCE_DIR} status --porcelain --untracked-files=no
  OUTPUT_VARIABLE WHEELTWIN_GIT_DIRTY OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
set(WHEELTWIN_BUILD_ID "${PROJECT_VERSION}")
if(WHEELTWIN_GIT_COMMIT)
  string(APPEND WHEELTWIN_BUILD_ID "+g${WHEELTWIN_GIT_COMMIT}")
  if(WHEELTWIN_GIT_DIRTY)
    string(APPEND WHEELTWIN_BUILD_ID ".dirty")
  endif()
endif()

# The chair's runtime: a static library (loop, hardware abstraction, safety supervisor,
# link) and the executable wheeltwin-controller. Links the controller library, libsodium,
# yaml-cpp and the input layer (files, strict YAML) only: never MuJoCo nor a twin layer.
add_library(wheeltwin_runtime STATIC
  chair_controller.cpp
  command_link.cpp
  host_inputs.cpp
  reference_buffer.cpp
  flight_recorder.cpp
  frame.cpp
  link_endpoint.cpp
  link_hardware.cpp
  link_key.cpp
  link_session.cpp
  local_reset.cpp
  motor_model.cpp
  motor_thermal.cpp
  payloads.cpp
  realtime_loop.cpp
  runtime_config.cpp
  safety_supervisor.cpp
  sensor_monitor.cpp
  simulated_hardware.cpp
  strict_number.cpp)
target_include_directories(wheeltwin_runtime PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(wheeltwin_runtime PUBLIC wheeltwin::controllers
  wheeltwin_flightlog wheeltwin_input PkgConfig::SODIUM PRIVATE wheeltwin_gains yaml-cpp)
set_source_files_properties(flight_recorder.cpp PROPERTIES
  COMPILE_DEFINITIONS "WHEELTWIN_BUILD_ID=\"${WHEELTWIN_BUILD_ID}\"")
target_link_libraries(wheeltwin_runtime PUBLIC Threads::Threads)
target_compile_options(wheeltwin_runtime PRIVATE ${WHEELTWIN_WARNINGS})
set_target_properties(wheeltwin_runtime PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_executable(wheeltwin-controller main.cpp)
target_link_libraries(wheeltwin-controller PRIVATE wheeltwin_runtime)
target_compile_options(wheeltwin-controller PRIVATE ${WHEELTWIN_WARNINGS})
# --version: the build (version and commit at configure time, build type, processor)
target_compile_definitions(wheeltwin-controller PRIVATE
  WHEELTWIN_VERSION="${PROJECT_VERSION}"
  WHEELTWIN_BUILD="${WHEELTWIN_BUILD_ID} ${CMAKE_BUILD_TYPE} ${CMAKE_SYSTEM_PROCESSOR}")

# install and .deb packaging (amd64 here; arm64 with scripts/package_debs.sh)
install(TARGETS wheeltwin-controller RUNTIME DESTINATION bin COMPONENT runtime)
install(FILES ${WHEELTWIN_SOURCE_DIR}/chair/config/chair.yaml DESTINATION share/wheeltwin
  COMPONENT runtime)
# the systemd unit (/usr/lib/systemd/system) and the deployment guide and link specification
install(FILES ${WHEELTWIN_SOURCE_DIR}/packaging/wheeltwin-controller.service
  DESTINATION lib/systemd/system COMPONENT runtime)
install(FILES ${WHEELTWIN_SOURCE_DIR}/docs/deploy.md ${WHEELTWIN_SOURCE_DIR}/docs/link-protocol.md
  DESTINATION share/doc/wheeltwin-controller COMPONENT runtime)
include(${WHEELTWIN_SOURCE_DIR}/cmake/packaging.cmake)
