#!/usr/bin/env bash
# Builds the .deb packages of the chair's runtime (wheeltwin-controller) and of the controller
# library (libwheeltwin-controllers-dev) for amd64 and arm64, checks them (files, the systemd
# unit, Depends) and smoke-runs the packaged runtime against the simulated-hardware backend
# (arm64 under qemu-user). docs/deploy.md is the guide from these packages to the chair.
#   scripts/package_debs.sh [amd64|arm64|all] [OUTDIR]     (default: all, build-packages/)
# Installs what is missing from Debian (scripts/setup.sh aarch64: the cross compiler,
# qemu-user, the arm64 libraries through multiarch). Builds the runtime-only configuration
# (WHEELTWIN_LAYERS=runtime: no MuJoCo, no tests) in OUTDIR/build-amd64 and, cross-compiled,
# OUTDIR/build-arm64; WHEELTWIN_AMD64_BUILD and WHEELTWIN_ARM64_BUILD name other trees (an
# existing build/, or the aarch64 cross tree of the tests). Leaves OUTDIR/*.deb; exit status 0
# when every check passed.
set -euo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
jobs="${WHEELTWIN_JOBS:-2}"
archs="${1:-all}"
out="$(realpath -m "${2:-$repo/build-packages}")"
case "$archs" in
  all) archs="amd64 arm64" ;;
  amd64 | arm64) ;;
  *)
    echo "usage: $0 [amd64|arm64|all] [OUTDIR]" >&2
    exit 2
    ;;
esac
# the smoke run: seconds of the 200 Hz loop, joystick forward after the first second
smoke_duration_s=2
smoke_cycles=400

"$repo/scripts/setup.sh" aarch64
mkdir -p "$out"

fail() {
  echo "package_debs: FAILED: $*" >&2
  exit 1
}

# the runtime-only build of one architecture; prints the tree
build_tree() {
  local arch="$1" tree
  if [ "$arch" = amd64 ]; then
    tree="$(realpath -m "${WHEELTWIN_AMD64_BUILD:-$out/build-amd64}")"
    if [ ! -f "$tree/CPackConfig.cmake" ]; then
      cmake -S "$repo" -B "$tree" -G Ninja -DCMAKE_BUILD_TYPE=Release \
        -DWHEELTWIN_LAYERS=runtime -DWHEELTWIN_BUILD_TESTS=OFF -DWHEELTWIN_BUILD_BENCH=OFF \
        >/dev/null
    fi
    echo "package_debs: building the amd64 runtime in $tree" >&2
    cmake --build "$tree" -j "$jobs" --target wheeltwin-controller wheeltwin_controllers \
      >"$out/build-amd64.log" 2>&1 || { tail -40 "$out/build-amd64.log" >&2; return 1; }
  else
    tree="$(realpath -m "${WHEELTWIN_ARM64_BUILD:-$out/build-arm64}")"
    "$repo/scripts/cross_aarch64.sh" build "$tree" package
  fi
  echo "$tree"
}

# the Debian package that holds the shared library soname for arch (dpkg writes name:arch for
# the packages of several architectures, plain name for the others of the native one; with
# merged /usr it knows each file under one of /lib and /usr/lib only)
provider() {
  local triplet="$1" arch="$2" soname="$3" dir owners pattern
  pattern="^\([^:,]*\):$arch: .*"
  if [ "$arch" = "$(dpkg --print-architecture)" ]; then pattern="^\([^:,]*\)\(:$arch\)\?: .*"; fi
  for dir in /lib/"$triplet" /usr/lib/"$triplet" /lib /usr/lib /lib64; do
    [ -e "$dir/$soname" ] || continue
    owners="$(dpkg-query -S "$dir/$soname" 2>/dev/null | sed -n "s/$pattern/\1/p" || true)"
    if [ -n "$owners" ]; then
      sed -n 1p <<<"$owners"
      return 0
    fi
  done
}

