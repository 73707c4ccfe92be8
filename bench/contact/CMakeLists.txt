# contact benchmark: the twin with the LuGre tyre against MuJoCo's native contact
add_executable(bench_contact bench_contact.cpp)
target_link_libraries(bench_contact PRIVATE wheeltwin_sim wheeltwin_scenario)
target_compile_options(bench_contact PRIVATE ${WHEELTWIN_WARNINGS})
target_compile_definitions(bench_contact PRIVATE
  WHEELTWIN_BENCH_MODEL="${WHEELTWIN_SOURCE_DIR}/models/wheelchair.xml")
