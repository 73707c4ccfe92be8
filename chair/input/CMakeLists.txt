# input layer: what every reader of files shares (the twin's loaders and the chair's runtime):
# regular files of bounded size, and strict YAML. Links yaml-cpp only, never MuJoCo.
add_library(wheeltwin_input STATIC input_file.cpp json_text.cpp setup_error.cpp strict_yaml.cpp)
target_include_directories(wheeltwin_input PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(wheeltwin_input PUBLIC yaml-cpp)
target_compile_options(wheeltwin_input PRIVATE ${WHEELTWIN_WARNINGS})
set_target_properties(wheeltwin_input PROPERTIES POSITION_INDEPENDENT_CODE ON)
