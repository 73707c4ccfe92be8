#!/bin/sh
# wheeltwin stability end to end on one short test (a 2 s full-speed circle start on the flat
# through SIL: table, figure, one video), and its bad input located.
# usage: stability_cli.sh WHEELTWIN SOURCE_DIR
set -u
wt=$1
src=$2
fail() { echo "FAIL: $*"; exit 1; }
rm -rf stab_cli
"$wt" stability "$src/scenarios/stability/lateral_circle_flat.yaml" --set duration_s=2 \
  --out stab_cli --videos 1 --size 320x240 --fps 5 --png-fallback -q > stab_cli.out 2>&1 ||
  fail "stability exited $?: $(cat stab_cli.out)"
head -1 stab_cli/stability.csv | grep -q '^test,variant,slope_deg,status,class,score,' ||
  fail "stability.csv header"
grep -q '^lateral-circle-flat,,0,ok,no wheel lift,3,' stab_cli/stability.csv ||
  fail "the 2 s circle start on the flat: $(sed -n 2p stab_cli/stability.csv)"
grep -q '| lateral-circle-flat | - | 0 | no wheel lift | 3 |' stab_cli/stability.md || fail "stability.md"
grep -q '"score": 3' stab_cli/stability.json || fail "stability.json"
test -s stab_cli/fig_min_load_lateral-circle-flat.png || fail "no lowest-load figure"
test -s stab_cli/runs/lateral-circle-flat_0deg/video.mp4 ||
  test -d stab_cli/runs/lateral-circle-flat_0deg/video_frames || fail "no video of the worst test"
grep -q 'fn_caster_r_N' stab_cli/runs/lateral-circle-flat_0deg/timeseries.csv || fail "caster loads"
# the circle asks for 1 m/s at once while the chair stands: outside the limits
grep -q '"reference_feasible": 0' stab_cli/runs/lateral-circle-flat_0deg/summary.json ||
  fail "reference_feasible"

# bad input: a --set without =, a key that is no key path, an invalid value at its line, a
# gains file of another law, a missing input
"$wt" stability "$src/scenarios/stability/lateral_circle_flat.yaml" --set duration_s --out x 2> e1.txt
test $? -eq 2 && grep -q 'expected KEY=VALUE' e1.txt || fail "--set without =: $(cat e1.txt)"
"$wt" stability "$src/scenarios/stability/lateral_circle_flat.yaml" --set duration_s=-1 --out x 2> e2.txt
test $? -eq 2 && grep -q 'lateral_circle_flat.yaml:[0-9]*:[0-9]*: duration_s = -1: must be in' e2.txt ||
  fail "bad value: $(cat e2.txt)"
printf 'law: backstepping_slip\ngains: {k_x: 2}\n' > other_law.yaml
"$wt" stability "$src/scenarios/stability/lateral_circle_flat.yaml" --gains other_law.yaml --out x 2> e3.txt
test $? -eq 2 && grep -q 'backstepping_slip' e3.txt || fail "gains of another law: $(cat e3.txt)"
"$wt" stability no_such_folder --out x 2> e4.txt
test $? -eq 2 && grep -q 'no_such_folder' e4.txt || fail "missing input: $(cat e4.txt)"
echo "stability cli ok"
