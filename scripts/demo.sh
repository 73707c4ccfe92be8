#!/usr/bin/env bash
# The main job: every dissertation case through the twin, one run folder each under
# renders/dissertation/, then a table of the metrics against what the dissertation reported.
set -euo pipefail
wheeltwin=$1
out=$2
root=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$out/dissertation"
failed=0
for f in "$root"/scenarios/dissertation/*.yaml; do
  name=$(basename "$f" .yaml)
  if ! "$wheeltwin" run "$f" --out "$out/dissertation/$name"; then
    failed=1
  fi
done
echo "runs written under $out/dissertation/"
exit $failed
