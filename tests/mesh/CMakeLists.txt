# Mesh import tests: round trips of generated OBJ/STL/glTF files, errors, MuJoCo loading.
file(GLOB WHEELTWIN_MESH_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(test_mesh ${WHEELTWIN_MESH_TESTS})
target_link_libraries(test_mesh PRIVATE wheeltwin_mesh mujoco::mujoco wheeltwin_testing
  GTest::gtest GTest::gtest_main)
target_compile_options(test_mesh PRIVATE ${WHEELTWIN_WARNINGS})
gtest_discover_tests(test_mesh DISCOVERY_MODE PRE_TEST PROPERTIES LABELS mesh)
# the chair asset generator, run by the tests into a temporary folder
target_compile_definitions(test_mesh PRIVATE
  WHEELTWIN_MAKE_CHAIR_ASSETS="$<TARGET_FILE:make_chair_assets>")
add_dependencies(test_mesh make_chair_assets)
