#!/bin/sh
# Flight logs as a user makes and reads them: the runtime on the simulated chair with --log,
# the twin's plain and SIL runs with --log, `wheeltwin log info|export`, a cut log and a file
# that is not a log. Usage: log_roundtrip.sh WHEELTWIN WHEELTWIN_CONTROLLER SCENARIO
set -eu
wt=$1
ctl=$2
scenario=$3
dir=log_roundtrip
rm -rf "$dir" && mkdir -p "$dir"

# the runtime: 2 s at 200 Hz into a new file in a directory (--sim where the CLI asks for it)
sim=""
if "$ctl" --help 2>&1 | grep -qE -- "--sim([^-]|$)"; then sim="--sim"; fi
"$ctl" $sim --duration 2 --sim-joystick 0.5 --log "$dir/chair/" > "$dir/ctl.out" 2>&1
grep -q "flight log: 400 records written, 0 lost" "$dir/ctl.out"
log=$(ls "$dir"/chair/flight-*.wtlog)
"$wt" log info "$log" > "$dir/info.txt"
grep -q "source runtime" "$dir/info.txt"
grep -q "records 400 (seq 0..399)" "$dir/info.txt"
grep -q "records lost 0 (writer's count 0, sequence gaps 0), CRC errors 0" "$dir/info.txt"
grep -q "closed cleanly yes" "$dir/info.txt"
grep -q "cleared startup" "$dir/info.txt"

# export: one CSV row per record, the config beside it
"$wt" log export "$log" --csv "$dir/export" > /dev/null
test "$(wc -l < "$dir/export/log.csv")" -eq 401
head -1 "$dir/export/log.csv" | grep -q "^t_s,cycle,wake_late_us,step_us,deadline_misses,"
grep -q '"records_lost": 0' "$dir/export/log.json"

# a copy cut inside its last record: read to the last whole one, exit 1, said so
size=$(wc -c < "$log")
head -c $((size - 40)) "$log" > "$dir/cut.wtlog"
status=0
"$wt" log info "$dir/cut.wtlog" > "$dir/cut.txt" || status=$?
test "$status" -eq 1
grep -q "records 399 " "$dir/cut.txt"
grep -q "closed cleanly no" "$dir/cut.txt"

# not a log: exit 2 with the reason
status=0
"$wt" log info "$dir/export/log.csv" 2> "$dir/notlog.txt" || status=$?
test "$status" -eq 2
grep -q "not a wheeltwin flight log" "$dir/notlog.txt"

# the twin, plain and SIL: the same format, one record per control period, truth appended
"$wt" run "$scenario" --out "$dir/plain" -q --log "$dir/plain.wtlog"
"$wt" log info "$dir/plain.wtlog" > "$dir/plain.txt"
grep -q "source twin," "$dir/plain.txt"
"$wt" run "$scenario" --out "$dir/sil" -q --deploy sil --log "$dir/sil.wtlog"
"$wt" log export "$dir/sil.wtlog" --csv "$dir/sil_export" --figures > /dev/null
grep -q '"source": "twin-sil"' "$dir/sil_export/log.json"
head -1 "$dir/sil_export/log.csv" | grep -q ",true_x_m,true_y_m,"
test -s "$dir/sil_export/fig_log.png"
echo "log round trip: ok"
