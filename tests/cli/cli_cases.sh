#!/bin/sh
# The twin's command line as a user runs it, one behaviour per case:
#   cli_cases.sh CASE WHEELTWIN WHEELTWIN_CONTROLLER SOURCE_DIR
set -u
case_name="$1" wt="$2" ctl="$3" src="$4"
case_prefix=cli_case
# shellcheck source=../case_helpers.sh
. "$(dirname "$0")/../case_helpers.sh"

# a 1.5 s straight line on the oracle state; its bound is the argument
straight() {
  cat <<YAML
name: straight_$1
duration_s: 1.5
initial_pose: {x_m: 0.0, y_m: 0.02, heading_deg: 0}
reference: {type: constant, v_mps: 0.2, w_radps: 0.0, start: {x_m: 0, y_m: 0, heading_deg: 0}}
controller: {type: kanayama, state_source: oracle}
road: {friction: 0.8}
expect: {position_error_below_m: $2}
YAML
}

case "$case_name" in
  run_failed_expectation_exits_1_with_status_ok)
    straight tight 1e-9 >tight.yaml
    run "$wt" run tight.yaml --out r -q
    expect_rc 1 "a run that misses its expectation"
    expect_in err.txt "straight_tight: expectations not met: position_error_below_m"
    expect_in r/summary.json '"status": "ok"'
    expect_in r/summary.json '"expectations_met": false'
    expect_in r/summary.json '"failed_expectations": "position_error_below_m"'
    straight loose 10 >loose.yaml
    run "$wt" run loose.yaml --out l -q
    expect_rc 0 "a run that meets its expectation"
    expect_in l/summary.json '"expectations_met": true'
    ;;
  batch_counts_lists_and_rates_failed_expectations)
    { straight sweep 1e-9; echo "sweep: {expect.position_error_below_m: [1e-9, 10]}"; } >sweep.yaml
    run "$wt" batch sweep.yaml --out b -q -j 1
    expect_rc 1 "a batch whose runs miss expectations"
    expect_in out.txt "1 runs failed expectations:"
    expect_in out.txt "position_error_below_m"
    head -1 b/points.csv | grep -q ',runs,ok,expectations_met,expectations_pass_rate,' ||
      fail "points.csv header: $(head -1 b/points.csv)"
    [ "$(cut -d, -f5-8 b/points.csv | sed -n 2,3p | tr '\n' ' ')" = "1,1,0,0 1,1,1,1 " ] ||
      fail "points.csv runs,ok,met,rate: $(cut -d, -f5-8 b/points.csv | tr '\n' ' ')"
    head -1 b/results.csv | grep -q ',expectations_met,failed_expectations,' ||
      fail "results.csv header: $(head -1 b/results.csv)"
    ;;
  compare_shows_pass_rates_and_refuses_unpaired_batches)
    { straight sweep 1e-9; echo "sweep: {expect.position_error_below_m: [1e-9, 10]}"; } >sweep.yaml
    "$wt" batch sweep.yaml --out a -q -j 1 >/dev/null
    straight other 10 >other.yaml
    "$wt" batch other.yaml --out o -q -j 1 >/dev/null || fail "batch of other.yaml"
    run "$wt" compare a a
    expect_rc 0 "compare of a batch with itself"
    expect_in out.txt "A = a: 2 runs, 0 failed, 1 met expectations (50.0 %)"
    expect_in out.txt "expectations met on the pairs: A 1 (50.0 %), B 1 (50.0 %)"
    run "$wt" compare a o
    expect_rc 2 "compare of batches with no run in common"
    expect_in err.txt "compare: no run of a (2 runs) pairs with one of o (1 runs)"
    ;;
  batch_over_an_empty_folder_is_an_error)
    mkdir empty
    run "$wt" batch empty --out b
    expect_rc 2 "batch over an empty folder"
    expect_in err.txt "batch: no scenario in empty"
    ;;
  validate_dry_run_projects_the_cost_and_names_the_cap_it_breaks)
    straight dry 1 >s.yaml
    run "$wt" validate --dry-run s.yaml
    expect_rc 0 "validate --dry-run of a valid file"
    expect_in out.txt "^s.yaml: ok$"
    expect_in out.txt "dry run: 1 run, 1.5 s simulated, 1500 physics steps, 151 log rows"
    expect_in out.txt "projected output: at most [0-9.]* kB (timeseries.csv"
    expect_in out.txt "log rows 150 of 1000000 per run (log.rate_hz \* duration_s)"
    # what --dry-run projects is what the run writes: 151 rows and the header
    run "$wt" run s.yaml --out r
    [ "$(wc -l <r/timeseries.csv)" -eq 152 ] || fail "timeseries.csv rows differ from the projection"
    # over the log-rows cap: refused, the cap named at its key, nothing projected
    sed 's/^duration_s: 1.5/duration_s: 3600\nlog: {rate_hz: 1000}/' s.yaml >big.yaml
    run "$wt" validate --dry-run big.yaml
    expect_rc 2 "validate --dry-run of a file over the log-rows cap"
    expect_in err.txt "big.yaml:[0-9]*:[0-9]*: log.rate_hz = 1000: log.rate_hz \\* duration_s = 3.6e+06 rows: at most 1e+06 per run"
    if grep -q "dry run" out.txt; then fail "an over-cap file was projected"; fi
    ;;
  out_of_memory_is_named_with_the_input_never_a_bare_bad_alloc)
    # a 3600 s plan at 1e6 rows under shrinking address-space limits: each ends ok, or with
    # exit 3 naming the command, its input and the cause, or cannot even load its libraries
    # (exit 127, before any code of ours); never a signal or a bare std::bad_alloc
    sed 's/^duration_s: 1.5/duration_s: 3600/' <<YAML >long.yaml
