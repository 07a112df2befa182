# shellcheck shell=bash
# shellcheck disable=SC2154  # cache, scratch, kdir, initrd, limit: set by run_vcan.sh
# Sourced by run_vcan.sh: which accelerator boots the vcan guest, and why,
# and the boot itself with its fallback from KVM to TCG.
#
#   SYNCARM_VCAN_ACCEL     auto (default): KVM when /dev/kvm opens read-write
#                          and a probe boot passes, else TCG; a guest that
#                          KVM fails is rerun once under TCG.
#                          kvm: KVM only (no probe, no fallback; 125 without
#                          a usable /dev/kvm). tcg: TCG only.
#   SYNCARM_VCAN_KVM_PROBE test hook for auto. run (default): probe for real.
#                          fail: the probe fails without booting, as if KVM
#                          had crashed. ok: the probe passes without booting,
#                          even with no /dev/kvm, so the guest itself meets
#                          the KVM failure and the rerun under TCG is taken.
#                          A forced verdict is never cached.
#   SYNCARM_VCAN_KVM_DEV   the KVM device node (default /dev/kvm); the tests
#                          point it at a stand-in (check_accel.sh fake-kvm).
#   SYNCARM_VCAN_KVM_WAIT_S  s a boot under KVM may take until /init speaks
#                          (default 30): the probe's limit, and the guest's
#                          before it counts as KVM not running it.
#
# Every boot says on stderr "run_vcan: accel kvm|tcg (why)".
# Caller: accel_check_env first (no boot, before any download); then, with
# cache, scratch, kdir and initrd set, accel_choose and accel_boot_guest.

probe_status=42    # what guest_init.sh reports when given SYNCARM_PROBE=1
kvm_wait=${SYNCARM_VCAN_KVM_WAIT_S:-30}  # s; the probe is one kernel boot
accel_mode=${SYNCARM_VCAN_ACCEL:-auto}
kvm_dev=${SYNCARM_VCAN_KVM_DEV:-/dev/kvm}
probe_hook=${SYNCARM_VCAN_KVM_PROBE:-run}
verdict_file=""  # where probe_cached keeps this boot's verdict (empty: none)
verdict_key=""
boot_pid=""      # the timeout running QEMU now (empty: none), for accel_stop

# Exits 125 for a bad setting, or KVM forced where it cannot be used.
accel_check_env() {
  case "$accel_mode" in
    auto|kvm|tcg) ;;
    *) echo "run_vcan: SYNCARM_VCAN_ACCEL=$accel_mode: use auto, kvm or tcg" >&2; exit 125 ;;
  esac
  case "$probe_hook" in
    run|fail|ok) ;;
    *) echo "run_vcan: SYNCARM_VCAN_KVM_PROBE=$probe_hook: use run, fail or ok" >&2; exit 125 ;;
  esac
  if [[ ! $kvm_wait =~ ^[1-9][0-9]*$ ]]; then
    echo "run_vcan: SYNCARM_VCAN_KVM_WAIT_S=$kvm_wait: a whole number of seconds" >&2
    exit 125
  fi
  if [[ $accel_mode == kvm ]] && ! kvm_usable; then
    echo "run_vcan: SYNCARM_VCAN_ACCEL=kvm but $kvm_why" >&2
    exit 125
  fi
}

# True when this user can open the KVM node read-write (what QEMU does);
# else sets kvm_why. A container may show the node yet deny opening it.
kvm_usable() {
  if [[ ! -e $kvm_dev ]]; then kvm_why="no $kvm_dev"; return 1; fi
  if [[ ! -c $kvm_dev ]]; then kvm_why="$kvm_dev is not a character device"; return 1; fi
  if ! (exec 3<>"$kvm_dev") 2>/dev/null; then
    kvm_why="$kvm_dev does not open read-write for $(id -un)"
    return 1
  fi
}

