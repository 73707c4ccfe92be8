#!/usr/bin/env bash
# wheeltwin's front door. Every command first installs what is missing (scripts/setup.sh)
# and builds incrementally (Release, build/), so each works from a clean clone.
#   ./wheeltwin.sh demo    run the dissertation cases: metrics, figures, videos into renders/
#   ./wheeltwin.sh test    run the whole test suite (CTest)
#   ./wheeltwin.sh build   build only
#   ./wheeltwin.sh bench   run the benchmarks
set -euo pipefail
cd "$(dirname "$0")"
root=$(pwd)
build=${WHEELTWIN_BUILD_DIR:-$root/build}
jobs=${WHEELTWIN_JOBS:-$(nproc)}

setup() { "$root/scripts/setup.sh"; }

build() {
  setup
  if [ ! -f "$build/build.ninja" ]; then
    cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
  fi
  cmake --build "$build" -j "$jobs"
}

demo() {
  build
  "$root/scripts/demo.sh" "$build/bin/wheeltwin" "$root/renders"
}

run_tests() {
  build
  # the default suite; heavy suites are behind labels (see README: Tests)
  ctest --test-dir "$build" --output-on-failure -j "$jobs" -LE 'long|realtime' "$@"
}

bench() {
  build
  for b in "$build"/bin/bench_*; do
    [ -x "$b" ] && "$b"
  done
}

case "${1:-}" in
  demo) demo ;;
  test) shift; run_tests "$@" ;;
  build) build ;;
  bench) bench ;;
  *)
    echo "usage: $0 demo|test|build|bench" >&2
    exit 2
    ;;
esac
