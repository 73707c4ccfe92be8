add_executable(test_scenario test_scenario_validation.cpp test_number_rules.cpp
  test_setup_error.cpp test_strict_inputs.cpp test_schema_types.cpp)
target_link_libraries(test_scenario PRIVATE wheeltwin_scenario wheeltwin_testing GTest::gtest_main)
target_compile_definitions(test_scenario PRIVATE WHEELTWIN_SOURCE_DIR="${WHEELTWIN_SOURCE_DIR}")
target_compile_options(test_scenario PRIVATE ${WHEELTWIN_WARNINGS})
gtest_discover_tests(test_scenario DISCOVERY_MODE PRE_TEST PROPERTIES LABELS scenario)
