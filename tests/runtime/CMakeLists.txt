# Tests of the chair's runtime (CTest label runtime). The sizes of the randomised suites
# come from WHEELTWIN_RUNTIME_SCALE (default 1: the sizes the issue asks for). The timing
# tests under realtime/ carry the label realtime instead, left out of the default suite
# (they need a quiet machine): `ctest -L realtime` runs them.
file(GLOB WHEELTWIN_RUNTIME_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(test_runtime ${WHEELTWIN_RUNTIME_TESTS})
target_link_libraries(test_runtime PRIVATE wheeltwin_runtime wheeltwin_testing GTest::gtest
  GTest::gtest_main)
target_compile_options(test_runtime PRIVATE ${WHEELTWIN_WARNINGS})
target_compile_definitions(test_runtime PRIVATE
  WHEELTWIN_CONFIG_DIR="${WHEELTWIN_SOURCE_DIR}/config")
gtest_discover_tests(test_runtime DISCOVERY_MODE PRE_TEST PROPERTIES LABELS runtime TIMEOUT 120)

file(GLOB WHEELTWIN_RUNTIME_RT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/realtime/*.cpp)
add_executable(test_runtime_realtime ${WHEELTWIN_RUNTIME_RT_TESTS})
target_link_libraries(test_runtime_realtime PRIVATE wheeltwin_runtime wheeltwin_testing
  GTest::gtest GTest::gtest_main)
target_compile_options(test_runtime_realtime PRIVATE ${WHEELTWIN_WARNINGS})
gtest_discover_tests(test_runtime_realtime DISCOVERY_MODE PRE_TEST
  PROPERTIES LABELS realtime TIMEOUT 60)
