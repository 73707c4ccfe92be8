#!/bin/sh
# The batch command line: --dry-run listings of sweeps, Monte Carlo and shards, the plain
# commands refusing sweep files, compare's table and merge's gap detection.
# usage: cli_batch.sh WHEELTWIN SWEEPS_DIR (in a scratch folder)
set -eu
wt=$1
dir=$2
fail() { echo "FAIL: $*"; exit 1; }

"$wt" batch "$dir/straight_speed_gain.yaml" --dry-run > dry.txt
cat dry.txt
grep -q "^6 runs$" dry.txt || fail "the sweep should list 6 runs"
grep -q "^dry run: 6 runs, 18 s simulated, 18000 physics steps, 1806 log rows$" dry.txt ||
  fail "the dry run should sum the runs' simulated time, steps and rows"
grep -q "^projected output: at most [0-9.]* MB (timeseries.csv" dry.txt ||
  fail "the dry run should project the output size"
grep -q "^caps: runs 6 of 1000000 per file" dry.txt || fail "the dry run should name the caps"
grep -q "point 5 sample -1: reference.v_mps=0.4, controller.gains.k_x=3" dry.txt ||
  fail "the last sweep point should be v=0.4, k_x=3"
"$wt" batch "$dir/occupant_monte_carlo.yaml" --dry-run | grep -q "^16 runs$" ||
  fail "Monte Carlo: 2 zipped points x 8 samples"
"$wt" batch "$dir" --dry-run | grep -q "^22 runs$" || fail "the folder should list 22 runs"
n=0
for k in 0 1 2 3; do
  c=$("$wt" batch "$dir" --dry-run --shard $k/4 | tail -1 | cut -d' ' -f1)
  n=$((n + c))
done
[ $n -eq 22 ] || fail "the 4 shares should hold 22 runs, got $n"
SLURM_ARRAY_TASK_ID=3 SLURM_ARRAY_TASK_COUNT=4 "$wt" batch "$dir" --dry-run | grep -q "in share 3/4 of 22" ||
  fail "the share should come from SLURM_ARRAY_TASK_ID/COUNT"

rc=0
"$wt" validate "$dir/straight_speed_gain.yaml" > validate.txt 2>&1 || rc=$?
[ $rc -eq 0 ] && grep -q "ok (6 runs)" validate.txt || fail "validate should expand and check the sweep's 6 runs"
rc=0
"$wt" batch "$dir/straight_speed_gain.yaml" --shard 4/4 --dry-run 2> shard.txt || rc=$?
[ $rc -eq 2 ] || fail "a bad --shard should exit 2"

# two shares of four, merged: the gaps are found (exit 4)
rm -rf part
"$wt" batch "$dir/straight_speed_gain.yaml" --out part --shard 0/4 -q
"$wt" batch "$dir/straight_speed_gain.yaml" --out part --shard 2/4 -q
rc=0
"$wt" merge part > merge.txt 2>&1 || rc=$?
cat merge.txt
[ $rc -eq 4 ] && grep -q "missing: " merge.txt || fail "merge should report the missing shares"
"$wt" compare part part | grep -q "rms_position_error_m" || fail "compare should print metrics"
echo PASS
