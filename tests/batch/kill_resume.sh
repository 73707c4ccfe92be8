#!/bin/sh
# Kills a batch with SIGKILL mid-way and reruns the same command: no finished run is lost
# or repeated, and the results equal those of an uninterrupted batch. Then the same with
# SIGTERM, which finishes the runs in flight, writes the results and exits 4.
# usage: kill_resume.sh WHEELTWIN SWEEP.yaml (in a scratch folder)
set -eu
wt=$1
sweep=$2
rm -rf ref killed termed
"$wt" batch "$sweep" --out ref --jobs 2 -q
total=$(ls ref/runs | wc -l)

# wait until at least n runs of folder $1 are complete
wait_done() {
  i=0
  while [ "$(ls "$1"/runs/*/summary.json 2>/dev/null | wc -l)" -lt "$2" ]; do
    sleep 0.02
    i=$((i + 1))
    if [ $i -gt 6000 ]; then echo "FAIL: no run finished in time"; return 1; fi
  done
}

# SIGKILL after two finished runs
"$wt" batch "$sweep" --out killed --jobs 1 -q &
pid=$!
wait_done killed 2
kill -KILL $pid
wait $pid 2>/dev/null || true
done_before=$(ls killed/runs/*/summary.json | wc -l)
if [ "$done_before" -ge "$total" ]; then echo "FAIL: the batch ended before the kill"; exit 1; fi
stat -c '%n %i' killed/runs/*/summary.json | sort > finished_before_kill.txt

"$wt" batch "$sweep" --out killed --jobs 2 > resume.txt
cat resume.txt
grep -q "$total runs: $done_before already done, $((total - done_before)) ran now, 0 failed" resume.txt ||
  { echo "FAIL: resume did not pick up exactly the unfinished runs"; exit 1; }
# repeated nothing: every summary finished before the kill is the same file (same inode)
stat -c '%n %i' $(cut -d' ' -f1 finished_before_kill.txt) | sort | cmp - finished_before_kill.txt ||
  { echo "FAIL: a finished run was redone"; exit 1; }
# lost nothing, duplicated nothing, same results
[ "$(ls killed/runs | wc -l)" -eq "$total" ] || { echo "FAIL: run folders differ"; exit 1; }
[ "$(tail -n +2 killed/results.csv | cut -d, -f1 | sort -u | wc -l)" -eq "$total" ] ||
  { echo "FAIL: results rows are not one per run"; exit 1; }
[ "$(tail -n +2 killed/results.csv | wc -l)" -eq "$total" ] || { echo "FAIL: duplicated rows"; exit 1; }
cmp ref/results.csv killed/results.csv || { echo "FAIL: results differ from the uninterrupted batch"; exit 1; }
cmp ref/points.csv killed/points.csv || { echo "FAIL: points differ"; exit 1; }

# SIGTERM: stops starting runs, writes partial results, exits 4; a rerun completes
"$wt" batch "$sweep" --out termed --jobs 1 -q &
pid=$!
wait_done termed 1
kill -TERM $pid
rc=0
wait $pid || rc=$?
[ $rc -eq 4 ] || [ "$(ls termed/runs/*/summary.json | wc -l)" -eq "$total" ] ||
  { echo "FAIL: SIGTERM gave exit code $rc, expected 4"; exit 1; }
test -s termed/results.csv || { echo "FAIL: no partial results after SIGTERM"; exit 1; }
"$wt" batch "$sweep" --out termed --jobs 2 -q
cmp ref/results.csv termed/results.csv || { echo "FAIL: results after SIGTERM and resume differ"; exit 1; }
echo "PASS: $total runs, $done_before finished before SIGKILL, none lost or repeated"
