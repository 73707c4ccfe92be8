# Tests of the deployed twin (CTest label deploy): the twin as the chair's I/O, SIL through
# the runtime's loop code, HIL against a wheeltwin-controller process over the link, and the
# agreement of the runtime's platform numbers with the chair model.
file(GLOB WHEELTWIN_DEPLOY_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(test_deploy ${WHEELTWIN_DEPLOY_TESTS})
target_link_libraries(test_deploy PRIVATE wheeltwin_run wheeltwin_deploy wheeltwin_testing
  GTest::gtest GTest::gtest_main)
target_compile_options(test_deploy PRIVATE ${WHEELTWIN_WARNINGS})
target_compile_definitions(test_deploy PRIVATE WHEELTWIN_SOURCE_DIR="${WHEELTWIN_SOURCE_DIR}")
# the HIL tests start the runtime's executable
add_dependencies(test_deploy wheeltwin-controller)
gtest_discover_tests(test_deploy DISCOVERY_MODE PRE_TEST PROPERTIES LABELS deploy TIMEOUT 120)

# docs/deploy.md followed in a scratch root: the amd64 package (cpack on this tree, or
# $WHEELTWIN_DEB) unpacked, the guide's key and configuration steps, then the unpacked runtime
# against the twin's HIL side for 3 s (CTest label package; skipped without dpkg-deb)
if(TARGET wheeltwin)
  add_test(NAME deploy_guide_packaged_runtime_runs_against_the_twin
    COMMAND ${WHEELTWIN_SOURCE_DIR}/tests/deploy/deploy_guide.sh ${WHEELTWIN_SOURCE_DIR}
      ${CMAKE_BINARY_DIR} $<TARGET_FILE:wheeltwin> ${CMAKE_CURRENT_BINARY_DIR}/deploy_guide)
  set_tests_properties(deploy_guide_packaged_runtime_runs_against_the_twin PROPERTIES
    LABELS package TIMEOUT 180 SKIP_RETURN_CODE 77)
endif()
