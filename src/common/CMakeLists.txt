# common: the small utilities every layer may use (lossless number text, deterministic
# random streams, temporary files, child processes). It sees neither MuJoCo nor any other
# layer; no chair software links it.
add_library(wheeltwin_common STATIC child_process.cpp temp_file.cpp)
target_include_directories(wheeltwin_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_options(wheeltwin_common PRIVATE ${WHEELTWIN_WARNINGS})
set_target_properties(wheeltwin_common PROPERTIES POSITION_INDEPENDENT_CODE ON)