$(straight oom 1)
YAML
    oom=0
    for kb in 400000 300000 250000 200000; do
      (ulimit -v $kb && exec "$wt" plan long.yaml --out "p$kb" --dt 0.0036 --no-figure) \
        </dev/null >out.txt 2>err.txt
      rc=$?
      case $rc in
        0) ;;
        3)
          expect_in err.txt "^wheeltwin plan long.yaml: out of memory (an input asks for more"
          oom=$((oom + 1))
          ;;
        127) expect_in err.txt "error while loading shared libraries" ;;
        *) cat err.txt >&2; fail "exit $rc under ulimit -v $kb" ;;
      esac
      if grep -q "bad_alloc" err.txt; then fail "a bare bad_alloc under ulimit -v $kb"; fi
    done
    [ $oom -ge 1 ] || fail "no limit ran out of memory"
    ;;
  output_folder_is_checked_and_locked_before_simulating)
    # a 600 s run: an --out that cannot be created fails at once, and a second run on a
    # folder being written is refused while the first goes on
    sed 's/^duration_s: 1.5/duration_s: 600/' <<YAML >long.yaml
$(straight lock 1)
YAML
    : >afile
    run "$wt" run long.yaml --out afile/sub
    expect_rc 3 "an --out below a file"
    expect_in err.txt "afile/sub: cannot create the output folder"
    [ ! -e afile/sub ] || fail "something was written below a file"
    timeout 120 "$wt" run long.yaml --out r -q </dev/null >first.txt 2>&1 &
    pid=$!
    i=0
    while [ ! -s r/.wheeltwin.lock ] && [ $i -lt 100 ]; do
      sleep 0.1
      i=$((i + 1))
    done
    run "$wt" run long.yaml --out r
    expect_rc 3 "a second run on the same --out"
    expect_in err.txt "r: output folder is being written by another wheeltwin process (pid [0-9]*)"
    kill -INT "$pid"
    wait "$pid"
    rc=$?
    expect_rc 4 "the first run, interrupted"
    expect_in r/summary.json '"status": "interrupted"'
    ;;
  unbounded_requests_are_refused_with_the_cap_named)
    # the requests that hung or ran out of memory before their caps: each exits 2 at once
    # naming the cap; a file name that is no UTF-8 runs and its summary stays JSON
    straight caps 1 | sed 's/^duration_s: 1.5/duration_s: 0.3/' >s.yaml
    run "$wt" run s.yaml --out r -q
    expect_rc 0 "a short run"
    for size in 20000x20000 100000x100000; do
      run "$wt" render r --out v.mp4 --size $size
      expect_rc 2 "render --size $size"
      expect_in err.txt "render: --size $size: at most 8192 pixels a side and 7680x4320 pixels in all"
      if grep -q "Press Enter" out.txt err.txt; then fail "MuJoCo's default handler ran"; fi
    done
    run "$wt" plan s.yaml --out p --dt 1e-9
    expect_rc 2 "plan --dt 1e-9"
    expect_in err.txt "s.yaml: --dt 1e-09 s gives 3e+08 rows over 0.3 s: at most 1e+06 (raise --dt)"
    cat s.yaml - >prod.yaml <<YAML
