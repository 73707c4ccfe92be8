# Tests of the chair's runtime (CTest label runtime). The sizes of the randomised suites
# come from WHEELTWIN_RUNTIME_SCALE (default 1: the sizes the issue asks for). The timing
# tests under realtime/ carry the label realtime instead, left out of the default suite
# (they need a quiet machine): `ctest -L realtime` runs them.
file(GLOB WHEELTWIN_RUNTIME_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(test_runtime ${WHEELTWIN_RUNTIME_TESTS})
target_link_libraries(test_runtime PRIVATE wheeltwin_runtime wheeltwin_gains wheeltwin_testing GTest::gtest
  GTest::gtest_main)
target_compile_options(test_runtime PRIVATE ${WHEELTWIN_WARNINGS})
target_compile_definitions(test_runtime PRIVATE
  WHEELTWIN_CONFIG_DIR="${WHEELTWIN_SOURCE_DIR}/chair/config"
  WHEELTWIN_DOCS_DIR="${WHEELTWIN_SOURCE_DIR}/docs")
gtest_discover_tests(test_runtime DISCOVERY_MODE PRE_TEST PROPERTIES LABELS runtime TIMEOUT 120)

file(GLOB WHEELTWIN_RUNTIME_RT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/realtime/*.cpp)
add_executable(test_runtime_realtime ${WHEELTWIN_RUNTIME_RT_TESTS})
target_link_libraries(test_runtime_realtime PRIVATE wheeltwin_runtime wheeltwin_testing
  GTest::gtest GTest::gtest_main)
target_compile_options(test_runtime_realtime PRIVATE ${WHEELTWIN_WARNINGS})
gtest_discover_tests(test_runtime_realtime DISCOVERY_MODE PRE_TEST
  PROPERTIES LABELS realtime TIMEOUT 60)

# the .deb packages for amd64 (from this build) and arm64 (the aarch64 cross tree of
# controllers/CMakeLists.txt, shared with the library's cross tests): fields, files, that
# Depends covers every shared library, and a smoke run of each packaged runtime on the
# simulated chair (arm64 under qemu-user)
if(DEFINED WHEELTWIN_AARCH64_TREE)
  add_test(NAME packaged_runtime_installs_and_runs_on_amd64_and_arm64
    COMMAND ${CMAKE_COMMAND} -E env WHEELTWIN_AMD64_BUILD=${CMAKE_BINARY_DIR}
      WHEELTWIN_ARM64_BUILD=${WHEELTWIN_AARCH64_TREE}
      ${WHEELTWIN_SOURCE_DIR}/scripts/package_debs.sh all ${CMAKE_CURRENT_BINARY_DIR}/packages)
  set_tests_properties(packaged_runtime_installs_and_runs_on_amd64_and_arm64 PROPERTIES
    LABELS "aarch64;packaging" TIMEOUT 1200 FIXTURES_REQUIRED aarch64_tree)
endif()

# the packet parser, the configuration, scenario and tuning loaders and the flight-log reader under
# libFuzzer with ASan and UBSan, a bounded run (CTest label fuzz, in the default suite): 0
# crashes, hangs or leaks. Most of its time is the sanitizer build of the five targets: every
# source is compiled once (68 compilations where one clang++ per target made 158), nproc at a
# time; the limit stays for a -j2 suite that shares the cores with the aarch64 cross build
add_test(NAME packet_parser_and_loaders_survive_bounded_fuzzing
  COMMAND ${WHEELTWIN_SOURCE_DIR}/scripts/fuzz.sh 20 ${CMAKE_BINARY_DIR}/fuzz)
set_tests_properties(packet_parser_and_loaders_survive_bounded_fuzzing PROPERTIES
  LABELS fuzz TIMEOUT 1500)

# docs/link-protocol.md implemented from the page alone (Python's standard library): its
# example frames verify and parse to the values its prose states (skipped without python3)
find_program(WHEELTWIN_PYTHON3 python3)
if(WHEELTWIN_PYTHON3)
  add_test(NAME link_protocol_page_implemented_from_the_page_alone_agrees
    COMMAND ${WHEELTWIN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/link_protocol_from_the_page.py
      ${WHEELTWIN_SOURCE_DIR}/docs/link-protocol.md)
  set_tests_properties(link_protocol_page_implemented_from_the_page_alone_agrees PROPERTIES
    LABELS runtime SKIP_RETURN_CODE 77 TIMEOUT 30)
endif()

# the runtime's command line: help, version, strict numbers, the backend chosen explicitly,
# the start-up report (docs/gains-and-cli.md)
foreach(case help_goes_to_stdout_and_exits_0 version_names_the_build_and_the_library_abi
    numbers_on_the_command_line_are_parsed_strictly refuses_the_sim_backend_unless_asked
    start_up_names_configuration_gains_backend_and_key)
  add_test(NAME controller_${case}
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/controller_cli.sh ${case}
            $<TARGET_FILE:wheeltwin-controller> ${WHEELTWIN_SOURCE_DIR}/chair/config
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(controller_${case} PROPERTIES LABELS runtime TIMEOUT 120)
endforeach()
