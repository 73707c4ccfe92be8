# tune layer: gain tuning with NLopt's derivative-free algorithms over a batch of runs
find_package(NLopt REQUIRED CONFIG PATHS /usr/lib/x86_64-linux-gnu/cmake/nlopt_cxx NO_DEFAULT_PATH)
file(GLOB WHEELTWIN_TUNE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(wheeltwin_tune ${WHEELTWIN_TUNE_SOURCES})
target_include_directories(wheeltwin_tune PUBLIC ${WHEELTWIN_SOURCE_DIR}/src)
target_link_libraries(wheeltwin_tune PUBLIC wheeltwin_batch PRIVATE NLopt::nlopt_cxx)
target_compile_options(wheeltwin_tune PRIVATE ${WHEELTWIN_WARNINGS})
