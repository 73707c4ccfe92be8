# Rendering benchmark: a 20 s 1280x720 30 fps video of a synthetic run of the default chair,
# fast and pretty presets; prints wall time and frames per second.
add_executable(bench_render render_bench.cpp)
target_link_libraries(bench_render PRIVATE wheeltwin_render)
target_compile_options(bench_render PRIVATE ${WHEELTWIN_WARNINGS})
target_compile_definitions(bench_render PRIVATE
  WHEELTWIN_DEFAULT_MODEL="${WHEELTWIN_SOURCE_DIR}/models/wheelchair.xml")
