#!/usr/bin/env bash
# syncarm-fsw's command line and key custody, with no DDS domain:
# - --help prints the usage on stdout and exits 0 (it printed "missing value
#   for --help" before);
# - a missing value exits 2 with the usage;
# - --flight with a committed test key (tests/data/keys) refuses: exit 2, the
#   key and file named, "refusing to start";
# - without --flight the test key is named (key id, file) with a WARNING;
# - --flight with a fresh key from `syncarm image keygen` passes the check;
# - --io-spin-us and --cpu are range-checked, and a CPU outside the process's
#   mask refuses to start (exit 2) before the bus.
# The runs that pass the key check stop at the CAN open of an interface that
# does not exist (exit 3), before any DDS entity is made.
# Usage: fsw_cli_test.sh PATH/TO/syncarm-fsw PATH/TO/syncarm-image SOURCE_DIR
set -euo pipefail
fsw=$1 tool=$2 src=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
testkey=$src/tests/data/keys/policy_test.pub
stop=(--joint-bus can --can-transport socketcan --can-if syncarm-none0)
run() {  # run EXPECTED_RC ARGS...: stdout in $work/out, stderr in $work/err
  local want=$1 rc=0
  shift
  "$fsw" "$@" >"$work/out" 2>"$work/err" || rc=$?
  [[ $rc -eq $want ]] || { cat "$work/err" >&2; fail "syncarm-fsw $*: exit $rc, want $want"; }
}

run 0 --help
grep -q "^usage: syncarm-fsw --domain D" "$work/out" || fail "--help: no usage on stdout"
grep -q -- "--flight" "$work/out" || fail "--help does not list --flight"
[[ ! -s "$work/err" ]] || fail "--help wrote to stderr: $(cat "$work/err")"
run 0 --domain 3 -h
grep -q "^usage:" "$work/out" || fail "-h: no usage"

run 2 --domain
grep -q "missing its value" "$work/err" && grep -q "^usage:" "$work/err" || fail "missing value"

run 2 --flight --domain 3 --trust "$testkey" "${stop[@]}"
grep -q "trusts key 491ebc4d6276250c ($testkey): the committed TEST key policy_test" "$work/err" \
  || fail "--flight: the key is not named: $(cat "$work/err")"
grep -q "refusing to start" "$work/err" || fail "--flight: no refusal"
grep -q "CAN" "$work/err" && fail "--flight with a test key went on to the CAN bus"

run 3 --domain 3 --trust "$testkey" "${stop[@]}"
grep -q "trusts key 491ebc4d6276250c ($testkey)" "$work/err" || fail "key not named"
grep -q "WARNING: trusting the committed test key policy_test" "$work/err" || fail "no warning"

"$tool" keygen --secret "$work/flight.sec" --public "$work/flight.pub" >/dev/null
id=$(head -c 16 "$work/flight.pub")
run 3 --domain 3 --trust "$work/flight.pub" --flight "${stop[@]}"
grep -q "trusts key $id ($work/flight.pub)$" "$work/err" || fail "flight key not named"
grep -q -i "test key\|WARNING\|refusing" "$work/err" && fail "a flight key warned: $(cat "$work/err")"

# --io-spin-us and --cpu: ranges checked; a CPU outside the process's mask
# refuses to start before the bus; an allowed one goes on to the CAN open.
run 2 --domain 3 --io-spin-us 1001
grep -q -- "--io-spin-us must be 0..1000" "$work/err" || fail "--io-spin-us range: $(cat "$work/err")"
run 2 --domain 3 --cpu 1024
grep -q -- "--cpu must be 0..1023" "$work/err" || fail "--cpu range: $(cat "$work/err")"
run 2 --domain 3 --trust "$testkey" --cpu 1023 "${stop[@]}"
grep -q "cannot pin to CPU 1023" "$work/err" || fail "--cpu 1023: $(cat "$work/err")"
grep -q "CAN" "$work/err" && fail "--cpu 1023 went on to the CAN bus"
cpu=$(taskset -pc $$ | sed 's/.*: *//; s/[-,].*//')
run 3 --domain 3 --trust "$testkey" --cpu "$cpu" --io-spin-us 50 "${stop[@]}"
grep -q "CAN" "$work/err" || fail "--cpu $cpu --io-spin-us 50 did not reach the CAN open: $(cat "$work/err")"

# Two keys, the second a test key: --flight refuses it, naming both.
run 2 --domain 3 --trust "$work/flight.pub" --trust "$src/tests/data/keys/untrusted_test.pub" \
  --flight "${stop[@]}"
grep -q "trusts key $id" "$work/err" && grep -q "untrusted_test" "$work/err" \
  && grep -q "refusing to start" "$work/err" || fail "second key: $(cat "$work/err")"
echo "fsw_cli_test: all checks passed"
