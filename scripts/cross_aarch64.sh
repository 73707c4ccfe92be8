#!/usr/bin/env bash
# The aarch64 build of the chair's software: one cross tree (the controller library, its tests,
# the replay program and the runtime wheeltwin-controller, WHEELTWIN_LAYERS=runtime, no MuJoCo)
# with Debian's g++-aarch64-linux-gnu, run under qemu-user.
#   scripts/cross_aarch64.sh [TREE]                    all of the below (default TREE:
#                                                      build-aarch64 in the repo root)
#   scripts/cross_aarch64.sh build TREE [package]      install what is missing, configure and
#                                                      build (package: the runtime and the
#                                                      library only, no tests)
#   scripts/cross_aarch64.sh test TREE [SHARD COUNT]   the library's tests under qemu-aarch64
#                                                      (GoogleTest shard SHARD of COUNT)
#   scripts/cross_aarch64.sh replay TREE HOST_REPLAY   one recorded input trace played by the
#                                                      x86-64 replay_trace HOST_REPLAY and the
#                                                      aarch64 one; torques within 1e-12 N m
# Exit status 0 when everything passed; the CTest tests of label aarch64 call the steps.
set -euo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
jobs="${WHEELTWIN_JOBS:-2}"
toolchain="$repo/controllers/cmake/aarch64-toolchain.cmake"
# the multiarch arm64 system (libc6:arm64 and the packages setup.sh installs) as the guest's
# root; see controllers/cmake/aarch64-toolchain.cmake for why not /usr/aarch64-linux-gnu
qemu=(qemu-aarch64 -L /)
# torques of the two architectures agree to this [N m] (see the replay step)
replay_tolerance_Nm=1e-12

# Debian 12's libyaml-cpp-dev cannot be installed for arm64 beside the host's (not Multi-Arch:
# same), so its arm64 build is unpacked into the tree; the shared library itself is the
# installed libyaml-cpp0.7:arm64
yaml_cpp_arm64() {
  local deps="$1/deps"
  local config="$deps/root/usr/lib/aarch64-linux-gnu/cmake/yaml-cpp"
  if [ ! -f "$config/yaml-cpp-config.cmake" ]; then
    mkdir -p "$deps/debs"
    (cd "$deps/debs" && { apt-get download -qq libyaml-cpp-dev:arm64 libyaml-cpp0.7:arm64 2>/dev/null ||
      { apt-get update -qq && apt-get download -qq libyaml-cpp-dev:arm64 libyaml-cpp0.7:arm64; }; })
    for deb in "$deps"/debs/*.deb; do dpkg-deb -x "$deb" "$deps/root"; done
  fi
  echo "$config"
}

build() {
  local tree="$1" what="${2:-all}"
  "$repo/scripts/setup.sh" aarch64
  mkdir -p "$tree"
  tree="$(realpath "$tree")"
  local yaml_dir
  yaml_dir="$(yaml_cpp_arm64 "$tree")"
  if [ ! -f "$tree/build.ninja" ]; then
    cmake -S "$repo" -B "$tree" -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_TOOLCHAIN_FILE="$toolchain" -DWHEELTWIN_LAYERS=runtime \
      -DWHEELTWIN_BUILD_TESTS=OFF -DWHEELTWIN_BUILD_BENCH=OFF -DWHEELTWIN_LIBRARY_TESTS_ONLY=ON \
      -Dyaml-cpp_DIR="$yaml_dir" >/dev/null
  fi
  local targets=(wheeltwin-controller wheeltwin_controllers)
  if [ "$what" != package ]; then targets+=(test_controllers replay_trace); fi
  echo "cross_aarch64: building ${targets[*]} for aarch64 in $tree" >&2
  cmake --build "$tree" -j "$jobs" --target "${targets[@]}" >"$tree/build.log" 2>&1 ||
    { tail -40 "$tree/build.log" >&2; return 1; }
  # every executable is an aarch64 ELF
  local f
  for f in "$tree/bin/wheeltwin-controller" "$tree"/bin/test_controllers "$tree"/bin/replay_trace; do
    [ -e "$f" ] || continue
    readelf -h "$f" | grep -q 'Machine:.*AArch64' || { echo "cross_aarch64: $f is not aarch64" >&2; return 1; }
  done
}

run_tests() {
  local tree="$1" shard="${2:-0}" count="${3:-1}"
  echo "cross_aarch64: test_controllers shard $shard of $count under qemu-aarch64" >&2
  GTEST_SHARD_INDEX="$shard" GTEST_TOTAL_SHARDS="$count" \
    "${qemu[@]}" "$tree/bin/test_controllers" --gtest_brief=1
}

# one trace, recorded on the host, played on both architectures: every law with both state
# sources over 1000 periods of a closed-loop run on the slip plant
replay() {
  local tree="$1" host_replay="$2"
  local work="$tree/replay"
  mkdir -p "$work"
  "$host_replay" record "$work/trace.txt"
  "$host_replay" play "$work/trace.txt" "$work/torques_x86_64.txt"
  "${qemu[@]}" "$tree/bin/replay_trace" play "$work/trace.txt" "$work/torques_aarch64.txt"
  "$host_replay" compare "$work/torques_x86_64.txt" "$work/torques_aarch64.txt" \
    "$replay_tolerance_Nm"
}

# the host's replay program for the all-in-one run: the library alone, built for the host
host_replay() {
  local tree="$1"
  cmake -S "$repo/controllers" -B "$tree/host" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DWHEELTWIN_CONTROLLERS_TESTS=ON >/dev/null
  cmake --build "$tree/host" -j "$jobs" --target replay_trace >/dev/null
  echo "$tree/host/replay_trace"
}

case "${1:-}" in
  build) build "$2" "${3:-all}" ;;
  test) run_tests "$2" "${3:-0}" "${4:-1}" ;;
  replay) replay "$2" "$3" ;;
  *)
    tree="$(realpath -m "${1:-$repo/build-aarch64}")"
    build "$tree"
    tests_ok=1
    run_tests "$tree" || tests_ok=0
    replay_ok=1
    replay "$tree" "$(host_replay "$tree")" || replay_ok=0
    if [ "$tests_ok" -eq 1 ] && [ "$replay_ok" -eq 1 ]; then
      echo "cross_aarch64: passed" >&2
      exit 0
    fi
    echo "cross_aarch64: FAILED (tests under qemu ok: $tests_ok, replay within" \
      "$replay_tolerance_Nm N m: $replay_ok)" >&2
    exit 1
    ;;
esac
