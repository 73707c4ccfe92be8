#!/bin/sh
# `wheeltwin identify` as a user runs it, one behaviour per case:
#   identify_cases.sh CASE WHEELTWIN SOURCE_DIR
set -u
case_name="$1" wt="$2" src="$3"
case_prefix=identify_case
# a fit takes 30-45 s on a quiet 2-core machine, several times that beside other builds; the
# guard stays under CTest's 300 s
run_timeout=280
# shellcheck source=../case_helpers.sh
. "$(dirname "$0")/../case_helpers.sh"

# a short SIL manoeuvre (speed steps and a turn, 8 s) on a plant whose keys are given in $1
short_log() {
  cat >hidden.yaml <<YAML
name: ident-short
duration_s: 8
initial_pose: {x_m: 0.0, y_m: 0.0, heading_deg: 0}
reference:
  type: sequence
  limits: {v_max_mps: 1.0, a_long_max_mps2: 1.0}
  steps:
    - speed: {v_mps: 0.6, duration_s: 3}
    - speed: {v_mps: 0.2, w_radps: 0.5, duration_s: 3}
    - speed: {v_mps: 0.0, duration_s: 2}
controller: {type: kanayama, rate_hz: 200, state_source: estimated}
road: {contact: lugre, theta: 1.0}
plant: $1
deploy: {mode: sil, config: $src/chair/config/chair.yaml}
YAML
  "$wt" run hidden.yaml --out orig -q --log orig/flight.wtlog >/dev/null 2>run_err.txt ||
    { cat run_err.txt >&2; fail "the SIL run that makes the log"; }
}
# the value of parameter $1 in params.json of folder $2
value_of() {
  python3 -c "import json,sys; print(json.load(open('$2/params.json'))['params']['$1']['value'])"
}

case "$case_name" in
  recovers_a_hidden_occupant_mass_within_2_percent_from_an_8s_log)
    # hidden: occupant 90 kg (the model's 75 kg); the fit starts from 75 kg
    short_log "{occupant_kg: 90}"
    run "$wt" identify orig/flight.wtlog --params occupant_mass --out fit --segment 4
    expect_rc 0 "identify"
    expect_in err.txt "plant section is not used"
    m=$(value_of occupant_mass fit)
    python3 -c "import sys; m=$m; print('occupant_mass', m); sys.exit(0 if abs(m - 90) < 0.02 * 90 else 1)" ||
      fail "occupant_mass $m is not within 2 % of 90 kg"
    for f in params.json overlay.yaml report.html report.json; do
      [ -s "fit/$f" ] || fail "fit/$f missing"
    done
    expect_in fit/overlay.yaml "occupant_kg: "
    expect_in fit/report.html "<svg"
    ;;
  recovers_a_hidden_motor_constant_within_2_percent_from_an_8s_log)
    short_log "{motor_constant_scale: 1.08}"
    run "$wt" identify orig/flight.wtlog --params motor_constant,occupant_mass --out fit --segment 4
    expect_rc 0 "identify"
    k=$(value_of motor_constant fit)
    python3 -c "import sys; k=$k; print('motor_constant', k); sys.exit(0 if abs(k - 1.728) < 0.02 * 1.728 else 1)" ||
      fail "motor_constant $k is not within 2 % of 1.728 N m/A"
    ;;
  reports_an_unexcited_parameter_without_a_number)
    # a plain twin log holds wheel torque: nothing in it depends on the motor constant
    "$wt" run "$src/scenarios/dissertation/E9.1_straight_0p2.yaml" --out orig -q \
      --log orig/flight.wtlog >/dev/null || fail "the run that makes the log"
    run "$wt" identify orig/flight.wtlog --params occupant_mass,motor_constant --out fit --segment 4
    expect_rc 0 "identify with an unexcited parameter"
    expect_in err.txt "motor_constant is not identifiable from these logs"
    expect_in err.txt "says nothing about motor_constant"
    expect_in fit/params.json '"identifiable": false'
    python3 -c "import json,sys; p=json.load(open('fit/params.json'))['params']['motor_constant']; sys.exit(0 if p['value'] is None else 1)" ||
      fail "motor_constant got a number"
    ;;
  refuses_bad_input_with_a_clear_error)
    "$wt" run "$src/scenarios/dissertation/E9.1_straight_0p2.yaml" --out orig -q \
      --log orig/flight.wtlog >/dev/null || fail "the run that makes the log"
    run "$wt" identify orig/flight.wtlog --params occupant_mass,tyre_grip --out u
    expect_rc 2 "an unknown parameter"
    expect_in err.txt "unknown parameter 'tyre_grip' (known: occupant_mass, inertia_scale"
    printf 'not a log at all' >junk.wtlog
    run "$wt" identify junk.wtlog --params occupant_mass --out j
    expect_rc 2 "a file that is no log"
    expect_in err.txt "junk.wtlog"
    cp orig/flight.wtlog v2.wtlog
    printf '\002' | dd of=v2.wtlog bs=1 seek=8 conv=notrunc 2>/dev/null
    run "$wt" identify v2.wtlog --params occupant_mass --out v
    expect_rc 2 "another format version"
    expect_in err.txt "format version 2"
    # a cut log: its whole records are fitted, with a warning
    head -c 300000 orig/flight.wtlog >cut.wtlog
    run "$wt" identify cut.wtlog --params occupant_mass --out c --segment 2
    expect_rc 0 "a cut log"
    expect_in err.txt "cut.wtlog was cut"
    ;;
  *)
    fail "unknown case"
    ;;
esac
echo "case $case_name: ok"
