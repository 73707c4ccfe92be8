# The flight recorder's cost to the runtime's 200 Hz loop on the simulated chair, without and
# with logging. Run: bench_recorder [seconds per phase] [log directory].
add_executable(bench_recorder bench_recorder.cpp)
target_link_libraries(bench_recorder PRIVATE wheeltwin_runtime)
target_compile_options(bench_recorder PRIVATE ${WHEELTWIN_WARNINGS})
