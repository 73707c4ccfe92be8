#!/usr/bin/env bash
# Builds the libFuzzer targets in controllers/fuzz/ (the chair's parsers) and tests/fuzz/ (the
# twin's loaders) with clang under ASan and UBSan and runs each for a
# bounded time (a hang: one input over 5 s; leaks: LeakSanitizer). Installs clang and its runtime from Debian when missing.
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

mkdir -p "$out"
flags=(-std=c++20 -O1 -g -fno-omit-frame-pointer -fsanitize=fuzzer,address,undefined
  -fno-sanitize-recover=undefined -I"$root/controllers/runtime/include" -I"$root/controllers/runtime"
  -I"$root/controllers/gains/include" -I"$root/src/common/include" -I"$root/controllers/include"
  -I"$root/controllers/input/include" -I"$root/src/scenario/include" -I"$root/src/batch/include"
  -I"$root/src/tune/include"
  -I/usr/include/eigen3
  -DWHEELTWIN_MODEL_DIR="\"$root/models\"" -DWHEELTWIN_SOURCE_DIR="\"$root\"")
runtime_src="$root/controllers/runtime"
mapfile -t control_src < <(find "$root/controllers/src" -name '*.cpp' | sort)
mapfile -t input_src < <(find "$root/controllers/input" -name '*.cpp' | sort)
mapfile -t scenario_src < <(find "$root/src/scenario" -name '*.cpp' | sort)

# one binary per target, built side by side
clang++ "${flags[@]}" -o "$out/fuzz_frame" "$root/controllers/fuzz/fuzz_frame.cpp" \
  "$runtime_src/frame.cpp" "$runtime_src/payloads.cpp" "$runtime_src/link_session.cpp" \
  -lsodium &
frame_build=$!
clang++ "${flags[@]}" -o "$out/fuzz_config" "$root/controllers/fuzz/fuzz_config.cpp" \
  "$runtime_src/runtime_config.cpp" "$runtime_src/safety_supervisor.cpp" \
  "$runtime_src/sensor_monitor.cpp" "$root/controllers/gains/gains_file.cpp" "${control_src[@]}" \
  "${input_src[@]}" -lyaml-cpp &
config_build=$!
clang++ "${flags[@]}" -o "$out/fuzz_scenario" "$root/tests/fuzz/fuzz_scenario.cpp" \
  "${scenario_src[@]}" "$root/controllers/gains/gains_file.cpp" "${control_src[@]}" "${input_src[@]}" \
  -lyaml-cpp -lsodium
clang++ "${flags[@]}" -o "$out/fuzz_tuning" "$root/tests/fuzz/fuzz_tuning.cpp" \
  "$root/src/tune/tune_spec.cpp" "$root/src/batch/run_plan.cpp" "$root/src/batch/key_path.cpp" \
  "${scenario_src[@]}" "$root/controllers/gains/gains_file.cpp" "${control_src[@]}" "${input_src[@]}" \
  -lyaml-cpp -lsodium
clang++ "${flags[@]}" -o "$out/fuzz_log" "$root/controllers/fuzz/fuzz_log.cpp" "$runtime_src/log_reader.cpp" \
  "$runtime_src/log_format.cpp" "$runtime_src/log_writer.cpp" "$runtime_src/log_summary.cpp" \
  -lpthread
wait "$frame_build"
wait "$config_build"

# bounded runs, each on a scratch copy of its seed corpus
status=0
for target in fuzz_frame fuzz_config fuzz_scenario fuzz_tuning fuzz_log; do
  corpus="$out/corpus_${target#fuzz_}"
  mkdir -p "$corpus"
  # the chair's parsers' corpora in controllers/fuzz, the twin's loaders' in tests/fuzz
  cp -n "$root/controllers/fuzz/corpus/${target#fuzz_}/"* "$root/tests/fuzz/corpus/${target#fuzz_}/"* \
    "$corpus/" 2>/dev/null || true
  echo "fuzz: $target for ${seconds} s" >&2
  if ! "$out/$target" -max_total_time="$seconds" -max_len=4096 -timeout=5 -print_final_stats=1 \
      -artifact_prefix="$out/$target-" "$corpus" 2>"$out/$target.log"; then
    echo "fuzz: $target FAILED, see $out/$target.log" >&2
    status=1
  fi
  grep -E "^(stat::number_of_executed_units|stat::peak_rss_mb)|^#[0-9]+ +DONE" "$out/$target.log" >&2 || true
done
exit $status
