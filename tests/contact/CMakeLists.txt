# contact layer: tyre models inside MuJoCo's step, against independent computations
file(GLOB WHEELTWIN_CONTACT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(test_contact ${WHEELTWIN_CONTACT_TESTS})
target_link_libraries(test_contact PRIVATE wheeltwin_sim wheeltwin_scenario wheeltwin_testing
  GTest::gtest_main)
target_compile_options(test_contact PRIVATE ${WHEELTWIN_WARNINGS})
target_compile_definitions(test_contact PRIVATE
  WHEELTWIN_TEST_MODEL="${WHEELTWIN_SOURCE_DIR}/models/wheelchair.xml"
  WHEELTWIN_SOURCE_ROOT="${WHEELTWIN_SOURCE_DIR}")
gtest_discover_tests(test_contact DISCOVERY_MODE PRE_TEST PROPERTIES LABELS contact)
