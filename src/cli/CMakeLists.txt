# the wheeltwin command line
file(GLOB WHEELTWIN_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(wheeltwin ${WHEELTWIN_CLI_SOURCES})
target_link_libraries(wheeltwin PRIVATE wheeltwin_run wheeltwin_batch wheeltwin_tune wheeltwin_identify wheeltwin_render
  wheeltwin_mesh CLI11::CLI11)
target_compile_options(wheeltwin PRIVATE ${WHEELTWIN_WARNINGS})