# Sets accel and accel_why; may boot the probe (auto mode).
accel_choose() {
  case "$accel_mode" in
    tcg) accel=tcg accel_why="forced by SYNCARM_VCAN_ACCEL=tcg"; return ;;
    kvm) accel=kvm accel_why="forced by SYNCARM_VCAN_ACCEL=kvm: no probe, no fallback"; return ;;
  esac
  case "$probe_hook" in
    fail) verdict="fail: forced by SYNCARM_VCAN_KVM_PROBE=fail" ;;
    ok) verdict="ok: forced by SYNCARM_VCAN_KVM_PROBE=ok" ;;
    run)
      if ! kvm_usable; then accel=tcg accel_why=$kvm_why; return; fi
      probe_cached ;;
  esac
  if [[ $verdict == ok* ]]; then
    accel=kvm accel_why="KVM probe ok${verdict#ok}"
  else
    accel=tcg accel_why="KVM probe failed: ${verdict#fail: }"
  fi
}

# The verdict of this boot of this host for this kernel, QEMU and KVM node:
# from the cache, else probed and stored. A verdict from another machine or
# boot has another key and is not reused; files a week old are dropped.
# Sets verdict ("ok, ..." or "fail: ...").
probe_cached() {
  local boot
  boot=$(cat /proc/sys/kernel/random/boot_id 2>/dev/null || true)
  if [[ -z $boot ]]; then probe_kvm; return; fi
  verdict_key="$(uname -n) boot $boot kernel $(basename "$kdir") kvm $kvm_dev"
  verdict_key+=" $(command -v qemu-system-x86_64) $(qemu-system-x86_64 --version | head -n 1)"
  verdict_file="$cache/kvm-probe.$(printf '%s' "$verdict_key" | sha256sum | cut -c1-16)"
  exec 8>"$cache/.kvm-probe.lock"
  flock 8
  if [[ -s $verdict_file ]]; then
    verdict="$(head -n 1 "$verdict_file"), cached for this boot"
  else
    probe_kvm
    find "$cache" -maxdepth 1 -name 'kvm-probe.*' -mtime +7 -delete
    printf '%s\n%s\n' "$verdict" "$verdict_key" >"$verdict_file"
  fi
  flock -u 8
  exec 8>&-
}

# One boot of the same kernel and initramfs under KVM whose /init reports
# probe_status at once. Sets verdict.
probe_kvm() {
  local t0 dt
  echo "run_vcan: probing KVM (one boot, ${kvm_wait} s at most)" >&2
  t0=$(date +%s.%N)
  qemu_boot kvm "$kvm_wait" probe -m 512 -smp 1 -nodefaults -no-reboot -display none \
    -serial stdio -device isa-debug-exit,iobase=0xf4,iosize=0x04 -kernel "$kdir/vmlinux" \
    -initrd "$initrd" -append "console=ttyS0 quiet panic=-1 SYNCARM_PROBE=1" >/dev/null 2>&1
  dt=$(printf '%.1f' "$(echo "$(date +%s.%N) - $t0" | bc)")
  if [[ $boot_status == "$probe_status" && -z $boot_kvm ]]; then
    verdict="ok, ${dt} s"
  elif [[ -n $boot_kvm ]]; then
    verdict="fail: $boot_kvm"
  elif [[ $boot_q -eq 124 || $boot_q -eq 137 ]]; then
    verdict="fail: no status within ${kvm_wait} s"
  else
    verdict="fail: qemu exit $boot_q, guest status '${boot_status}': $(grep -m1 . "$scratch/probe.err" || true)"
  fi
  echo "run_vcan: KVM probe: $verdict (probe took ${dt} s)" >&2
  if [[ $verdict == fail* && -s $scratch/probe.err ]]; then
    sed 's/^/run_vcan: probe: /' "$scratch/probe.err" | head -n 8 >&2
  fi
}

# accel_boot_guest QEMU_ARGS... — boots the guest under $accel; a guest that
# KVM failed is rerun once under TCG (auto mode; 125 when KVM was forced).
# Sets boot_q and boot_status.
accel_boot_guest() {
  echo "run_vcan: accel $accel ($accel_why)" >&2
  qemu_boot "$accel" "$limit" guest "$@"
  [[ -z $boot_kvm ]] && return 0
  if [[ $accel_mode == kvm ]]; then
    echo "run_vcan: KVM failed the guest ($boot_kvm); SYNCARM_VCAN_ACCEL=kvm: no fallback" >&2
    exit 125
  fi
  if [[ -n $verdict_file ]]; then
    printf '%s\n%s\n' "fail: guest died under kvm: $boot_kvm" "$verdict_key" >"$verdict_file"
  fi
  accel=tcg accel_why="guest died under kvm: $boot_kvm; rerun once"
  echo "run_vcan: accel $accel ($accel_why)" >&2
  qemu_boot tcg "$limit" guest-tcg "$@"
}