sweep:
  reference.v_mps: {from: 0.1, to: 0.2, count: 1000}
monte_carlo:
  seed: 1
  count: 1000000
  vary:
    plant.occupant_kg: {uniform: [60, 100]}
YAML
    run "$wt" validate prod.yaml
    expect_rc 2 "1e9 runs of one file"
    expect_in err.txt "prod.yaml:[0-9]*:[0-9]*: monte_carlo.count = 1000000: sweep points x samples = 1000 x 1000000: at most 1000000 runs per file"
    bad=$(printf 'bad\377name.yaml')
    cp s.yaml "$bad"
    run "$wt" run "$bad" --out u -q
    expect_rc 0 "a run of a file whose name is no UTF-8"
    python3 -c 'import json, sys; json.load(open(sys.argv[1], encoding="utf-8"))' u/summary.json ||
      fail "summary.json of a file name that is no UTF-8 does not parse"
    ;;
  validate_loads_what_a_run_loads_and_locates_each_error)
    # models that are no chair, a deploy configuration that breaks a safety rule, families
    # without a reference or with a scalar monte_carlo: exit 2, at the scenario's line
    straight v 1 >s.yaml
    echo "# notes" >m.md
    : >empty.xml
    printf '<mujoco><worldbody><body name="x"' >cut.xml
    printf '<mujoco><worldbody/></mujoco>' >nochair.xml
    for m in m.md empty.xml cut.xml nochair.xml; do
      sed "s/^duration_s: 1.5/duration_s: 1.5\nmodel: $m/" s.yaml >mm.yaml
      run "$wt" validate mm.yaml
      expect_rc 2 "a model: $m"
      expect_in err.txt "^mm.yaml:3:8: model = .*$m: cannot be loaded: "
    done
    expect_in err.txt "model has no body named 'chassis'"
    sed 's/^  speed_limit_mps: 1.0 /  speed_limit_mps: 3.0 /' "$src/chair/config/chair.yaml" >unsafe.yaml
    sed -e 's/state_source: oracle/state_source: estimated/' -e 's/^expect: .*$/deploy: {mode: sil, config: unsafe.yaml}/' s.yaml >dep.yaml
    run "$wt" validate dep.yaml
    expect_rc 2 "a deploy.config over a safety rule"
    expect_in err.txt "^dep.yaml:7:29: deploy.config = .*unsafe.yaml: rejected by the chair runtime: .*unsafe.yaml:[0-9]*:[0-9]*: safety = {...}: speed limits must be stoppable"
    grep -v '^reference:' s.yaml | sed 's/^expect: .*$/sweep:\n  reference.v_mps: [0.1, 0.2]/' >noref.yaml
    run "$wt" validate noref.yaml
    expect_rc 2 "a sweep without a reference"
    expect_in err.txt "^noref.yaml:1:1: reference.type: is required (sweep point 0"
    sed 's/^expect: .*$/monte_carlo: 5/' s.yaml >mc.yaml
    run "$wt" validate mc.yaml
    expect_rc 2 "a scalar monte_carlo"
    expect_in err.txt "^mc.yaml:7:14: monte_carlo = 5: must be a mapping of keys to values"
    if grep -q ":0:0:" err.txt; then fail "an error at line 0"; fi
    ;;
  unknown_command_is_named)
    run "$wt" frobnicate x.yaml
    expect_rc 2 "an unknown command"
    expect_in err.txt "wheeltwin: unknown command 'frobnicate'"
    ;;
  every_help_goes_to_stdout_and_exits_0)
    for sub in "" run validate batch merge compare tune controllers render mesh plan log replay; do
      # shellcheck disable=SC2086
      run "$wt" $sub --help
      expect_rc 0 "wheeltwin $sub --help"
      expect_in out.txt "^Exit codes: 0 ok"
      [ ! -s err.txt ] || fail "wheeltwin $sub --help: wrote to stderr: $(cat err.txt)"
    done
    run "$wt" --version
    expect_rc 0 "wheeltwin --version"
    expect_in out.txt "wheeltwin 0.1.0"
    ;;
  metric_figure_names_are_checked_before_the_batch_runs)
    run "$wt" batch "$src/scenarios/sweeps/straight_speed_gain.yaml" --out b -q \
      --metric-figure rms_pos_err:controller.gains.k_x
    expect_rc 2 "an unknown metric"
    expect_in err.txt "unknown metric rms_pos_err (metrics: "
    expect_in err.txt "rms_position_error_m"
    [ ! -e b/runs ] || fail "runs were started before the figure was checked"
    run "$wt" batch "$src/scenarios/sweeps/straight_speed_gain.yaml" --out b -q \
      --metric-figure rms_position_error_m:controller.gains.k_y
    expect_rc 2 "an unknown parameter"
    expect_in err.txt "unknown parameter controller.gains.k_y"
    expect_in err.txt "controller.gains.k_x"
    ;;
  render_label_count_must_match_the_runs)
    straight loose 10 >loose.yaml
    "$wt" run loose.yaml --out r -q || fail "run loose.yaml"
    run "$wt" render r --out v.mp4 --label a --label b
    expect_rc 2 "two labels for one run"
    expect_in err.txt "render: --label given 2 times for 1 runs"
    [ ! -e v.mp4 ] || fail "rendered despite the label count"
    ;;
  plan_works_on_a_sweeps_base_scenario)
    run "$wt" plan "$src/scenarios/sweeps/straight_speed_gain.yaml" --out p --no-figure
    expect_rc 0 "plan of a sweep file"
    expect_in out.txt "planning its base scenario"
    [ -s p/plan.csv ] || fail "no plan.csv"
    ;;
  validate_knows_tuning_and_gains_files)
    run "$wt" validate "$src/scenarios/tuning/slip_backstepping_t51.yaml"
    expect_rc 0 "validate of the bundled tuning file"
    expect_in out.txt "ok (tuning file: law backstepping_slip, 7 tuned gains"
    printf 'law: kanayama\ngains: {k_x: 2}\n' >g.yaml
    run "$wt" validate g.yaml
    expect_rc 0 "validate of a gains file"
    expect_in out.txt "g.yaml: ok (gains file: law kanayama, 1 gains)"
    printf 'law: kanayama\ngains: {k_x: 200}\n' >bad.yaml
    run "$wt" validate bad.yaml
    expect_rc 2 "validate of a bad gains file"
    expect_in err.txt "bad.yaml:2:14: gains.k_x = 200: must be in \[0, 100\]"
    ;;
  gains_round_trip_tune_scenario_sil_runtime)
    # tune a tiny set, load best_gains.yaml in a scenario, run it through the SIL runtime,
    # and start the chair's runtime with the same file
    cat >set.yaml <<YAML
