# tune layer: gain tuning with NLopt's derivative-free algorithms over a batch of runs
# Debian installs two NLopt packages whose config files are both NLoptConfig.cmake (nlopt: the
# C API, nlopt_cxx: the C++ one this layer links); CMake's own search finds the second by its
# folder name, under whatever prefix and architecture folder it is installed
find_package(NLopt REQUIRED CONFIG NAMES nlopt_cxx CONFIGS NLoptConfig.cmake)
file(GLOB WHEELTWIN_TUNE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(wheeltwin_tune ${WHEELTWIN_TUNE_SOURCES})
target_include_directories(wheeltwin_tune PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(wheeltwin_tune PUBLIC wheeltwin_batch PRIVATE NLopt::nlopt_cxx)
target_compile_options(wheeltwin_tune PRIVATE ${WHEELTWIN_WARNINGS})
