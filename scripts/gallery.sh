#!/usr/bin/env bash
# Regenerates the video stills of renders/gallery/: for each pair of runs below (dissertation
# cases and showcase paths, each against a variant), a side-by-side and an overlay video
# (1280x720, fast; FPS frames per second, default 10: a still at time t is the same at any
# rate), and from each video the frames at the start, mid-turn and end,
# scaled to 640 px wide.
#
#   scripts/gallery.sh WHEELTWIN [WORK_DIR]
#
# WORK_DIR (default: a temporary folder) keeps the runs and videos. Needs ffmpeg.
set -euo pipefail
wheeltwin=$(realpath "$1")
root=$(cd "$(dirname "$0")/.." && pwd)
work=${2:-$(mktemp -d /tmp/wheeltwin_gallery.XXXXXX)}
fps=${FPS:-10}  # a still at time t is the same frame at any frame rate
gallery=$root/renders/gallery
mkdir -p "$work/scenarios" "$work/runs" "$work/videos" "$gallery"

# a scenario file, or a variant of one: sed expressions applied to it
variant() {
  local name=$1 source=$2
  shift 2
  sed -e "" "$@" "$root/$source" >"$work/scenarios/$name.yaml"
}
run() {
  local name=$1
  # a run that misses an expectation (exit 1) is still a picture
  "$wheeltwin" run "$work/scenarios/$name.yaml" --out "$work/runs/$name" -q || [ $? -eq 1 ]
}

variant t41 scenarios/dissertation/T4.1_circle_no_slip.yaml -e 's/^name: .*/name: T4.1 backstepping/'
variant t41_kanayama_wet scenarios/dissertation/T4.1_circle_no_slip.yaml \
  -e 's/^name: .*/name: T4.1 kanayama wet/' -e 's/type: backstepping/type: kanayama/' \
  -e 's/^  friction: 2.0/  contact: lugre\n  theta: 1.5\n  patches: [{name: wet, theta: 3.0, rect: {x_min_m: -4, x_max_m: 0, y_min_m: -1, y_max_m: 4}}]/'
variant t51_kinematic scenarios/lugre/T5.1_slip_circle_theta2.yaml
variant t51_slip scenarios/lugre/T5.1_backstepping_slip_theta2.yaml
variant eight_dry scenarios/showcase/figure_eight.yaml
variant eight_wet scenarios/showcase/figure_eight.yaml -e 's/^name: .*/name: figure eight, theta 2/' \
  -e 's/^road: {contact: lugre, theta: 1.0}/road: {contact: lugre, theta: 2.0}/'
variant door_kanayama scenarios/showcase/corridor_doorway.yaml
variant door_backstepping scenarios/showcase/corridor_doorway.yaml \
  -e 's/^name: .*/name: corridor doorway, backstepping/' -e 's/type: kanayama/type: backstepping/'
for s in "$work"/scenarios/*.yaml; do run "$(basename "$s" .yaml)"; done

# pair name, first run, second run, their labels, the times of the three stills [s]
pair() {
  local name=$1 a=$2 b=$3 la=$4 lb=$5
  shift 5
  local times=("$@") tags=(start mid end)
  for layout in side_by_side overlay; do
    local video=$work/videos/${name}_$layout.mp4
    "$wheeltwin" render "$work/runs/$a" "$work/runs/$b" --out "$video" --layout "$layout" \
      --label "$la" --label "$lb" --size 1280x720 --fps "$fps" --quality fast
    for i in 0 1 2; do
      ffmpeg -loglevel error -y -ss "${times[$i]}" -i "$video" -frames:v 1 -vf scale=640:-2 \
        -compression_level 9 "$gallery/${name}_${layout}_${tags[$i]}.png"
    done
  done
}
pair t41 t41 t41_kanayama_wet "backstepping, dry" "kanayama, wet patch" 0.3 10 19.9
pair t51 t51_kinematic t51_slip "kanayama + servos" "backstepping with slip" 0.3 6 11.9
pair eight eight_dry eight_wet "theta 1" "theta 2" 0.3 9 23.9
pair door door_kanayama door_backstepping "kanayama" "backstepping" 0.3 9 15.9
du -ch "$gallery"/{t41,t51,eight,door}_*.png | tail -1