name: set
duration_s: 1.5
initial_pose: {x_m: 0.0, y_m: 0.03, heading_deg: 0}
reference: {type: constant, v_mps: 0.2, w_radps: 0.0, start: {x_m: 0, y_m: 0, heading_deg: 0}}
controller: {type: kanayama, state_source: estimated}
road: {friction: 0.8}
YAML
    cat >tune.yaml <<YAML
name: tiny
scenarios: [set.yaml]
gains:
  k_y: {min: 1, max: 8}
  k_th: {min: 1, max: 8}
algorithm: sbplx
budget: 4
seed: 1
YAML
    run "$wt" tune tune.yaml --out t -j 1
    expect_rc 0 "tune of a tiny set"
    expect_in t/best_gains.yaml "^law: kanayama$"
    k_y="$(sed -n 's/^  k_y: //p' t/best_gains.yaml)"
    [ -n "$k_y" ] || fail "best_gains.yaml has no k_y"
    # on the reference from the start: the runtime follows speeds, so an offset start would be
    # refused as infeasible (docs/deployed-runs.md)
    cat >sil.yaml <<YAML
name: sil_with_tuned_gains
duration_s: 1.5
initial_pose: {x_m: 0.0, y_m: 0.0, heading_deg: 0}
reference: {type: constant, v_mps: 0.2, w_radps: 0.0, start: {x_m: 0, y_m: 0, heading_deg: 0}}
controller: {type: kanayama, state_source: estimated, gains: t/best_gains.yaml}
road: {friction: 0.8}
deploy: {config: $src/chair/config/chair.yaml}
YAML
    run "$wt" run sil.yaml --deploy sil --out s -q
    expect_rc 0 "SIL run with the tuned gains"
    expect_in s/summary.json '"deploy": "sil"'
    # the very number the tuner wrote (JSON writes the shortest text of the same double)
    sil_k_y="$(sed -n 's/^ *"k_y": \([-0-9.e+]*\),*$/\1/p' s/summary.json)"
    awk -v a="$k_y" -v b="$sil_k_y" 'BEGIN { exit !(a + 0 == b + 0 && b != "") }' ||
      fail "SIL ran k_y = '$sil_k_y', the tuner wrote $k_y"
    expect_in s/summary.json "best_gains.yaml"
    run "$ctl" --config "$src/chair/config/chair.yaml" --gains t/best_gains.yaml --duration 0.3 \
      --fifo-priority 1
    expect_rc 0 "the runtime with the tuned gains"
    expect_in err.txt "gains from t/best_gains.yaml (--gains)"
    expect_in err.txt "  k_y = $k_y"
    # the same file claimed by another law: refused by the scenario and the runtime
    sed 's/^law: kanayama$/law: backstepping_slip/' t/best_gains.yaml >t/other.yaml
    sed 's|t/best_gains.yaml|t/other.yaml|' sil.yaml >other.yaml
    run "$wt" validate other.yaml
    expect_rc 2 "a scenario naming gains of another law"
    expect_in err.txt "other.yaml:[0-9]*:6: law = backstepping_slip: these gains belong to law"
    run "$ctl" --config "$src/chair/config/chair.yaml" --gains t/other.yaml --duration 0.3
    expect_rc 2 "the runtime given gains of another law"
    expect_in err.txt "t/other.yaml:[0-9]*:6: law = backstepping_slip: "
    ;;
  interrupted_run_writes_its_outputs_with_status_interrupted)
    # a 600 s run stopped by SIGINT once it has simulated a while: it ends at once, exit 4,
    # and keeps everything up to that instant
    sed -e 's/duration_s: 1.5/duration_s: 600/' -e 's/^expect: .*$//' <<YAML >long.yaml
$(straight long 1)
YAML
    timeout 120 "$wt" run long.yaml --out r -q </dev/null >out.txt 2>err.txt &
    pid=$!
    i=0
    while [ ! -s r/.wheeltwin.lock ] && [ ! -e r/.wheeltwin.lock ] && [ $i -lt 100 ]; do
      sleep 0.1
      i=$((i + 1))
    done
    sleep 2
    kill -INT "$pid"
    wait "$pid"
    rc=$?
    expect_rc 4 "a run stopped by SIGINT"
    expect_in r/summary.json '"status": "interrupted"'
    expect_in r/summary.json 'interrupted by SIGINT or SIGTERM at t = '
    rows=$(wc -l <r/timeseries.csv)
    [ "$rows" -gt 10 ] || fail "timeseries.csv holds $rows lines"
    last=$(tail -1 r/timeseries.csv | cut -d, -f1)
    awk -v t="$last" 'BEGIN { exit !(t > 0 && t < 600) }' || fail "last row at t = $last"
    [ "$(wc -l <r/replay.csv)" -eq "$rows" ] || fail "replay.csv and timeseries.csv differ in rows"
    ;;
  *)
    fail "unknown case"
    ;;
esac
echo "ok ($case_name)"
