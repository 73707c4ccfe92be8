# batch layer: expansion, shards, merge, metrics, determinism; the CLI's kill and resume;
# the Slurm array (label slurm, needs root and Debian's Slurm packages)
add_executable(test_batch test_key_path.cpp test_run_plan.cpp test_shard_merge.cpp
  test_run_metrics.cpp test_batch_runner.cpp test_run_verdict.cpp
  test_envelope_metrics.cpp test_path_error.cpp test_wheel_lift.cpp test_reference_limits.cpp test_envelope_report.cpp
  test_run_cost.cpp)
target_link_libraries(test_batch PRIVATE wheeltwin_batch wheeltwin_testing GTest::gtest_main)
target_compile_definitions(test_batch PRIVATE WHEELTWIN_SOURCE_DIR="${WHEELTWIN_SOURCE_DIR}")
target_compile_options(test_batch PRIVATE ${WHEELTWIN_WARNINGS})
gtest_discover_tests(test_batch DISCOVERY_MODE PRE_TEST PROPERTIES LABELS batch)

if(TARGET wheeltwin)
  add_test(NAME batch_sigkill_resume_loses_and_repeats_nothing
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/kill_resume.sh $<TARGET_FILE:wheeltwin>
            ${WHEELTWIN_SOURCE_DIR}/scenarios/sweeps/straight_speed_gain.yaml
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(batch_sigkill_resume_loses_and_repeats_nothing PROPERTIES LABELS batch TIMEOUT 300)
  add_test(NAME batch_cli_dry_run_lists_sweep_and_shards
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_batch.sh $<TARGET_FILE:wheeltwin>
            ${WHEELTWIN_SOURCE_DIR}/scenarios/sweeps
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(batch_cli_dry_run_lists_sweep_and_shards PROPERTIES LABELS batch TIMEOUT 300)
  add_test(NAME slurm_array_matches_local_batch
    COMMAND bash ${WHEELTWIN_SOURCE_DIR}/scripts/slurm/test_slurm_array.sh $<TARGET_FILE:wheeltwin>
            ${WHEELTWIN_SOURCE_DIR}/scenarios/sweeps/straight_speed_gain.yaml
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(slurm_array_matches_local_batch PROPERTIES LABELS slurm TIMEOUT 600
    RUN_SERIAL TRUE)
endif()
