#!/usr/bin/env bash
# Installs the Debian packages wheeltwin needs, only those that are missing.
#   scripts/setup.sh            everything the build and the default test suite need
#   scripts/setup.sh aarch64    only the arm64 cross build, qemu and packaging (used by
#                               scripts/cross_aarch64.sh and scripts/package_debs.sh)
# Idempotent: adds the arm64 architecture to dpkg (multiarch) once, runs `apt-get update` at
# most once, and prints nothing when all packages are already installed.
set -euo pipefail

twin=(
  build-essential cmake ninja-build pkg-config clang-format clang libclang-rt-dev
  libmujoco-dev libqhull-dev libeigen3-dev libosmesa6-dev libassimp-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libnlopt-cxx-dev libceres-dev libsodium-dev
  ffmpeg gnuplot-nox libpng-dev
)
# the arm64 cross build of the library and the chair's runtime, its tests under qemu-user and
# the .deb packages; arm64 libraries through multiarch (Debian 12's libyaml-cpp-dev is not
# co-installable for two architectures: scripts/cross_aarch64.sh unpacks its arm64 build into
# the cross tree instead)
aarch64=(
  build-essential cmake ninja-build pkg-config libeigen3-dev libsodium-dev libyaml-cpp-dev
  g++-aarch64-linux-gnu qemu-user
  libsodium-dev:arm64 libsodium23:arm64 libyaml-cpp0.7:arm64 libgtest-dev:arm64
)

case "${1:-all}" in
  all) packages=("${twin[@]}" "${aarch64[@]}") ;;
  aarch64) packages=("${aarch64[@]}") ;;
  *)
    echo "usage: $0 [all|aarch64]" >&2
    exit 2
    ;;
esac

# one dpkg query for all (names of the native architecture come without :arch)
native="$(dpkg --print-architecture)"
declare -A installed=()
while read -r name status; do
  if [ "$status" = "install ok installed" ]; then installed["${name%:"$native"}"]=1; fi
done < <(dpkg-query -W -f='${binary:Package} ${Status}\n' "${packages[@]}" 2>/dev/null || true)
missing=()
for p in "${packages[@]}"; do
  if [ -z "${installed["${p%:"$native"}"]:-}" ]; then missing+=("$p"); fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  sudo_cmd=(sudo)
fi

echo "setup: installing ${missing[*]}" >&2
if ! dpkg --print-foreign-architectures | grep -qx arm64; then
  "${sudo_cmd[@]}" dpkg --add-architecture arm64
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
