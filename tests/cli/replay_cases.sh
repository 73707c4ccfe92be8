#!/bin/sh
# `wheeltwin replay` and the identification manoeuvres as a user runs them, one behaviour per
# case:   replay_cases.sh CASE WHEELTWIN WHEELTWIN_CONTROLLER SOURCE_DIR
set -u
case_name="$1" wt="$2" ctl="$3" src="$4"
case_prefix=replay_case
# shellcheck source=../case_helpers.sh
. "$(dirname "$0")/../case_helpers.sh"
export WHEELTWIN_CONTROLLER="$ctl"

# the last row's x_m, y_m of two runs' timeseries.csv within 1 cm (independent of the
# replay's own comparison: the run outputs of the log's run and of the replay)
same_end() {
  awk -F, 'FNR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
           { x[FILENAME] = $col["x_m"]; y[FILENAME] = $col["y_m"] }
           END { n = 0; for (f in x) { xs[n] = x[f]; ys[n] = y[f]; ++n }
                 d = sqrt((xs[0] - xs[1]) ^ 2 + (ys[0] - ys[1]) ^ 2);
                 print "end points " d " m apart"; exit !(n == 2 && d < 0.01) }' \
    "$1/timeseries.csv" "$2/timeseries.csv" || fail "$2 does not end where $1 did"
}

replay_both_ways() {
  for mode in open-loop closed-loop; do
    run "$wt" replay "$1" --out "$mode" "--$mode"
    expect_rc 0 "$mode replay of $1"
    expect_in out.txt "$mode replay of a $2 log (against its truth)"
    within_1cm "$mode"
    same_end orig "$mode"
    [ -s "$mode/replay.wtlog" ] && [ -s "$mode/summary.json" ] && [ -s "$mode/replay_segments.csv" ] ||
      fail "$mode: outputs missing"
  done
}

case "$case_name" in
  plain_e91_log_replays_open_and_closed_loop_within_1cm)
    "$wt" run "$src/scenarios/dissertation/E9.1_straight_0p2.yaml" --out orig -q \
      --log orig/flight.wtlog >/dev/null || fail "the run that makes the log"
    replay_both_ways orig/flight.wtlog twin
    expect_in open-loop/replay.json '"drive": "logged wheel torque"'
    ;;
  sil_e91_log_replays_open_and_closed_loop_within_1cm)
    "$wt" run "$src/scenarios/deploy/E9.1_straight_sil.yaml" --out orig -q \
      --log orig/flight.wtlog >/dev/null || fail "the SIL run that makes the log"
    replay_both_ways orig/flight.wtlog twin-sil
    expect_in open-loop/replay.json '"drive": "logged PWM through the motor model"'
    # the motor currents are compared too
    expect_in open-loop/replay.json '"current_A": {'
    ;;
  hil_e91_log_holds_the_runtime_estimate_and_replays_within_1cm)
    "$wt" run "$src/scenarios/deploy/E9.1_straight_hil.yaml" --out orig \
      --log orig/flight.wtlog >run.txt 2>&1 || { cat run.txt >&2; fail "the HIL run"; }
    grep -q "the runtime's estimate merged from" run.txt || { cat run.txt >&2; fail "no merge"; }
    "$wt" log export orig/flight.wtlog --csv csv >/dev/null
    # the estimate's x is a number in the log's middle row
    awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == "est_x_m") c = i; next }
             NR == 1200 { exit !($c != "nan" && $c > 0.1) }' csv/log.csv ||
      fail "est_x_m is not the runtime's estimate"
    replay_both_ways orig/flight.wtlog twin-hil
    ;;
  replay_refuses_bad_logs_with_a_clear_error)
    printf 'not a log at all' >junk.wtlog
    run "$wt" replay junk.wtlog --out j
    expect_rc 2 "a file that is no log"
    expect_in err.txt "junk.wtlog"
    "$ctl" --sim --duration 0.5 --sim-joystick 0.0 --log rt.wtlog >/dev/null 2>&1 ||
      fail "the runtime's log"
    run "$wt" replay rt.wtlog --out r
    expect_rc 2 "a runtime log without --scenario"
    expect_in err.txt "carries no scenario: give --scenario FILE"
    "$wt" run "$src/scenarios/dissertation/E9.1_straight_0p2.yaml" --out orig -q \
      --log orig/flight.wtlog >/dev/null || fail "the run that makes the log"
    # another format version
    cp orig/flight.wtlog v2.wtlog
    printf '\002' | dd of=v2.wtlog bs=1 seek=8 conv=notrunc 2>/dev/null
    run "$wt" replay v2.wtlog --out v
    expect_rc 2 "another format version"
    expect_in err.txt "format version 2"
    # a cut log replays its whole records, with a warning
    head -c 200000 orig/flight.wtlog >cut.wtlog
    run "$wt" replay cut.wtlog --out c
    expect_rc 0 "a cut log"
    expect_in err.txt "cut.wtlog was cut"
    ;;
  identification_manoeuvres_pass_validate_and_plan)
    for f in "$src"/scenarios/identification/*.yaml; do
      run "$wt" validate "$f"
      expect_rc 0 "validate $f"
      run "$wt" plan "$f" --out "p_$(basename "$f" .yaml)" --no-figure \
        --runtime-config "$src/chair/config/chair.yaml"
      expect_rc 0 "plan $f"
      expect_in out.txt "runtime limits (.*): within them"
    done
    # a chirp too fast for the runtime's acceleration limit is named
    sed 's/amplitude_mps: 0.12/amplitude_mps: 0.3/' \
      "$src/scenarios/identification/chirp_forward.yaml" >fast.yaml
    run "$wt" plan fast.yaml --out fast --no-figure
    expect_rc 0 "a twin scenario beyond the runtime's limits: a note"
    expect_in err.txt "a note: the scenario does not deploy"
    run "$wt" plan fast.yaml --out fast --no-figure --runtime-config "$src/chair/config/chair.yaml"
    expect_rc 1 "a chirp beyond the runtime's limits"
    expect_in err.txt "fast.yaml:.*reference = sequence: beyond the runtime's limits"
    expect_in err.txt "safety.accel_limit_mps2"
    expect_in fast/plan_summary.json '"runtime_feasible": false'
    ;;
  *)
    fail "unknown case"
    ;;
esac
echo "case $case_name: ok"
