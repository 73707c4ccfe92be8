#!/usr/bin/env bash
# The main job: every dissertation case through the twin (no-slip cases, LuGre cases at
# theta = 2, the real-chair experiments), one run folder each with figures under
# renders/dissertation/, a table of the metrics, and comparison videos.
# A run that ends diverged or tipped is a result, reported in the table; only a crash or
# invalid input fails the demo.
set -uo pipefail
wheeltwin=$1
out=$2
root=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$out/dissertation"
status=0
for f in "$root"/scenarios/dissertation/*.yaml "$root"/scenarios/lugre/*.yaml; do
  name=$(basename "$f" .yaml)
  if grep -q -E '^(sweep|monte_carlo):' "$f"; then
    # a sweep over a case (e.g. the robust laws under mass mismatch): a batch of its own
    "$wheeltwin" batch "$f" --out "$out/sweeps/$name" --quiet
  else
    "$wheeltwin" run "$f" --out "$out/dissertation/$name" --figures
  fi
  rc=$?
  if [ $rc -ge 2 ]; then status=$rc; fi
done

# comparison videos: top view with the reference ghost, HUD and error plot
video() {
  local file=$1
  shift
  echo "rendering $file"
  if ! "$wheeltwin" render "$@" --out "$out/$file" --size 1280x720 --fps 30 --quality fast; then
    status=3
  fi
}
d=$out/dissertation
video T5.1_kinematic_vs_slip_backstepping.mp4 "$d/T5.1_slip_circle_theta2" \
  "$d/T5.1_backstepping_slip_theta2" --label "kanayama + servos" --label "backstepping with slip"
video T5.2_endgame_vs_tracking_law.mp4 "$d/T5.2_point_stabilisation_theta2" \
  "$d/T5.2_kanayama_stalls_theta2" --label "switching end-game" --label "tracking law (stalls)"
video T4.1_circle.mp4 "$d/T4.1_circle_no_slip"

echo
printf '%-24s %-9s %10s %10s %10s  %s\n' case status rms_pos_m final_pos_m peak_tau expectations
for s in "$d"/*/summary.json; do
  name=$(basename "$(dirname "$s")")
  st=$(grep -m1 '"status"' "$s" | sed 's/.*: "\(.*\)".*/\1/')
  rms=$(grep -m1 '"rms_position_error_m"' "$s" | sed 's/.*: \([^,]*\).*/\1/')
  fin=$(grep -m1 '"final_position_error_m"' "$s" | sed 's/.*: \([^,]*\).*/\1/')
  tau=$(grep -m1 '"peak_torque_Nm"' "$s" | sed 's/.*: \([^,]*\).*/\1/')
  met=$(grep -m1 '"expectations_met"' "$s" | sed 's/.*: \([a-z]*\).*/\1/')
  printf '%-24.24s %-9s %10.4f %10.4f %10.1f  %s\n' "$name" "$st" "$rms" "$fin" "$tau" "$met"
done
echo "runs, figures and videos under $out/"
exit $status