# qemu_boot ACCEL LIMIT TAG QEMU_ARGS... — one QEMU under timeout; the serial
# console (-serial stdio) goes to stdout and $scratch/TAG.serial, QEMU's own
# messages to stderr and $scratch/TAG.err. Sets boot_q (timeout's status),
# boot_status (the status /init reported: its "vcan-guest: exit N" line and
# the matching QEMU exit status; empty when none, so a QEMU that fails with
# exit 1 is not read as status 0) and boot_kvm (why KVM, not the guest,
# ended the boot; empty when it did not).
qemu_boot() {
  local accel=$1 lim=$2 log=$scratch/$3 pid watch="" t1 t2 r
  shift 3
  : >"$log.serial"
  : >"$log.err"
  rm -f "$log.kvm"
  timeout --kill-after=10 "$lim" qemu-system-x86_64 -accel "$accel" "$@" \
    </dev/null >"$log.serial" 2>"$log.err" &
  pid=$!
  boot_pid=$pid
  tail -s 0.2 --pid="$pid" -n +1 -f "$log.serial" &
  t1=$!
  tail -s 0.2 --pid="$pid" -n +1 -f "$log.err" >&2 &
  t2=$!
  if [[ $accel == kvm ]]; then
    kvm_watch "$pid" "$log" &
    watch=$!
  fi
  boot_q=0
  wait "$pid" || boot_q=$?
  boot_pid=""
  wait "$t1" "$t2" || true
  if [[ -n $watch ]]; then
    kill "$watch" 2>/dev/null || true
    wait "$watch" 2>/dev/null || true
  fi
  boot_status=""
  r=$(tr -d '\r' <"$log.serial" | sed -n 's/^vcan-guest: exit \([0-9][0-9]*\)$/\1/p' | tail -n 1)
  if [[ -n $r ]] && (( ((r << 1) | 1) % 256 == boot_q )); then boot_status=$r; fi
  boot_kvm=""
  if [[ -s $log.kvm ]]; then
    boot_kvm=$(<"$log.kvm")
  elif [[ $accel == kvm && -z $boot_status ]] && grep -qi kvm "$log.err"; then
    boot_kvm="qemu exit $boot_q: $(grep -i -m1 kvm "$log.err")"
  fi
}

# kvm_watch PID LOG — stops a KVM boot at once when QEMU reports a KVM error
# (it would hang there until the timeout), or when /init has said nothing
# after kvm_wait s; writes the reason to LOG.kvm.
kvm_watch() {
  local pid=$1 log=$2 t0 line
  t0=$(date +%s)
  while kill -0 "$pid" 2>/dev/null; do
    if line=$(grep -i -m1 -E 'KVM internal error|kvm run failed|emulation failure' "$log.err"); then
      printf '%s\n' "$line" >"$log.kvm"
      stop_boot "$pid"
      return 0
    fi
    if (( $(date +%s) - t0 >= kvm_wait )) && ! grep -q '^vcan-guest: ' "$log.serial"; then
      echo "no word from the guest's /init within ${kvm_wait} s" >"$log.kvm"
      stop_boot "$pid"
      return 0
    fi
    sleep 0.2
  done
}

# Stops the boot under way, if any: for the caller's EXIT trap (QEMU runs in
# the background, and would outlive a harness that was stopped).
accel_stop() {
  if [[ -n $boot_pid ]]; then stop_boot "$boot_pid"; fi
}

# stop_boot PID — TERM to timeout PID (it passes it on to QEMU), then KILL to
# its process group (timeout leads one: QEMU is in it) if QEMU is still up.
stop_boot() {
  local pid=$1 _
  kill "$pid" 2>/dev/null || return 0
  for _ in 1 2 3 4 5 6 7 8 9 10; do
    kill -0 "$pid" 2>/dev/null || return 0
    sleep 0.3
  done
  kill -KILL -- "-$pid" 2>/dev/null || true
}