# fields, files and dependencies of the two packages of one architecture; extracts them
# under $root
check_packages() {
  local arch="$1" runtime="$2" dev="$3" root="$4"
  local machine triplet
  if [ "$arch" = arm64 ]; then
    machine=AArch64 triplet=aarch64-linux-gnu
  else
    machine="X86-64" triplet=x86_64-linux-gnu
  fi
  local deb
  for deb in "$runtime" "$dev"; do
    [ "$(dpkg-deb -f "$deb" Architecture)" = "$arch" ] || fail "$deb: Architecture is not $arch"
    dpkg-deb -x "$deb" "$root"
  done
  [ "$(dpkg-deb -f "$runtime" Package)" = wheeltwin-controller ] || fail "$runtime: Package"
  [ "$(dpkg-deb -f "$dev" Package)" = libwheeltwin-controllers-dev ] || fail "$dev: Package"
  local f files
  files="$(dpkg-deb -c "$runtime")"
  for f in ./usr/bin/wheeltwin-controller ./usr/share/wheeltwin/chair.yaml \
    ./usr/lib/systemd/system/wheeltwin-controller.service \
    ./usr/share/doc/wheeltwin-controller/deploy.md \
    ./usr/share/doc/wheeltwin-controller/link-protocol.md; do
    grep -q " $f\$" <<<"$files" || fail "$runtime lacks $f"
  done
  files="$(dpkg-deb -c "$dev")"
  for f in ./usr/lib/libwheeltwin_controllers.a ./usr/include/wheeltwin/control/c_api.h \
    ./usr/include/wheeltwin/control/control_loop.hpp \
    ./usr/lib/cmake/wheeltwin_controllers/wheeltwin_controllersConfig.cmake; do
    grep -q " $f\$" <<<"$files" || fail "$dev lacks $f"
  done
  # the binaries are of the package's architecture
  local machines
  machines="$(readelf -h "$root/usr/bin/wheeltwin-controller" | sed -n 's/ *Machine: *//p')"
  grep -q "$machine" <<<"$machines" || fail "wheeltwin-controller is $machines, not $machine"
  machines="$(readelf -h "$root/usr/lib/libwheeltwin_controllers.a" |
    sed -n 's/ *Machine: *//p' | sort -u)"
  if [ "$(wc -l <<<"$machines")" != 1 ] || ! grep -q "$machine" <<<"$machines"; then
    fail "libwheeltwin_controllers.a holds $machines objects, not $machine only"
  fi
  # every shared library the runtime needs comes from a package in its Depends
  local depends soname pkg
  depends="$(dpkg-deb -f "$runtime" Depends)"
  for soname in $(readelf -d "$root/usr/bin/wheeltwin-controller" |
    sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p'); do
    pkg="$(provider "$triplet" "$arch" "$soname")"
    [ -n "$pkg" ] || fail "$soname: no installed $arch package holds it"
    tr ',' '\n' <<<"$depends" | sed 's/^ *//; s/ .*//' | grep -qx "$pkg" ||
      fail "$runtime: needs $soname of $pkg, not in Depends ($depends)"
    echo "package_debs: $arch $soname from $pkg (in Depends)" >&2
  done
}

# the packaged runtime on the simulated chair: exits 0, ran every cycle, no fault, moving
# forward after the joystick went forward
smoke_run() {
  local arch="$1" root="$2" log="$3"
  local cmd=("$root/usr/bin/wheeltwin-controller")
  # arm64: the guest's libraries are the multiarch packages of the runtime's Depends, as on
  # the chair (controllers/cmake/aarch64-toolchain.cmake says why not /usr/aarch64-linux-gnu)
  if [ "$arch" = arm64 ]; then cmd=(qemu-aarch64 -L / "${cmd[@]}"); fi
  "${cmd[@]}" --config "$root/usr/share/wheeltwin/chair.yaml" --duration "$smoke_duration_s" \
    --sim-joystick 0.5 </dev/null >"$log" 2>&1 || { cat "$log" >&2; fail "$arch smoke run exited non-zero"; }
  cat "$log" >&2
  local cycles faults v
  cycles="$(sed -n 's/^cycles \([0-9]*\),.*/\1/p' "$log")"
  faults="$(sed -n 's/^final: faults \(0x[0-9a-f]*\),.*/\1/p' "$log")"
  v="$(sed -n 's/.*estimated v \([-0-9.]*\) m\/s.*/\1/p' "$log")"
  [ "$cycles" = "$smoke_cycles" ] || fail "$arch smoke run: $cycles cycles, expected $smoke_cycles"
  [ "$faults" = 0x0 ] || fail "$arch smoke run: faults $faults"
  awk -v v="$v" 'BEGIN { exit !(v > 0.05) }' || fail "$arch smoke run: estimated v $v m/s, not moving"
}

for arch in $archs; do
  tree="$(build_tree "$arch")"
  work="$out/cpack-$arch"
  rm -rf "$work"
  echo "package_debs: cpack -G DEB ($arch)" >&2
  cpack -G DEB --config "$tree/CPackConfig.cmake" -B "$work" >"$out/cpack-$arch.log" 2>&1 ||
    { cat "$out/cpack-$arch.log" >&2; fail "cpack ($arch)"; }
  runtime="$(ls "$work"/wheeltwin-controller_*_"$arch".deb)"
  dev="$(ls "$work"/libwheeltwin-controllers-dev_*_"$arch".deb)"
  mv "$runtime" "$dev" "$out/"
  runtime="$out/$(basename "$runtime")"
  dev="$out/$(basename "$dev")"
  root="$out/root-$arch"
  rm -rf "$root" "$work"
  check_packages "$arch" "$runtime" "$dev" "$root"
  smoke_run "$arch" "$root" "$out/smoke-$arch.log"
  echo "package_debs: $arch ok: $(basename "$runtime") $(basename "$dev")" >&2
done
echo "package_debs: passed ($archs)" >&2
