#!/usr/bin/env bash
# Follows docs/deploy.md as a user would, in a scratch root: takes the amd64 package
# ($WHEELTWIN_DEB, else cpack on the build tree), unpacks it (dpkg-deb -x), checks the unit,
# runs the guide's key and configuration steps as written (paths moved into the scratch root,
# addresses to loopback on free ports), then the guide's check scenario: the unpacked
# runtime on that configuration against the twin's HIL side for 3 s.
#   deploy_guide.sh SOURCE_DIR BUILD_DIR WHEELTWIN_BINARY SCRATCH_DIR
# Exit 0: every step held; 77: skipped (no dpkg-deb); 1: a step failed (named).
set -euo pipefail
src="$1" build="$2" wheeltwin="$3" scratch="$4"
guide="$src/docs/deploy.md"

fail() {
  echo "deploy guide: FAILED: $*" >&2
  exit 1
}
if ! command -v dpkg-deb >/dev/null; then
  echo "deploy guide: SKIPPED: dpkg-deb not found (install dpkg); nothing was checked"
  exit 77
fi
rm -rf "$scratch"
mkdir -p "$scratch"
root="$scratch/root"
run="$scratch/run"
mkdir -p "$root" "$run"

# a fenced block of the guide after <!-- guide-step: NAME -->
step() {
  awk -v name="$1" '
    index($0, "<!-- guide-step: " name " -->") { found = 1; next }
    found && /^```/ { if (inside) exit; inside = 1; next }
    inside { print }' "$guide"
}
# the guide's chair paths moved into the scratch root
relocate() {
  sed -e "s#/etc/wheeltwin#$root/etc/wheeltwin#g" -e "s#/run/wheeltwin#$run#g" \
    -e "s#/usr/bin/wheeltwin-controller#$root/usr/bin/wheeltwin-controller#g"
}

# step 1: the amd64 package
deb="${WHEELTWIN_DEB:-}"
if [ -z "$deb" ]; then
  [ -f "$build/CPackConfig.cmake" ] || fail "$build/CPackConfig.cmake missing (configure the build)"
  cpack -G DEB --config "$build/CPackConfig.cmake" -B "$scratch/cpack" >"$scratch/cpack.log" 2>&1 ||
    { cat "$scratch/cpack.log" >&2; fail "cpack"; }
  deb="$(ls "$scratch"/cpack/wheeltwin-controller_*_amd64.deb)"
fi
[ "$(dpkg-deb -f "$deb" Package)" = wheeltwin-controller ] || fail "$deb is not wheeltwin-controller"
echo "deploy guide: package $(basename "$deb")"

# step 2: install (unpacked into the scratch root; dpkg -i needs root)
dpkg-deb -x "$deb" "$root"
unit="$root/usr/lib/systemd/system/wheeltwin-controller.service"
for f in usr/bin/wheeltwin-controller usr/share/wheeltwin/chair.yaml \
  usr/lib/systemd/system/wheeltwin-controller.service \
  usr/share/doc/wheeltwin-controller/deploy.md usr/share/doc/wheeltwin-controller/link-protocol.md; do
  [ -e "$root/$f" ] || fail "the package lacks /$f"
done
# the unit starts what the guide configures, with real-time limits, a restart policy and the journal
grep -qx 'ExecStart=/usr/bin/wheeltwin-controller --config /etc/wheeltwin/chair.yaml' "$unit" ||
  fail "the unit's ExecStart is not the guide's command line"
for line in LimitRTPRIO=90 LimitMEMLOCK=infinity Restart=on-failure StandardOutput=journal \
  StandardError=journal ConditionPathExists=/etc/wheeltwin/chair.yaml RuntimeDirectory=wheeltwin; do
  grep -qx "$line" "$unit" || fail "the unit lacks $line"
done
if command -v systemd-analyze >/dev/null; then
  mkdir -p "$scratch/unit"
  relocate <"$unit" >"$scratch/unit/wheeltwin-controller.service"
  SYSTEMD_LOG_LEVEL=warning systemd-analyze verify "$scratch/unit/wheeltwin-controller.service" \
    >"$scratch/unit/verify.log" 2>&1 || { cat "$scratch/unit/verify.log" >&2; fail "systemd-analyze verify"; }
  echo "deploy guide: unit verified by systemd-analyze"
else
  echo "deploy guide: systemd-analyze not found: the unit's syntax was not verified"
fi

# step 3: the key, as the guide writes it (sudo dropped)
key_step="$(step key)"
[ -n "$key_step" ] || fail "docs/deploy.md has no guide-step key"
(cd "$scratch" && sed 's/^sudo //' <<<"$key_step" | relocate | sh -e) || fail "the key step"
key="$root/etc/wheeltwin/link.key"
[ "$(stat -c %a "$key")" = 600 ] || fail "the key file has mode $(stat -c %a "$key"), not 600"
grep -Eqx '[0-9a-f]{64}' "$key" || fail "the key file does not hold 64 hexadecimal characters"

# step 4: the configuration: the example, with the guide's sections in place of its own
config_step="$(step config)"
[ -n "$config_step" ] || fail "docs/deploy.md has no guide-step config"
grep -q '^  backend: link' <<<"$config_step" || fail "the guide's configuration is not on the link backend"
ports=()
for i in 0 1 2 3; do ports+=($((20000 + ($$ * 4 + i) % 40000))); done
config="$root/etc/wheeltwin/chair.yaml"
{
  awk '/^[a-z_]+:/ { skip = ($1 == "hardware:" || $1 == "local_reset:" || $1 == "link:") }
       !skip' "$root/usr/share/wheeltwin/chair.yaml"
  relocate <<<"$config_step" |
    sed -E -e 's/[0-9]+\.[0-9]+\.[0-9]+\.[0-9]+/127.0.0.1/g' \
      -e "s/: 47810/: ${ports[0]}/" -e "s/: 47811/: ${ports[1]}/" \
      -e "s/: 47812/: ${ports[2]}/" -e "s/: 47813/: ${ports[3]}/"
} >"$config"
echo "deploy guide: configuration $config (ports ${ports[*]})"

# step 7: the guide's check scenario, the unpacked runtime against the twin for 3 s
scenario="$scratch/chair-check.yaml"
step check-scenario | relocate >"$scenario"
grep -q 'config_as_is: true' "$scenario" || fail "the guide's check scenario does not run the file as is"
ok=0
for attempt in 1 2 3; do
  out="$scratch/chair-check-$attempt"
  # a loaded machine can stall the rig past two periods: up to three tries that keep real time
  if WHEELTWIN_CONTROLLER="$root/usr/bin/wheeltwin-controller" "$wheeltwin" run "$scenario" \
    --out "$out" >"$out.log" 2>&1; then
    cat "$out.log"
    if grep -q 'real time kept' "$out.log"; then
      ok=1
      break
    fi
  else
    cat "$out.log" >&2
    fail "wheeltwin run of the check scenario exited non-zero"
  fi
done
[ "$ok" = 1 ] || fail "the rig did not keep real time in three tries"
grep -q '"status": "ok"' "$out/summary.json" || fail "the check run's status is not ok"
# the unpacked runtime ran the guide's file: the link backend and the FIFO reset input
grep -q 'backend link' "$out.log" || fail "the controller's report does not name backend link"
grep -q "local reset: fifo $run/reset" "$out.log" || fail "the controller's report does not name the FIFO reset"
[ -p "$run/reset" ] || fail "the runtime did not create the reset FIFO $run/reset"
# and the chair drove the straight
x_end="$(awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == "x_m") c = i; next }
  { x = $c } END { print x }' "$out/timeseries.csv")"
awk -v x="$x_end" 'BEGIN { exit !(x > 0.3) }' || fail "the chair ended at x = $x_end m, not along the straight"
echo "deploy guide: passed (the chair at x = $x_end m after 3 s)"
