# The chair's controller library: Eigen only, builds on its own or inside the twin.
cmake_minimum_required(VERSION 3.25)
project(wheeltwin_controllers VERSION 0.1.0 LANGUAGES CXX)

if(PROJECT_IS_TOP_LEVEL)
  set(CMAKE_CXX_STANDARD 20)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release)
  endif()
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

file(GLOB_RECURSE WHEELTWIN_CONTROL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(wheeltwin_controllers ${WHEELTWIN_CONTROL_SOURCES})
add_library(wheeltwin::controllers ALIAS wheeltwin_controllers)
target_include_directories(wheeltwin_controllers PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(wheeltwin_controllers PUBLIC Eigen3::Eigen)
target_compile_features(wheeltwin_controllers PUBLIC cxx_std_20)
target_compile_options(wheeltwin_controllers PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion)
set_target_properties(wheeltwin_controllers PROPERTIES POSITION_INDEPENDENT_CODE ON
  EXPORT_NAME controllers)
# no contraction of a * b + c into fused multiply-adds: GCC contracts by default (GNU mode,
# -ffp-contract=fast) wherever the target has FMA, which aarch64 always has and baseline x86-64
# has not, so the same inputs would give different torques on the chair and on the host. PUBLIC:
# the library's inline header code compiles in its users' translation units too.
target_compile_options(wheeltwin_controllers PUBLIC -ffp-contract=off)

# install and export, so the chair's runtime can find_package(wheeltwin_controllers)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS wheeltwin_controllers EXPORT wheeltwin_controllersTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT controllers
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT controllers)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT controllers)
install(EXPORT wheeltwin_controllersTargets NAMESPACE wheeltwin::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/wheeltwin_controllers COMPONENT controllers)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/wheeltwin_controllersConfig.cmake.in
  "@PACKAGE_INIT@\ninclude(CMakeFindDependencyMacro)\nfind_dependency(Eigen3 3.4 NO_MODULE)\ninclude(\"\${CMAKE_CURRENT_LIST_DIR}/wheeltwin_controllersTargets.cmake\")\n")
configure_package_config_file(${CMAKE_CURRENT_BINARY_DIR}/wheeltwin_controllersConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/wheeltwin_controllersConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/wheeltwin_controllers)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/wheeltwin_controllersConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/wheeltwin_controllersConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/wheeltwin_controllersConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/wheeltwin_controllers COMPONENT controllers)

# the library's own tests, when it is built standalone or WHEELTWIN_BUILD_TESTS is on
option(WHEELTWIN_CONTROLLERS_TESTS "Build the controller library's tests" ${PROJECT_IS_TOP_LEVEL})
if(WHEELTWIN_CONTROLLERS_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  # shared test support: the tolerance helper and the allocation counter
  add_library(wheeltwin_testing OBJECT tests/support/alloc_counter.cpp)
  target_include_directories(wheeltwin_testing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/tests/support)
  target_link_libraries(wheeltwin_testing PUBLIC GTest::gtest)
  file(GLOB WHEELTWIN_CONTROL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*.cpp)
  add_executable(test_controllers ${WHEELTWIN_CONTROL_TESTS})
  target_link_libraries(test_controllers PRIVATE wheeltwin_controllers wheeltwin_testing GTest::gtest GTest::gtest_main)
  target_compile_options(test_controllers PRIVATE -Wall -Wextra)
  include(GoogleTest)
  gtest_discover_tests(test_controllers DISCOVERY_MODE PRE_TEST PROPERTIES LABELS controllers)
endif()

# the same library cross-built for aarch64 with the chair's runtime (scripts/cross_aarch64.sh:
# one cross tree, shared with the arm64 packaging test of tests/runtime), the library's tests
# under qemu-user in two shards, and one recorded input trace replayed on both architectures
# by replay_trace (built here for the host, in the cross tree for aarch64)
if(WHEELTWIN_CONTROLLERS_TESTS)
  add_executable(replay_trace tests/aarch64/replay_trace.cpp)
  target_link_libraries(replay_trace PRIVATE wheeltwin_controllers)
  target_compile_options(replay_trace PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
endif()
if(WHEELTWIN_CONTROLLERS_TESTS AND NOT CMAKE_CROSSCOMPILING)
  set(WHEELTWIN_AARCH64_TREE ${CMAKE_BINARY_DIR}/aarch64 CACHE INTERNAL "the aarch64 cross tree")
  set(cross_script ${CMAKE_CURRENT_SOURCE_DIR}/../scripts/cross_aarch64.sh)
  add_test(NAME aarch64_cross_build COMMAND ${cross_script} build ${WHEELTWIN_AARCH64_TREE})
  set_tests_properties(aarch64_cross_build PROPERTIES LABELS aarch64 TIMEOUT 1800
    FIXTURES_SETUP aarch64_tree)
  foreach(shard 0 1)
    add_test(NAME aarch64_library_tests_pass_under_qemu_${shard}
      COMMAND ${cross_script} test ${WHEELTWIN_AARCH64_TREE} ${shard} 2)
    set_tests_properties(aarch64_library_tests_pass_under_qemu_${shard} PROPERTIES
      LABELS aarch64 TIMEOUT 900 FIXTURES_REQUIRED aarch64_tree)
  endforeach()
  add_test(NAME aarch64_replayed_torques_match_x86_64
    COMMAND ${cross_script} replay ${WHEELTWIN_AARCH64_TREE} $<TARGET_FILE:replay_trace>)
  set_tests_properties(aarch64_replayed_torques_match_x86_64 PROPERTIES LABELS aarch64
    TIMEOUT 600 FIXTURES_REQUIRED aarch64_tree)
endif()
