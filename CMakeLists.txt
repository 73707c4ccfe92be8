cmake_minimum_required(VERSION 3.25)
project(wheeltwin VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(WHEELTWIN_BUILD_TESTS "Build the test suite" ON)
option(WHEELTWIN_BUILD_BENCH "Build the benchmarks" ON)
# layers of src/ (and their tests) to build; a subset helps work on one layer alone (empty:
# all).
set(WHEELTWIN_ALL_LAYERS scenario contact sim runtime host deploy faults run batch tune render mesh cli)
set(WHEELTWIN_LAYERS "" CACHE STRING "Layers of src/ to build (empty: all)")
if(NOT WHEELTWIN_LAYERS)
  set(WHEELTWIN_LAYERS ${WHEELTWIN_ALL_LAYERS})
endif()

# warnings for the twin's own targets
set(WHEELTWIN_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wno-sign-conversion)

# the chair's library first: it must build without anything below
# (the aarch64 cross build turns on the library's tests alone, without the twin's suite)
option(WHEELTWIN_LIBRARY_TESTS_ONLY "Build the controller library's tests but not the twin's" OFF)
if(WHEELTWIN_LIBRARY_TESTS_ONLY)
  set(WHEELTWIN_CONTROLLERS_TESTS ON CACHE BOOL "" FORCE)
else()
  set(WHEELTWIN_CONTROLLERS_TESTS ${WHEELTWIN_BUILD_TESTS} CACHE BOOL "" FORCE)
endif()
add_subdirectory(controllers)

# the chair's runtime alone (WHEELTWIN_LAYERS=runtime, as the .deb packages are built) needs
# neither MuJoCo nor the twin's JSON and command-line libraries, nor does wheeltwin-host
# (WHEELTWIN_LAYERS="scenario;runtime;host")
set(WHEELTWIN_TWIN_LAYERS ${WHEELTWIN_LAYERS})
list(REMOVE_ITEM WHEELTWIN_TWIN_LAYERS runtime host scenario)
if(WHEELTWIN_TWIN_LAYERS OR WHEELTWIN_BUILD_TESTS OR WHEELTWIN_BUILD_BENCH)
  find_package(mujoco 2.2 REQUIRED)
  find_package(nlohmann_json 3 REQUIRED)
  find_package(CLI11 REQUIRED)
endif()
find_package(yaml-cpp REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)

# the source folder the executables find models and scenarios in by default
set(WHEELTWIN_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})

add_subdirectory(src)
if(WHEELTWIN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(WHEELTWIN_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
