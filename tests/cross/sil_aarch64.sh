#!/usr/bin/env bash
# sil_aarch64.sh BUILD_DIR AARCH64_FSW [STEPS] [BUSES]: the flight binary in
# the SIL (issue 16). One short episode (seed 1, nominal, DLS, STEPS agent
# steps, default 50) per joint bus in BUSES (default "dds can"), run by
# BUILD_DIR/bin/syncarm-sil twice: with the host's syncarm-fsw and with
# AARCH64_FSW under qemu-user (--fsw-arch aarch64), sim and bridge native.
# From each run's OUT/result.json (toolchain/cli/sil/result_file.hpp) it
# asserts: the episode is done with STEPS steps, the FSW is the one asked
# for, the verdict against the in-process reference runner is
# bit-identical (no differing field); then, per bus, the two FSWs give the
# same state hash and the same telemetry hash. Anything missing (a binary,
# qemu-aarch64, a result file) fails the test.
set -euo pipefail
build=${1:?usage: sil_aarch64.sh BUILD_DIR AARCH64_FSW [STEPS] [BUSES]}
fsw_a64=${2:?usage: sil_aarch64.sh BUILD_DIR AARCH64_FSW [STEPS] [BUSES]}
steps=${3:-50}
buses=${4:-dds can}
sil=$build/bin/syncarm-sil
fail() { echo "sil_aarch64: FAIL: $*" >&2; exit 1; }
[[ -x $sil ]] || fail "no launcher $sil (build target syncarm-sil)"
[[ -x $build/bin/syncarm-fsw ]] || fail "no host FSW $build/bin/syncarm-fsw"
[[ -f $fsw_a64 ]] || fail "no aarch64 FSW $fsw_a64 (cmake --build --preset aarch64 --target syncarm-fsw)"
command -v qemu-aarch64 >/dev/null || fail "no qemu-aarch64 on PATH (toolchain/bootstrap --cross)"

# A SIL slot as the SIL tests take one (tests/support/sil_slot.hpp): an
# flock on domain-D.lock, held while this script runs, so no test of a
# parallel ctest gets domain D, run id 1000 + D or its CAN-over-UDP ports.
slots=$(dirname "$(mktemp -u)")/syncarm-sil-slots
mkdir -p "$slots"
domain=""
for ((d = 232; d >= 1; d--)); do
  exec {slot_fd}>>"$slots/domain-$d.lock"
  if flock -n "$slot_fd"; then domain=$d; break; fi
  exec {slot_fd}>&-
done
[[ -n $domain ]] || fail "every SIL slot in $slots is taken"

out=$(mktemp -d /tmp/syncarm-sil-aarch64.XXXXXX)
echo "sil_aarch64: domain $domain, $steps steps, buses: $buses, output $out"

# run NAME BUS ARCH: one episode; its result file is $out/NAME/result.json.
run() {
  local name=$1 bus=$2 arch=$3 args=()
  [[ $arch == aarch64 ]] && args=(--fsw-arch aarch64 --fsw-bin "$fsw_a64")
  local rc=0
  "$sil" --seed 1 --campaign nominal --steps "$steps" --joint-bus "$bus" \
    --domain "$domain" --run-id $((1000 + domain)) --out "$out/$name" "${args[@]}" \
    >"$out/$name.txt" 2>"$out/$name.err" || rc=$?
  cat "$out/$name.txt"
  if ((rc != 0)); then
    tail -n 20 "$out/$name.err" >&2
    for log in "$out/$name"/{fsw,sim,bridge}.log; do
      [[ -f $log ]] && { echo "--- $log" >&2; tail -n 20 "$log" >&2; }
    done
    fail "$name: syncarm-sil exited with $rc"
  fi
  [[ -f $out/$name/result.json ]] || fail "$name: no $out/$name/result.json"
}

for bus in $buses; do
  run "$bus-host" "$bus" "$(uname -m)"
  run "$bus-aarch64" "$bus" aarch64
done

/usr/bin/python3 - "$out" "$steps" "$(uname -m)" $buses <<'EOF'
import json, sys
out, steps, host, buses = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4:]
bad = []
def check(cond, what):
    if not cond:
        bad.append(what)
for bus in buses:
    r = {}
    for arch in (host, "aarch64"):
        name = f"{bus}-{'host' if arch == host else 'aarch64'}"
        with open(f"{out}/{name}/result.json") as f:
            j = json.load(f)
        r[arch] = j
        check(j["fsw_arch"] == arch, f"{name}: fsw_arch {j['fsw_arch']}, not {arch}")
        check(j["fsw_emulated"] == (arch != host), f"{name}: fsw_emulated {j['fsw_emulated']}")
        check(j["joint_bus"] == ("DDS" if bus == "dds" else "CAN-over-UDP"),
              f"{name}: joint bus {j['joint_bus']}")
        check(j["episode_state"] == "done", f"{name}: episode {j['episode_state']}")
        check(j["steps"] == steps, f"{name}: {j['steps']} steps, not {steps}")
        check(j["reference_steps"] == steps, f"{name}: reference ran {j['reference_steps']} steps")
        check(j["verdict"] == "bit-identical" and not j["differences"],
              f"{name}: verdict {j['verdict']}: {j['differences']}")
        check(j["state_hash"] == j["reference_state_hash"],
              f"{name}: state hash {j['state_hash']}, reference {j['reference_state_hash']}")
        print(f"sil_aarch64: {name:12s} FSW {arch:7s} state hash {j['state_hash']} "
              f"(reference {j['reference_state_hash']}), telemetry hash {j['telemetry_hash']}, "
              f"{j['verdict']}, {j['wall_s']:.1f} s wall")
    a, b = r[host], r["aarch64"]
    for k in ("state_hash", "telemetry_hash", "telemetry_frames", "reward_sum"):
        check(a[k] == b[k], f"{bus}: {k} {host} {a[k]} != aarch64 {b[k]}")
if bad:
    print("sil_aarch64: FAIL:\n  " + "\n  ".join(bad), file=sys.stderr)
    sys.exit(1)
print("sil_aarch64: PASS: the aarch64 flight binary equals the host's FSW and the reference")
EOF
rm -rf "$out"
