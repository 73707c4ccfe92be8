# tune layer: tuning files, reproducible NLopt runs, usable best gains
add_executable(test_tune test_tune.cpp)
target_link_libraries(test_tune PRIVATE wheeltwin_tune wheeltwin_testing GTest::gtest_main)
target_include_directories(test_tune PRIVATE ${WHEELTWIN_SOURCE_DIR}/tests/batch)
target_compile_options(test_tune PRIVATE ${WHEELTWIN_WARNINGS})
gtest_discover_tests(test_tune DISCOVERY_MODE PRE_TEST PROPERTIES LABELS tune)
