# the mutation suite (docs/robustness.md): invariants over mutants of every bundled input file.
# A bounded run in the default suite (label robustness_quick), the full one with
# `ctest -L robustness` (label robustness, not in the default suite's budget).
add_executable(mutation_suite mutation_suite.cpp)
target_link_libraries(mutation_suite PRIVATE wheeltwin_batch wheeltwin_tune)
target_compile_options(mutation_suite PRIVATE ${WHEELTWIN_WARNINGS})
add_test(NAME mutants_of_bundled_inputs_keep_every_invariant_bounded
  COMMAND mutation_suite ${WHEELTWIN_SOURCE_DIR} 600 2 1)
set_tests_properties(mutants_of_bundled_inputs_keep_every_invariant_bounded PROPERTIES
  LABELS robustness_quick TIMEOUT 300
  ENVIRONMENT "WHEELTWIN_CONTROLLER=$<TARGET_FILE:wheeltwin-controller>")
add_test(NAME mutants_of_bundled_inputs_keep_every_invariant
  COMMAND mutation_suite ${WHEELTWIN_SOURCE_DIR} 4500 60 2)
set_tests_properties(mutants_of_bundled_inputs_keep_every_invariant PROPERTIES
  LABELS "robustness;long" TIMEOUT 3600
  ENVIRONMENT "WHEELTWIN_CONTROLLER=$<TARGET_FILE:wheeltwin-controller>")
