#!/usr/bin/env bash
# check_accel.sh CASE CACHE OUT — runs run_vcan.sh on guest_vcan0.sh with the
# accelerator settings of CASE and asserts, from the harness's stderr, which
# accelerator ran and why, and that the guest passed. Cases:
#   probe-fail  SYNCARM_VCAN_KVM_PROBE=fail: the probe fails as if KVM had
#               crashed; the guest must run under TCG and pass.
#   kvm-error   SYNCARM_VCAN_KVM_PROBE=ok: the guest boots under -accel kvm.
#               Without a usable /dev/kvm QEMU fails to start KVM, and the
#               harness must rerun the guest under TCG and pass.
#   auto        no override: the line must match this host (no /dev/kvm:
#               "accel tcg (no /dev/kvm)").
#   args        no boot: bad values, and KVM forced without a usable
#               /dev/kvm, exit 125 with a message.
#   fake-kvm    the KVM paths with a stand-in KVM (fake_kvm/: QEMU asked for
#               kvm runs tcg, or fails as a broken KVM does; the node is a
#               link to /dev/null): probe ok, guest under "KVM"; the verdict
#               reused, the guest meets a KVM internal error, is stopped and
#               rerun under TCG, the cached verdict turns to fail; a probe
#               that meets the KVM error sends the guest to TCG.
# The settings of the calling environment are dropped: each case sets its own.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
case_=$1 cache=$2 out=$3
unset SYNCARM_VCAN_ACCEL SYNCARM_VCAN_KVM_PROBE SYNCARM_VCAN_KVM_DEV SYNCARM_VCAN_KVM_WAIT_S
# shellcheck source=vcan_accel.sh
. "$here/vcan_accel.sh"   # kvm_usable: the harness's own test
err=$(mktemp)
stand_in=$(mktemp -d)
# The stand-in's verdicts (their key names its node) go with it, also when
# ctest stops the test.
cleanup() {
  grep -lF "$stand_in" "$cache"/kvm-probe.* 2>/dev/null | xargs -r rm -f || true
  rm -rf "$err" "$stand_in"
}
trap cleanup EXIT
trap 'exit 143' TERM INT
fails=0

# harness ENV... — runs the harness under ENV; sets rc, its stderr in $err.
harness() {
  rc=0
  env "$@" "$here/run_vcan.sh" --cache "$cache" --out "$out/$case_" --timeout 120 \
    -- "$here/guest_vcan0.sh" 2>"$err" || rc=$?
  cat "$err" >&2
}
expect_rc() {
  [[ $rc -eq $1 ]] && return 0
  echo "check_accel: $case_: harness exit $rc, expected $1" >&2
  fails=$((fails + 1))
}
# expect_line TEXT — a stderr line starts with TEXT.
expect_line() {
  awk -v t="$1" 'index($0, t) == 1 { found = 1 } END { exit !found }' "$err" && return 0
  echo "check_accel: $case_: no stderr line starting '$1'" >&2
  fails=$((fails + 1))
}
# expect_last_accel ACCEL — the last "run_vcan: accel" line names ACCEL.
expect_last_accel() {
  local last
  last=$(grep '^run_vcan: accel ' "$err" | tail -n 1 || true)
  [[ $last == "run_vcan: accel $1 ("* ]] && return 0
  echo "check_accel: $case_: last accelerator line '${last}', expected accel $1" >&2
  fails=$((fails + 1))
}

