#!/bin/sh
# wheeltwin-host as a user runs it, one behaviour per case:
#   host_cases.sh CASE WHEELTWIN_HOST WHEELTWIN WHEELTWIN_CONTROLLER SOURCE_DIR
set -u
case_name="$1" host="$2" wt="$3" ctl="$4" src="$5"
case_prefix=host_case
# shellcheck source=../case_helpers.sh
. "$(dirname "$0")/../case_helpers.sh"
export WHEELTWIN_CONTROLLER="$ctl"

# a key (mode 0600) and the chair's configuration with it on host-link ports of this process
new_key() {
  head -c 32 /dev/urandom | od -An -tx1 | tr -d ' \n' >"$1" && chmod 600 "$1"
}
new_key link.key
base=$((20000 + ($$ % 20000) * 2))
sed -e "s|^  # key_file: .*|  key_file: $dir/link.key|" \
  -e "s/bind_port: 47810/bind_port: $base/" -e "s/peer_port: 47811/peer_port: $((base + 1))/" \
  "$src/chair/config/chair.yaml" >chair.yaml
grep -q "key_file: $dir/link.key" chair.yaml || fail "the test configuration"

case "$case_name" in
  wrong_key_is_reported_as_failed_authentication)
    "$ctl" --config chair.yaml --sim --duration 4 >ctl.txt 2>&1 &
    new_key other.key
    run "$host" --config chair.yaml --key other.key --scenario \
      "$src/scenarios/deploy/E9.1_straight_hil.yaml" --connect-timeout 1.5
    wait
    expect_rc 3 "a key that is not the chair's"
    expect_in out.txt "no link: .* frames from 127.0.0.1:$base failed authentication"
    # the right key reaches the chair, whose mode switch (simulated) is in manual: refused
    "$ctl" --config chair.yaml --sim --duration 4 >ctl.txt 2>&1 &
    run "$host" --config chair.yaml --scenario "$src/scenarios/deploy/E9.1_straight_hil.yaml" \
      --connect-timeout 1.5
    wait
    expect_rc 1 "a chair in manual mode"
    expect_in out.txt "refused: the chair did not become ready to drive .*mode switch is in manual"
    ;;
  unreachable_chair_is_reported_as_no_link)
    run "$host" --config chair.yaml --scenario "$src/scenarios/deploy/E9.1_straight_hil.yaml" \
      --connect-timeout 0.5
    expect_rc 3 "nothing at the chair's address"
    expect_in out.txt "no link: no telemetry from 127.0.0.1:$base within 0.5 s"
    run "$host" --config chair.yaml --teleop --chair 127.0.0.1:notaport
    expect_rc 2 "a bad --chair"
    expect_in err.txt "--chair 127.0.0.1:notaport: must be IPV4:PORT"
    ;;
  bad_scenario_is_located_by_file_and_line)
    printf 'name: bad\nduration_s: 5\nreference:\n  type: straight\n  speed_mps: fast\n' >bad.yaml
    run "$host" --config chair.yaml --scenario bad.yaml
    expect_rc 2 "a scenario with a bad value"
    expect_in err.txt "bad.yaml:5"
    run "$host" --config chair.yaml --scenario missing.yaml
    expect_rc 2 "a missing scenario"
    expect_in err.txt "missing.yaml"
    run "$host" --config chair.yaml
    expect_rc 2 "neither --scenario nor --teleop"
    expect_in err.txt "give exactly one of --scenario FILE and --teleop"
    chmod 644 link.key
    run "$host" --config chair.yaml --teleop
    expect_rc 2 "a key file others can read"
    expect_in err.txt "link.key"
    ;;
  host_drives_the_hil_twin_through_e91_and_its_log_replays_*_within_1cm)
    mode=open-loop
    case "$case_name" in *closed_loop*) mode=closed-loop ;; esac
    # the twin plays the chair (HIL, the real controller process); wheeltwin-host drives it
    "$wt" run "$src/scenarios/deploy/E9.1_straight_hil.yaml" --deploy hil \
      --deploy-config chair.yaml --external-host 3 --out orig --log orig/flight.wtlog \
      >twin.txt 2>&1 &
    sleep 1
    run "$host" --config chair.yaml --scenario "$src/scenarios/deploy/E9.1_straight_hil.yaml" \
      --log host.wtlog --connect-timeout 10
    wait
    cat out.txt twin.txt
    expect_rc 0 "the host's run"
    expect_in out.txt "wheeltwin-host: ok |"
    expect_in out.txt "host log: .* records written, 0 lost"
    expect_in twin.txt "the runtime's estimate merged from"
    expect_in twin.txt "real time kept"
    "$wt" log info host.wtlog >info.txt 2>&1 || { cat info.txt >&2; fail "log info of the host's log"; }
    expect_in info.txt "host"
    run "$wt" replay orig/flight.wtlog --out "$mode" "--$mode"
    cat out.txt
    expect_rc 0 "$mode replay"
    within_1cm "$mode"
    ;;
  teleop_scripted_keys_drive_the_hil_twin_and_the_deadman_stops_it)
    "$wt" run "$src/scenarios/deploy/E9.1_straight_hil.yaml" --deploy hil \
      --deploy-config chair.yaml --external-host 0 --out orig --log orig/flight.wtlog \
      >twin.txt 2>&1 &
    sleep 1
    # 4 s of 'w' every 0.1 s (a held key), then nothing for 2 s, then the end of input
    { i=0; while [ $i -lt 40 ]; do printf w; sleep 0.1; i=$((i + 1)); done; sleep 2; } |
      timeout 60 "$host" --config chair.yaml --teleop --speed 0.4 --deadman 0.3 \
        --connect-timeout 10 --log teleop.wtlog >out.txt 2>err.txt
    rc=$?
    wait
    cat out.txt
    expect_rc 0 "teleoperation ended by the end of input"
    expect_in out.txt "wheeltwin-host: ok |"
    "$wt" log export teleop.wtlog --csv csv >/dev/null || fail "export of the host's log"
    # commands of 0.4 m/s while the keys came, rest from 0.3 s after the last; the chair
    # (its telemetry) went forward and stands at the end
    awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) c[$i] = i; next }
             $c["phase"] == 1 && $c["cmd_v_mps"] > 0.39 { fwd++; last = $c["drive_t_s"] }
             $c["phase"] == 1 && $c["tel_v_mps"] > vmax { vmax = $c["tel_v_mps"] }
             $c["phase"] == 1 && last > 0 && $c["drive_t_s"] > last + 0.31 && $c["cmd_v_mps"] != 0 { bad++ }
             { vend = $c["tel_v_mps"] }
             END { print "forward periods " fwd ", top speed " vmax ", end speed " vend;
                   exit !(fwd > 200 && vmax > 0.3 && bad == 0 && vend < 0.01 && vend > -0.01) }' \
      csv/log.csv || fail "the keys, the deadman or the chair's speed"
    ;;
esac
echo "case $case_name: ok"
