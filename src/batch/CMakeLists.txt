# batch layer: sweeps and Monte Carlo expansion, parallel runs with resume, results files
file(GLOB WHEELTWIN_BATCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(wheeltwin_batch ${WHEELTWIN_BATCH_SOURCES})
target_include_directories(wheeltwin_batch PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(wheeltwin_batch PUBLIC wheeltwin_run yaml-cpp nlohmann_json::nlohmann_json PRIVATE wheeltwin_common)
target_compile_options(wheeltwin_batch PRIVATE ${WHEELTWIN_WARNINGS})
