# the command line as a user runs it: exit codes and messages
add_test(NAME cli_validate_broken_file_exits_2_with_file_and_line
  COMMAND sh -c "printf 'name: x\\nduration_s: -2\\n' > broken_cli_case.yaml; $<TARGET_FILE:wheeltwin> validate broken_cli_case.yaml; test $? -eq 2"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(cli_validate_broken_file_exits_2_with_file_and_line PROPERTIES
  LABELS cli PASS_REGULAR_EXPRESSION "broken_cli_case.yaml:2:13: duration_s = -2: must be in")
# an invalid file never reads "ok" on stdout (the verdict is printed after the checks)
add_test(NAME cli_validate_says_ok_only_of_valid_files
  COMMAND sh -c "printf 'Bl# ,x\\n' > scalar_cli_case.yaml; $<TARGET_FILE:wheeltwin> validate scalar_cli_case.yaml > validate_out.txt 2>validate_err.txt; test $? -eq 2 && ! grep -q ok validate_out.txt && grep -q 'scalar_cli_case.yaml:1:1: <document> = .*: must be a mapping of keys to values' validate_err.txt"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(cli_validate_says_ok_only_of_valid_files PROPERTIES LABELS cli)
add_test(NAME cli_validate_bundled_scenarios_exits_0
  COMMAND sh -c "find ${WHEELTWIN_SOURCE_DIR}/scenarios -name '*.yaml' | xargs $<TARGET_FILE:wheeltwin> validate")
set_tests_properties(cli_validate_bundled_scenarios_exits_0 PROPERTIES LABELS cli)
add_test(NAME cli_run_writes_timeseries_and_summary
  COMMAND sh -c "$<TARGET_FILE:wheeltwin> run ${WHEELTWIN_SOURCE_DIR}/scenarios/dissertation/E9.1_straight_0p2.yaml --out run_e91 -q && test -s run_e91/timeseries.csv && test -s run_e91/replay.csv && grep -q '\"status\": \"ok\"' run_e91/summary.json"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(cli_run_writes_timeseries_and_summary PROPERTIES LABELS cli)
add_test(NAME cli_help_lists_every_command COMMAND $<TARGET_FILE:wheeltwin> --help)
set_tests_properties(cli_help_lists_every_command PROPERTIES LABELS cli
  PASS_REGULAR_EXPRESSION "run.*validate|validate.*run")
add_test(NAME cli_plan_writes_reference_table_summary_and_figure
  COMMAND sh -c "$<TARGET_FILE:wheeltwin> plan ${WHEELTWIN_SOURCE_DIR}/scenarios/showcase/corridor_doorway.yaml --out plan_corridor && head -1 plan_corridor/plan.csv | grep -q '^t_s,s_m,x_m,y_m,heading_rad,v_mps,w_radps,curvature_1pm,a_long_mps2,a_lat_mps2,jerk_mps3$' && grep -q length_m plan_corridor/plan_summary.json && test -s plan_corridor/plan.png"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(cli_plan_writes_reference_table_summary_and_figure PROPERTIES LABELS cli)
add_test(NAME cli_batch_writes_run_figures_and_metric_figure
  COMMAND sh -c "rm -rf batch_fig && $<TARGET_FILE:wheeltwin> batch ${WHEELTWIN_SOURCE_DIR}/scenarios/sweeps/straight_speed_gain.yaml --out batch_fig -q -j 2 --figures --metric-figure rms_position_error_m:controller.gains.k_x && test -s batch_fig/rms_position_error_m_vs_controller.gains.k_x.png && test $(ls batch_fig/runs/*/fig_errors.png | wc -l) -eq 6"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(cli_batch_writes_run_figures_and_metric_figure PROPERTIES LABELS cli)
# conventions of the command line (docs/gains-and-cli.md), one behaviour per test
if(TARGET wheeltwin-controller)
  foreach(case run_failed_expectation_exits_1_with_status_ok
      batch_counts_lists_and_rates_failed_expectations
      compare_shows_pass_rates_and_refuses_unpaired_batches batch_over_an_empty_folder_is_an_error
      unknown_command_is_named every_help_goes_to_stdout_and_exits_0
      validate_dry_run_projects_the_cost_and_names_the_cap_it_breaks
      out_of_memory_is_named_with_the_input_never_a_bare_bad_alloc
      output_folder_is_checked_and_locked_before_simulating
      unbounded_requests_are_refused_with_the_cap_named
      validate_loads_what_a_run_loads_and_locates_each_error
      metric_figure_names_are_checked_before_the_batch_runs render_label_count_must_match_the_runs
      plan_works_on_a_sweeps_base_scenario validate_knows_tuning_and_gains_files
      gains_round_trip_tune_scenario_sil_runtime
      interrupted_run_writes_its_outputs_with_status_interrupted)
    add_test(NAME cli_${case}
      COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_cases.sh ${case} $<TARGET_FILE:wheeltwin>
              $<TARGET_FILE:wheeltwin-controller> ${WHEELTWIN_SOURCE_DIR}
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(cli_${case} PROPERTIES LABELS cli TIMEOUT 300)
  endforeach()
endif()

add_test(NAME cli_flight_logs_of_runtime_and_twin_read_back_with_log_info_and_export
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/log_roundtrip.sh $<TARGET_FILE:wheeltwin>
    $<TARGET_FILE:wheeltwin-controller>
    ${WHEELTWIN_SOURCE_DIR}/scenarios/dissertation/E9.1_straight_0p2.yaml
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(cli_flight_logs_of_runtime_and_twin_read_back_with_log_info_and_export
  PROPERTIES LABELS "cli;runtime" PASS_REGULAR_EXPRESSION "log round trip: ok" TIMEOUT 300)

# replay of flight logs and the identification manoeuvres (docs/log-format.md, docs/identification.md)
if(TARGET wheeltwin-controller)
  foreach(case plain_e91_log_replays_open_and_closed_loop_within_1cm
      sil_e91_log_replays_open_and_closed_loop_within_1cm
      replay_refuses_bad_logs_with_a_clear_error identification_manoeuvres_pass_validate_and_plan
      hil_e91_log_holds_the_runtime_estimate_and_replays_within_1cm)
    add_test(NAME cli_replay_${case}
      COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/replay_cases.sh ${case} $<TARGET_FILE:wheeltwin>
              $<TARGET_FILE:wheeltwin-controller> ${WHEELTWIN_SOURCE_DIR}
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(cli_replay_${case} PROPERTIES LABELS cli TIMEOUT 300
      PASS_REGULAR_EXPRESSION "case ${case}: ok")
  endforeach()
  # HIL runs in real time against a controller process: a quiet machine
  set_tests_properties(cli_replay_hil_e91_log_holds_the_runtime_estimate_and_replays_within_1cm
    PROPERTIES LABELS "cli;realtime")
endif()
# wheeltwin identify: calibration from short SIL and twin logs (docs/identification.md)
foreach(case recovers_a_hidden_occupant_mass_within_2_percent_from_an_8s_log
    recovers_a_hidden_motor_constant_within_2_percent_from_an_8s_log
    reports_an_unexcited_parameter_without_a_number refuses_bad_input_with_a_clear_error)
  add_test(NAME cli_identify_${case}
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/identify_cases.sh ${case} $<TARGET_FILE:wheeltwin>
            ${WHEELTWIN_SOURCE_DIR}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(cli_identify_${case} PROPERTIES LABELS cli TIMEOUT 300
    PASS_REGULAR_EXPRESSION "case ${case}: ok")
endforeach()
# wheeltwin envelope: a batch with a --set override classified per stratum (docs/batch-and-tuning.md)
add_test(NAME cli_envelope_classifies_a_batch_per_stratum
  COMMAND sh -c "rm -rf env_batch env_report && $<TARGET_FILE:wheeltwin> batch ${WHEELTWIN_SOURCE_DIR}/scenarios/sweeps/straight_speed_gain.yaml --set plant.occupant_kg=100 --out env_batch -q -j 2 && head -1 env_batch/results.csv | grep -q plant.occupant_kg && $<TARGET_FILE:wheeltwin> envelope env_batch --label off --by controller.gains.k_x --out env_report && grep -q '^off,straight_sweep controller.gains.k_x=1,2,' env_report/envelope.csv && grep -q '^off,all,6,6,0,0,0,0,' env_report/envelope.csv && test -s env_report/envelope.png && grep -q '| off | all | 6 |' env_report/envelope.md"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(cli_envelope_classifies_a_batch_per_stratum PROPERTIES LABELS cli TIMEOUT 300)
# wheeltwin stability (docs/stability.md): one short test end to end, bad input located
add_test(NAME cli_stability_scores_a_short_test_and_locates_bad_input
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/stability_cli.sh $<TARGET_FILE:wheeltwin> ${WHEELTWIN_SOURCE_DIR}
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(cli_stability_scores_a_short_test_and_locates_bad_input PROPERTIES LABELS cli
  TIMEOUT 300 PASS_REGULAR_EXPRESSION "stability cli ok")
