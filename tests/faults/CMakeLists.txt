# fault injection (CTest label faults): each kind on synthetic periods, the composed hook
# (determinism, no allocation), the `faults:` loader's located errors
add_executable(test_faults test_sensor_faults.cpp test_command_and_local_faults.cpp
  test_fault_loader.cpp)
target_link_libraries(test_faults PRIVATE wheeltwin_faults wheeltwin_testing GTest::gtest_main)
target_compile_options(test_faults PRIVATE ${WHEELTWIN_WARNINGS})
gtest_discover_tests(test_faults DISCOVERY_MODE PRE_TEST PROPERTIES LABELS faults)

# end to end through the chair runtime (SIL): the scenarios of scenarios/faults/
if(TARGET wheeltwin_run)
  add_executable(test_fault_scenarios test_fault_scenarios.cpp sil_harness.cpp)
  target_link_libraries(test_fault_scenarios PRIVATE wheeltwin_batch wheeltwin_faults
    wheeltwin_testing GTest::gtest_main)
  target_compile_definitions(test_fault_scenarios PRIVATE
    WHEELTWIN_SOURCE_DIR="${WHEELTWIN_SOURCE_DIR}")
  target_compile_options(test_fault_scenarios PRIVATE ${WHEELTWIN_WARNINGS})
  gtest_discover_tests(test_fault_scenarios DISCOVERY_MODE PRE_TEST
    PROPERTIES LABELS faults TIMEOUT 300)

  # the command-loss Monte Carlo: 20 samples by default, the 1000-sample distribution long
  foreach(study IN ITEMS batch distribution)
    add_executable(test_command_loss_${study} test_command_loss_batch.cpp sil_harness.cpp)
    target_link_libraries(test_command_loss_${study} PRIVATE wheeltwin_batch wheeltwin_faults
      wheeltwin_testing GTest::gtest_main)
    target_compile_definitions(test_command_loss_${study} PRIVATE
      WHEELTWIN_SOURCE_DIR="${WHEELTWIN_SOURCE_DIR}")
    target_compile_options(test_command_loss_${study} PRIVATE ${WHEELTWIN_WARNINGS})
  endforeach()
  target_compile_definitions(test_command_loss_distribution PRIVATE WHEELTWIN_FAULT_DISTRIBUTION)
  gtest_discover_tests(test_command_loss_batch DISCOVERY_MODE PRE_TEST
    PROPERTIES LABELS faults TIMEOUT 600)
  gtest_discover_tests(test_command_loss_distribution DISCOVERY_MODE PRE_TEST
    PROPERTIES LABELS long TIMEOUT 7200)
endif()
