# Step time of every controller law (ControlLoop::step), printed as a table. Needs the target
# wheeltwin::controllers (add_subdirectory(controllers) first). Run: bench_controllers [steps].
add_executable(bench_controllers step_times.cpp)
target_link_libraries(bench_controllers PRIVATE wheeltwin::controllers)
if(DEFINED WHEELTWIN_WARNINGS)
  target_compile_options(bench_controllers PRIVATE ${WHEELTWIN_WARNINGS})
endif()
