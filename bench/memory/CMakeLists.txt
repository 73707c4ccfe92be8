# Memory benchmark: peak RSS of `wheeltwin run` (and of rendering its result) against the
# simulated duration, 60, 600 and 3600 s at the 100 Hz log.
if(TARGET wheeltwin)
  add_executable(bench_run_memory bench_run_memory.cpp)
  target_compile_definitions(bench_run_memory PRIVATE
    WHEELTWIN_SOURCE_DIR="${WHEELTWIN_SOURCE_DIR}" WHEELTWIN_BIN="$<TARGET_FILE:wheeltwin>")
  target_compile_options(bench_run_memory PRIVATE ${WHEELTWIN_WARNINGS})
  add_dependencies(bench_run_memory wheeltwin)
endif()
