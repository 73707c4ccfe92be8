# Helpers of the command-line case scripts (tests/cli/cli_cases.sh,
# tests/runtime/controller_cli.sh), sourced after they set case_name: each case works in its
# own scratch folder under the current directory and stops at the first broken expectation.
dir="$PWD/${case_prefix}_$case_name"
rm -rf "$dir" && mkdir -p "$dir" && cd "$dir" || exit 1

fail() {
  echo "FAIL ($case_name): $*" >&2
  exit 1
}
# runs "$@" (at most run_timeout s, default 120: a hang guard, no stdin) with stdout in
# out.txt, stderr in err.txt; sets rc
run() {
  timeout "${run_timeout:-120}" "$@" </dev/null >out.txt 2>err.txt
  rc=$?
}
expect_rc() {
  [ "$rc" -eq "$1" ] || { cat out.txt err.txt >&2; fail "exit $rc, expected $1: $2"; }
}
expect_in() {
  grep -q -- "$2" "$1" || { cat "$1" >&2; fail "$1 lacks '$2'"; }
}
# the replay's printed overall errors within 1 cm and 0.01 m/s
within_1cm() {
  awk '/position error rms/ {
         gsub(/[;,]/, " ");
         for (i = 1; i <= NF; ++i) {
           if ($i == "max" && $(i + 2) == "m") pmax = $(i + 1);
           if ($i == "max" && $(i + 2) == "m/s") vmax = $(i + 1);
         }
         found = 1
       }
       END { exit !(found && pmax < 0.01 && vmax < 0.01) }' out.txt ||
    { cat out.txt err.txt >&2; fail "$1: beyond 1 cm or 0.01 m/s"; }
}