case "$case_" in
  probe-fail)
    harness SYNCARM_VCAN_KVM_PROBE=fail
    expect_rc 0
    expect_line "run_vcan: accel tcg (KVM probe failed: forced by SYNCARM_VCAN_KVM_PROBE=fail)"
    expect_last_accel tcg ;;
  kvm-error)
    harness SYNCARM_VCAN_KVM_PROBE=ok
    expect_rc 0
    expect_line "run_vcan: accel kvm (KVM probe ok: forced by SYNCARM_VCAN_KVM_PROBE=ok)"
    if kvm_usable; then
      echo "check_accel: $case_: /dev/kvm is usable here; a KVM that runs the guest needs no rerun" >&2
    else
      expect_line "run_vcan: accel tcg (guest died under kvm: "
      expect_last_accel tcg
    fi ;;
  auto)
    harness
    expect_rc 0
    if kvm_usable; then
      if ! grep -q '^run_vcan: accel kvm (KVM probe ok' "$err"; then
        expect_line "run_vcan: accel tcg (KVM probe failed: "
      fi
    else
      expect_line "run_vcan: accel tcg ($kvm_why)"
    fi ;;
  args)
    harness SYNCARM_VCAN_ACCEL=fast
    expect_rc 125
    expect_line "run_vcan: SYNCARM_VCAN_ACCEL=fast: use auto, kvm or tcg"
    harness SYNCARM_VCAN_KVM_PROBE=maybe
    expect_rc 125
    expect_line "run_vcan: SYNCARM_VCAN_KVM_PROBE=maybe: use run, fail or ok"
    harness SYNCARM_VCAN_KVM_WAIT_S=0
    expect_rc 125
    expect_line "run_vcan: SYNCARM_VCAN_KVM_WAIT_S=0: a whole number of seconds"
    if kvm_usable; then
      echo "check_accel: $case_: /dev/kvm is usable here; forced kvm not checked" >&2
    else
      harness SYNCARM_VCAN_ACCEL=kvm
      expect_rc 125
      expect_line "run_vcan: SYNCARM_VCAN_ACCEL=kvm but $kvm_why"
    fi ;;
  fake-kvm)
    ln -s /dev/null "$stand_in/kvm"
    ln -s /dev/null "$stand_in/kvm2"
    # The stand-in's "KVM" is TCG, maybe on a loaded host: minutes, not 30 s.
    fake=(PATH="$here/fake_kvm:$PATH" SYNCARM_VCAN_KVM_DEV="$stand_in/kvm" SYNCARM_VCAN_KVM_WAIT_S=240)
    harness "${fake[@]}" SYNCARM_FAKE_KVM=ok
    expect_rc 0
    expect_line "run_vcan: probing KVM"
    expect_line "run_vcan: accel kvm (KVM probe ok, "
    harness "${fake[@]}" SYNCARM_FAKE_KVM=internal-error
    expect_rc 0
    grep -q '^run_vcan: accel kvm (KVM probe ok, .*, cached for this boot)$' "$err" ||
      { echo "check_accel: $case_: the probe's verdict was not reused" >&2; fails=$((fails + 1)); }
    expect_line "run_vcan: accel tcg (guest died under kvm: KVM internal error. Suberror: 1; rerun once)"
    expect_last_accel tcg
    # The next run would read this verdict (the same code as the "ok" above).
    head -n 1 "$(grep -lF "kvm $stand_in/kvm " "$cache"/kvm-probe.*)" |
      grep -q '^fail: guest died under kvm: KVM internal error' ||
      { echo "check_accel: $case_: the cached verdict did not turn to fail" >&2; fails=$((fails + 1)); }
    fake[1]=SYNCARM_VCAN_KVM_DEV="$stand_in/kvm2"  # a fresh key: probe again
    harness "${fake[@]}" SYNCARM_FAKE_KVM=internal-error
    expect_rc 0
    expect_line "run_vcan: KVM probe: fail: KVM internal error. Suberror: 1"
    expect_line "run_vcan: accel tcg (KVM probe failed: KVM internal error. Suberror: 1)"
    expect_last_accel tcg ;;
  *) echo "check_accel: unknown case $case_" >&2; exit 2 ;;
esac
if [[ $fails -ne 0 ]]; then
  echo "check_accel: $case_: $fails check(s) failed" >&2
  exit 1
fi
echo "check_accel: $case_: ok" >&2
