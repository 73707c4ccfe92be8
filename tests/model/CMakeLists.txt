# tests of models/wheelchair.xml through the plain MuJoCo C API
file(GLOB WHEELTWIN_MODEL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(test_model ${WHEELTWIN_MODEL_TESTS})
# the controller library (Eigen only) for its static load split against the contact solve
target_link_libraries(test_model PRIVATE mujoco::mujoco wheeltwin_controllers wheeltwin_testing
  GTest::gtest_main)
target_compile_options(test_model PRIVATE ${WHEELTWIN_WARNINGS})
target_compile_definitions(test_model PRIVATE WHEELTWIN_MODEL_DIR="${WHEELTWIN_SOURCE_DIR}/models")
gtest_discover_tests(test_model DISCOVERY_MODE PRE_TEST PROPERTIES LABELS model)
