#!/bin/sh
# wheeltwin-controller's command line as a user runs it, one behaviour per case:
#   controller_cli.sh CASE WHEELTWIN_CONTROLLER CONFIG_DIR
set -u
case_name="$1" ctl="$2" config_dir="$3"
case_prefix=controller_cli
# shellcheck source=../case_helpers.sh
. "$(dirname "$0")/../case_helpers.sh"

case "$case_name" in
  help_goes_to_stdout_and_exits_0)
    run "$ctl" --help
    expect_rc 0 "--help"
    expect_in out.txt "usage: wheeltwin-controller"
    expect_in out.txt "exit codes:"
    [ ! -s err.txt ] || fail "--help wrote to stderr: $(cat err.txt)"
    run "$ctl" --no-such-option
    expect_rc 2 "an unknown option"
    expect_in err.txt "--no-such-option: unknown option"
    ;;
  version_names_the_build_and_the_library_abi)
    run "$ctl" --version
    expect_rc 0 "--version"
    expect_in out.txt "^wheeltwin-controller 0.1.0 (build [^)]*), controller library ABI 1 (header 1)$"
    ;;
  numbers_on_the_command_line_are_parsed_strictly)
    for d in abc -1 nan 1e300 0 2x ""; do
      run "$ctl" --sim --duration "$d"
      expect_rc 2 "--duration '$d'"
      expect_in err.txt "--duration $d: must be a number of seconds"
    done
    run "$ctl" --sim --sim-joystick inf --duration 0.1
    expect_rc 2 "--sim-joystick inf"
    run "$ctl" --sim --fifo-priority 1.5 --duration 0.1
    expect_rc 2 "--fifo-priority 1.5"
    ;;
  refuses_the_sim_backend_unless_asked)
    run "$ctl" --duration 0.2
    expect_rc 2 "no backend chosen"
    expect_in err.txt "no hardware backend chosen (built-in defaults)"
    printf 'loop: {rate_hz: 200}\n' >nobackend.yaml
    run "$ctl" --config nobackend.yaml --duration 0.2
    expect_rc 2 "a configuration that does not choose the backend"
    expect_in err.txt "no hardware backend chosen (nobackend.yaml)"
    run "$ctl" --sim --duration 0.2 --fifo-priority 1
    expect_rc 0 "--sim"
    expect_in err.txt "backend sim: the internal simulated plant (--sim)"
    run "$ctl" --config "$config_dir/chair.yaml" --duration 0.2 --fifo-priority 1
    expect_rc 0 "hardware.backend: sim in the configuration"
    expect_in err.txt "backend sim: the internal simulated plant (hardware.backend: sim)"
    ;;
  start_up_names_configuration_gains_backend_and_key)
    run "$ctl" --sim --duration 0.2 --fifo-priority 1
    expect_rc 0 "built-in defaults"
    expect_in err.txt "^configuration: built-in defaults (no --config)$"
    expect_in err.txt "gains from the law's defaults"
    expect_in err.txt "^key file: none (host link disabled)$"
    head -c 32 /dev/urandom | od -An -tx1 | tr -d ' \n' >link.key
    chmod 600 link.key
    printf 'law: kanayama\ngains: {k_x: 2.5}\n' >g.yaml
    cat >c.yaml <<YAML
hardware: {backend: sim}
link: {key_file: link.key, host: {bind_port: 0, peer_port: 47999}}
YAML
    run "$ctl" --config c.yaml --gains g.yaml --duration 0.2 --fifo-priority 1
    expect_rc 0 "a configuration, gains and key"
    expect_in err.txt "^configuration: c.yaml$"
    expect_in err.txt "law kanayama, 200 Hz, gains from g.yaml (--gains)"
    expect_in err.txt "^  k_x = 2.5$"
    expect_in err.txt "^key file: link.key (key id 1)"
    ;;
  *)
    fail "unknown case"
    ;;
esac
echo "ok ($case_name)"
