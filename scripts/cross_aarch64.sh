#!/usr/bin/env bash
# Cross-builds the controller library for aarch64, runs its test suite under qemu, and checks
# that an x86-64 and an aarch64 build give the same torques (within 1e-12 of the 60 N m
# torque limit) on the same recorded input trace.
#   scripts/cross_aarch64.sh [BUILD_DIR]      (default: build-aarch64 in the repo root)
# Installs g++-aarch64-linux-gnu and qemu-user via apt when missing (root or sudo). GoogleTest
# for arm64 is built from Debian's googletest sources in /usr/src/googletest. Exit status 0
# when everything passed; suitable as a CTest test (label aarch64).
set -euo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$(realpath -m "${1:-$repo/build-aarch64}")"
jobs="${WHEELTWIN_JOBS:-2}"
toolchain="$repo/controllers/cmake/aarch64-toolchain.cmake"
sysroot=/usr/aarch64-linux-gnu

# packages: the cross compiler, qemu-user and the GoogleTest sources, only when missing
packages=(g++-aarch64-linux-gnu qemu-user googletest cmake ninja-build libeigen3-dev)
missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -gt 0 ]; then
  sudo_cmd=()
  if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
  echo "cross_aarch64: installing ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

mkdir -p "$build"
cd "$build"

# googletest for arm64 from the Debian sources
if [ ! -f gtest-prefix/lib/cmake/GTest/GTestConfig.cmake ]; then
  echo "cross_aarch64: building GoogleTest for aarch64" >&2
  cmake -S /usr/src/googletest -B gtest-build -G Ninja -DCMAKE_TOOLCHAIN_FILE="$toolchain" \
    -DCMAKE_BUILD_TYPE=Release -DBUILD_GMOCK=OFF -DINSTALL_GTEST=ON \
    -DCMAKE_INSTALL_PREFIX="$build/gtest-prefix" >/dev/null
  cmake --build gtest-build -j "$jobs" >/dev/null
  cmake --install gtest-build >/dev/null
fi

# the library and its tests, cross-compiled; the host library for the replay comparison
echo "cross_aarch64: building the controller library (aarch64 and x86-64)" >&2
cmake -S "$repo/controllers" -B arm -G Ninja -DCMAKE_TOOLCHAIN_FILE="$toolchain" \
  -DCMAKE_BUILD_TYPE=Release -DWHEELTWIN_CONTROLLERS_TESTS=ON \
  -DGTest_DIR="$build/gtest-prefix/lib/cmake/GTest" >/dev/null
cmake --build arm -j "$jobs" --target test_controllers wheeltwin_controllers >/dev/null
cmake -S "$repo/controllers" -B host -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DWHEELTWIN_CONTROLLERS_TESTS=OFF >/dev/null
cmake --build host -j "$jobs" --target wheeltwin_controllers >/dev/null

# the replay program, once per architecture, with the library's language flags
replay_src="$repo/controllers/tests/aarch64/replay_trace.cpp"
flags=(-std=c++20 -O2 -I"$repo/controllers/include" -I/usr/include/eigen3)
g++ "${flags[@]}" "$replay_src" host/libwheeltwin_controllers.a -o replay_x86_64
aarch64-linux-gnu-g++ "${flags[@]}" "$replay_src" arm/libwheeltwin_controllers.a -o replay_aarch64

# the library's tests under qemu
echo "cross_aarch64: running test_controllers under qemu-aarch64" >&2
tests_ok=1
qemu-aarch64 -L "$sysroot" arm/test_controllers --gtest_brief=1 || tests_ok=0

# one recorded trace, played on both architectures
echo "cross_aarch64: replaying one trace on x86-64 and aarch64" >&2
./replay_x86_64 record trace.txt
./replay_x86_64 play trace.txt torques_x86_64.txt
qemu-aarch64 -L "$sysroot" ./replay_aarch64 play trace.txt torques_aarch64.txt
replay_ok=1
# tolerance 1e-12 of the 60 N m torque limit: glibc's sin/cos/atan2 differ by an ulp between
# the architectures, and finite-difference feedforward amplifies that to a few 1e-12 N m
./replay_x86_64 compare torques_x86_64.txt torques_aarch64.txt 1e-12 60 || replay_ok=0

if [ "$tests_ok" -eq 1 ] && [ "$replay_ok" -eq 1 ]; then
  echo "cross_aarch64: passed" >&2
  exit 0
fi
echo "cross_aarch64: FAILED (tests under qemu ok: $tests_ok, replay within 1e-12: $replay_ok)" >&2
exit 1
