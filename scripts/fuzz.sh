#!/usr/bin/env bash
# Builds the libFuzzer targets in chair/fuzz/ (the chair's parsers) and tests/fuzz/ (the
# twin's loaders) with clang under ASan and UBSan and runs each for a
# bounded time (a hang: one input over 5 s; leaks: LeakSanitizer). Every source is compiled once
# into an object, nproc at a time, then the five targets are linked from the objects. Installs
# clang and its runtime from Debian when missing.
#   scripts/fuzz.sh [seconds per target (default 60)] [build dir (default build-fuzz)]
set -euo pipefail

seconds="${1:-60}"
root="$(cd "$(dirname "$0")/.." && pwd)"
out="${2:-$root/build-fuzz}"

# compiler: Debian's clang with the compiler-rt fuzzer and sanitizer runtimes
if ! command -v clang++ >/dev/null || ! dpkg-query -W -f='${Status}' libclang-rt-dev 2>/dev/null |
    grep -q "install ok installed"; then
  sudo_cmd=()
  [ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
  echo "fuzz: installing clang libclang-rt-dev" >&2
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends \
    clang libclang-rt-dev >/dev/null
fi

mkdir -p "$out/obj"
jobs="$(nproc)"
include=(-I"$root/chair/runtime/include" -I"$root/chair/runtime" -I"$root/chair/gains/include"
  -I"$root/src/common/include" -I"$root/controllers/include" -I"$root/chair/input/include"
  -I"$root/src/scenario/include" -I"$root/src/batch/include" -I"$root/src/tune/include"
  -I/usr/include/eigen3)
defines=(-DWHEELTWIN_MODEL_DIR="\"$root/models\"" -DWHEELTWIN_SOURCE_DIR="\"$root\"")
common=(-std=c++20 -O1 -g -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
runtime_src="$root/chair/runtime"
mapfile -t control_src < <(find "$root/controllers/src" -name '*.cpp' | sort)
mapfile -t input_src < <(find "$root/chair/input" -name '*.cpp' | sort)
mapfile -t scenario_src < <(find "$root/src/scenario" -name '*.cpp' | sort)

# each target's sources (libraries after the --)
frame_src=("$root/chair/fuzz/fuzz_frame.cpp" "$runtime_src/frame.cpp" "$runtime_src/payloads.cpp"
  "$runtime_src/link_session.cpp" -- -lsodium)
config_src=("$root/chair/fuzz/fuzz_config.cpp" "$runtime_src/runtime_config.cpp"
  "$runtime_src/safety_supervisor.cpp" "$runtime_src/sensor_monitor.cpp"
  "$root/chair/gains/gains_file.cpp" "${control_src[@]}" "${input_src[@]}" -- -lyaml-cpp)
scenario_target_src=("$root/tests/fuzz/fuzz_scenario.cpp" "${scenario_src[@]}"
  "$root/chair/gains/gains_file.cpp" "${control_src[@]}" "${input_src[@]}" -- -lyaml-cpp -lsodium)
tuning_src=("$root/tests/fuzz/fuzz_tuning.cpp" "$root/src/tune/tune_spec.cpp"
  "$root/src/batch/run_plan.cpp" "$root/src/batch/key_path.cpp" "${scenario_src[@]}"
  "$root/chair/gains/gains_file.cpp" "${control_src[@]}" "${input_src[@]}" -- -lyaml-cpp -lsodium)
log_src=("$root/chair/fuzz/fuzz_log.cpp" "$runtime_src/log_reader.cpp" "$runtime_src/log_format.cpp"
  "$runtime_src/log_writer.cpp" "$runtime_src/log_summary.cpp" -- -lpthread)

# the object of a source: its repository path with / as _
object_of() {
  local rel="${1#"$root"/}"
  printf '%s/obj/%s.o' "$out" "${rel//\//_}"
}

# at most $jobs commands at a time: start() runs one in the background, finish() waits for all
failed=0
running=0
start() {
  if [ "$running" -ge "$jobs" ]; then
    wait -n || failed=1
    running=$((running - 1))
  fi
  "$@" &
  running=$((running + 1))
}
finish() {
  while [ "$running" -gt 0 ]; do
    wait -n || failed=1
    running=$((running - 1))
  done
  if [ "$failed" -ne 0 ]; then
    echo "fuzz: the sanitizer build failed" >&2
    exit 1
  fi
}

# objects: every source once, instrumented for the fuzzer but without its main
compile() {
  clang++ "${common[@]}" -fsanitize=fuzzer-no-link,address,undefined "${include[@]}" \
    "${defines[@]}" -c "$1" -o "$(object_of "$1")"
}
mapfile -t all_src < <(printf '%s\n' "${frame_src[@]}" "${config_src[@]}" \
  "${scenario_target_src[@]}" "${tuning_src[@]}" "${log_src[@]}" | grep '\.cpp$' | sort -u)
for src in "${all_src[@]}"; do start compile "$src"; done
finish
echo "fuzz: compiled ${#all_src[@]} sources, $jobs at a time" >&2

# one binary per target
link() {
  local target="$1"
  shift
  local objects=() libs=() seen_libs=0
  for a in "$@"; do
    if [ "$a" = "--" ]; then
      seen_libs=1
    elif [ "$seen_libs" = 1 ]; then
      libs+=("$a")
    else
      objects+=("$(object_of "$a")")
    fi
  done
  clang++ "${common[@]}" -fsanitize=fuzzer,address,undefined -o "$out/$target" "${objects[@]}" \
    "${libs[@]}"
}
start link fuzz_frame "${frame_src[@]}"
start link fuzz_config "${config_src[@]}"
start link fuzz_scenario "${scenario_target_src[@]}"
start link fuzz_tuning "${tuning_src[@]}"
start link fuzz_log "${log_src[@]}"
finish

# bounded runs, each on a scratch copy of its seed corpus
status=0
for target in fuzz_frame fuzz_config fuzz_scenario fuzz_tuning fuzz_log; do
  corpus="$out/corpus_${target#fuzz_}"
  mkdir -p "$corpus"
  cp -n "$root/chair/fuzz/corpus/${target#fuzz_}/"* "$corpus/" 2>/dev/null || true
  echo "fuzz: $target for ${seconds} s" >&2
  if ! "$out/$target" -max_total_time="$seconds" -max_len=4096 -timeout=5 -print_final_stats=1 \
      -artifact_prefix="$out/$target-" "$corpus" 2>"$out/$target.log"; then
    echo "fuzz: $target FAILED, see $out/$target.log" >&2
    status=1
  fi
  grep -E "^(stat::number_of_executed_units|stat::peak_rss_mb)|^#[0-9]+ +DONE" "$out/$target.log" >&2 || true
done
exit $status
