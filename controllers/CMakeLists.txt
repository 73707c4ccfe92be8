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

# the same library cross-built for aarch64, its tests under qemu-user, and a recorded input
# trace replayed on both builds (heavy: on demand with `ctest -L aarch64`)
if(WHEELTWIN_CONTROLLERS_TESTS)
  add_test(NAME aarch64_cross_build_tests_and_replay
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/../scripts/cross_aarch64.sh ${CMAKE_BINARY_DIR}/aarch64)
  set_tests_properties(aarch64_cross_build_tests_and_replay PROPERTIES LABELS "aarch64;long"
    TIMEOUT 3600)
endif()
