add_executable(test_sim test_no_slip_agreement.cpp test_step_loop.cpp test_derived_platform.cpp
  test_sensor_models.cpp
  test_collisions.cpp
  test_ekf_twin.cpp test_estimation_metrics.cpp
  test_streamed_run.cpp test_mujoco_handlers.cpp)
target_link_libraries(test_sim PRIVATE wheeltwin_run wheeltwin_testing GTest::gtest_main)
target_compile_definitions(test_sim PRIVATE WHEELTWIN_SOURCE_DIR="${WHEELTWIN_SOURCE_DIR}")
target_compile_options(test_sim PRIVATE ${WHEELTWIN_WARNINGS})
gtest_discover_tests(test_sim DISCOVERY_MODE PRE_TEST PROPERTIES LABELS sim)
