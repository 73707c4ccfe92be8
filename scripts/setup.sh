#!/usr/bin/env bash
# Installs the Debian packages wheeltwin needs, only those that are missing.
# Idempotent: runs `apt-get update` at most once, and prints nothing when all
# packages are already installed.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config clang-format
  libmujoco-dev libqhull-dev libeigen3-dev libosmesa6-dev libassimp-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libnlopt-cxx-dev libsodium-dev
  ffmpeg gnuplot-nox libpng-dev
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  sudo_cmd=(sudo)
fi

echo "setup: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
