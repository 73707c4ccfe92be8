# Rendering tests: frames, videos (ffprobe), PNG sequences and gnuplot figures.
file(GLOB WHEELTWIN_RENDER_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(test_render ${WHEELTWIN_RENDER_TESTS})
# white-box tests of the renderer's private parts (the HUD, the scene decor)
target_include_directories(test_render PRIVATE ${WHEELTWIN_SOURCE_DIR}/src/render)
target_link_libraries(test_render PRIVATE wheeltwin_render wheeltwin_batch wheeltwin_sim wheeltwin_scenario nlohmann_json::nlohmann_json wheeltwin_testing GTest::gtest
  GTest::gtest_main)
target_compile_options(test_render PRIVATE ${WHEELTWIN_WARNINGS})
target_compile_definitions(test_render PRIVATE WHEELTWIN_SOURCE_DIR="${WHEELTWIN_SOURCE_DIR}")
gtest_discover_tests(test_render DISCOVERY_MODE PRE_TEST PROPERTIES LABELS render)
