# tune layer: gain tuning with NLopt's derivative-free algorithms over a batch of runs
# Debian installs two NLopt packages whose config folders both match "NLopt*" (nlopt: C API,
# nlopt_cxx: the C++ one this layer links); look for nlopt_cxx under every prefix and the
# target architecture's library folder
set(WHEELTWIN_NLOPT_CXX_DIRS)
foreach(prefix IN LISTS CMAKE_PREFIX_PATH CMAKE_SYSTEM_PREFIX_PATH)
  list(APPEND WHEELTWIN_NLOPT_CXX_DIRS ${prefix}/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/nlopt_cxx
       ${prefix}/lib/cmake/nlopt_cxx ${prefix}/lib64/cmake/nlopt_cxx)
endforeach()
find_package(NLopt REQUIRED CONFIG PATHS ${WHEELTWIN_NLOPT_CXX_DIRS} NO_DEFAULT_PATH)
file(GLOB WHEELTWIN_TUNE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(wheeltwin_tune ${WHEELTWIN_TUNE_SOURCES})
target_include_directories(wheeltwin_tune PUBLIC ${WHEELTWIN_SOURCE_DIR}/src)
target_link_libraries(wheeltwin_tune PUBLIC wheeltwin_batch PRIVATE NLopt::nlopt_cxx)
target_compile_options(wheeltwin_tune PRIVATE ${WHEELTWIN_WARNINGS})
