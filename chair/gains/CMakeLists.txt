# the one gains file format (law + gains), shared by the twin and the chair's runtime:
# yaml-cpp, the controller library and the input layer only, never MuJoCo
add_library(wheeltwin_gains STATIC gains_file.cpp)
target_include_directories(wheeltwin_gains PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(wheeltwin_gains PUBLIC wheeltwin::controllers yaml-cpp
  PRIVATE wheeltwin_input)
target_compile_options(wheeltwin_gains PRIVATE ${WHEELTWIN_WARNINGS})
set_target_properties(wheeltwin_gains PROPERTIES POSITION_INDEPENDENT_CODE ON)
