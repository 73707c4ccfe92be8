# identify layer: calibration of the twin from flight logs, Ceres least squares over open-loop
# rollouts of log segments (Debian's libceres-dev)
find_package(Ceres REQUIRED CONFIG)
file(GLOB WHEELTWIN_IDENTIFY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(wheeltwin_identify ${WHEELTWIN_IDENTIFY_SOURCES})
target_include_directories(wheeltwin_identify PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(wheeltwin_identify PUBLIC wheeltwin_run PRIVATE wheeltwin_batch Ceres::ceres wheeltwin_common)
target_compile_options(wheeltwin_identify PRIVATE ${WHEELTWIN_WARNINGS})
