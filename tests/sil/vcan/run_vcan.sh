#!/usr/bin/env bash
# run_vcan.sh [--cache DIR] [--out DIR] [--timeout S] -- SCRIPT [ARGS...]
# Boots Debian's kernel under qemu-system-x86_64 with a busybox initramfs,
# creates vcan0 in the guest and runs SCRIPT ARGS there, chrooted into this
# host's / (shared read-only over 9p; --out DIR is shared writable at the same
# path). Exits with SCRIPT's status; 124 when the guest hung (every boot is
# wrapped in timeout), 125 for a harness failure.
# Accelerator (vcan_accel.sh): KVM when /dev/kvm is usable and a probe boot
# passes, else TCG; a guest that KVM fails is rerun once under TCG; stderr
# always says "run_vcan: accel kvm|tcg (why)". SYNCARM_VCAN_ACCEL=auto|kvm|tcg
# forces one; SYNCARM_VCAN_KVM_PROBE=fail|ok forces the probe's verdict (tests);
# all the variables: vcan_accel.sh, README.md.
# Installs qemu/busybox/cpio/can-utils through toolchain/bootstrap --qemu and
# caches the kernel package (and the probe's verdict, per host boot) under
# --cache (default build/vcan).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
# shellcheck source=vcan_accel.sh
. "$here/vcan_accel.sh"
root=$(cd "$here/../../.." && pwd)
cache="$root/build/vcan"
out=""
limit=180
while [[ $# -gt 0 ]]; do
  case "$1" in
    --cache) cache=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --timeout) limit=$2; shift 2 ;;
    --) shift; break ;;
    *) echo "run_vcan: unknown option $1" >&2; exit 125 ;;
  esac
done
[[ $# -ge 1 ]] || { echo "run_vcan: no script" >&2; exit 125; }
accel_check_env
mkdir -p "$cache"
cache=$(cd "$cache" && pwd)
"$root/toolchain/bootstrap" --qemu >&2 || { echo "run_vcan: bootstrap --qemu failed" >&2; exit 125; }
kdir=$("$here/fetch_kernel.sh" "$cache") || { echo "run_vcan: kernel fetch failed" >&2; exit 125; }
initrd="$cache/initramfs.cpio.gz"
(
  flock 9
  "$here/build_initramfs.sh" "$kdir" "$initrd"
) 9>"$cache/.initramfs.lock" || { echo "run_vcan: initramfs build failed" >&2; exit 125; }

# The guest runs a generated script: the command line and its arguments,
# quoted, so the kernel command line carries only two paths.
# Not under /tmp: the guest mounts a tmpfs there.
scratch=$(mktemp -d "$cache/run.XXXXXX")
trap 'accel_stop; rm -rf "$scratch"' EXIT
if [[ -n "$out" ]]; then
  mkdir -p "$out"
  out=$(cd "$out" && pwd)
fi
{
  echo "cd $(printf '%q' "$root")"
  echo "export SYNCARM_OUT=$(printf '%q' "$out") SYNCARM_CAN_IF=vcan0 HOME=/tmp"
  printf 'exec /bin/sh'
  printf ' %q' "$@"
  echo
} >"$scratch/run.sh"
case "$scratch$out$root" in *' '*) echo "run_vcan: paths with spaces are not supported" >&2; exit 125 ;; esac

qemu=(-m 512 -smp 1 -nodefaults -no-reboot
      -display none -serial stdio -device isa-debug-exit,iobase=0xf4,iosize=0x04
      -kernel "$kdir/vmlinux" -initrd "$initrd"
      -fsdev local,id=h,path=/,security_model=none,readonly=on,multidevs=remap
      -device virtio-9p-pci,fsdev=h,mount_tag=hostfs)
if [[ -n "$out" ]]; then
  qemu+=(-fsdev "local,id=o,path=$out,security_model=none" -device virtio-9p-pci,fsdev=o,mount_tag=outfs)
fi
append="console=ttyS0 quiet panic=-1 SYNCARM_SCRIPT=$scratch/run.sh SYNCARM_ROOT=$root"
[[ -n "$out" ]] && append+=" SYNCARM_OUT=$out"
accel_choose
start=$(date +%s.%N)
accel_boot_guest "${qemu[@]}" -append "$append"
end=$(date +%s.%N)
echo "run_vcan: qemu exit $boot_q after $(echo "$end - $start" | bc 2>/dev/null || echo '?') s (accel $accel)" >&2
if [[ $boot_q -eq 124 || $boot_q -eq 137 ]]; then
  echo "run_vcan: guest timed out after ${limit}s" >&2
  exit 124
fi
if [[ -n $boot_status ]]; then
  exit "$boot_status"
fi
echo "run_vcan: guest ended without reporting a status (qemu exit $boot_q)" >&2
exit 125
