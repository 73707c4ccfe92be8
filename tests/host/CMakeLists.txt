# Tests of wheeltwin-host (CTest label host): its logic in process, and the program as a
# user runs it against wheeltwin-controller and the twin's HIL side (tests/host/host_cases.sh).
file(GLOB WHEELTWIN_HOST_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(test_host ${WHEELTWIN_HOST_TESTS})
target_link_libraries(test_host PRIVATE wheeltwin_host wheeltwin_testing GTest::gtest
  GTest::gtest_main)
target_compile_options(test_host PRIVATE ${WHEELTWIN_WARNINGS})
gtest_discover_tests(test_host DISCOVERY_MODE PRE_TEST PROPERTIES LABELS host TIMEOUT 60)

if(TARGET wheeltwin AND TARGET wheeltwin-controller)
  foreach(case wrong_key_is_reported_as_failed_authentication
      unreachable_chair_is_reported_as_no_link bad_scenario_is_located_by_file_and_line
      host_drives_the_hil_twin_through_e91_and_its_log_replays_open_loop_within_1cm
      host_drives_the_hil_twin_through_e91_and_its_log_replays_closed_loop_within_1cm
      teleop_scripted_keys_drive_the_hil_twin_and_the_deadman_stops_it)
    add_test(NAME host_${case}
      COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/host_cases.sh ${case} $<TARGET_FILE:wheeltwin-host>
              $<TARGET_FILE:wheeltwin> $<TARGET_FILE:wheeltwin-controller> ${WHEELTWIN_SOURCE_DIR}
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(host_${case} PROPERTIES LABELS "host;cli" TIMEOUT 300
      PASS_REGULAR_EXPRESSION "case ${case}: ok")
  endforeach()
  # real time against a controller process (a quiet machine), and over 30 s
  set_tests_properties(host_host_drives_the_hil_twin_through_e91_and_its_log_replays_open_loop_within_1cm
    host_host_drives_the_hil_twin_through_e91_and_its_log_replays_closed_loop_within_1cm
    host_teleop_scripted_keys_drive_the_hil_twin_and_the_deadman_stops_it PROPERTIES LABELS "host;cli;realtime;long")
endif()
