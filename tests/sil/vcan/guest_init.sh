#!/bin/sh
# /init of the vcan guest (PID 1). Loads the CAN and 9p modules, creates
# vcan0, mounts the host's / read-only at /host (and SYNCARM_OUT writable at
# the same path inside), then runs SYNCARM_SCRIPT chrooted into the host's
# tree and hands its exit status to QEMU through the isa-debug-exit port
# 0xf4 (QEMU exits with (status << 1) | 1). Kernel KEY=VAL arguments arrive
# here as environment variables; SYNCARM_PROBE=1 only reports 42 (KVM probe).
echo "vcan-guest: init"  # the harness's sign that the guest runs (KVM watch)
export PATH=/bin
/bin/busybox --install -s /bin
mount -t proc proc /proc
mount -t sysfs sys /sys
mount -t devtmpfs dev /dev
# The harness's KVM probe (run_vcan.sh): report 42 at once, before any module
# or mount, so the probe costs one kernel boot and nothing more.
if [ -n "$SYNCARM_PROBE" ]; then
  echo "vcan-guest: exit 42"
  printf '\052' | dd of=/dev/port bs=1 seek=244 count=1 2>/dev/null
  poweroff -f
fi
# Dependencies first (can-dev, vcan, can, can-raw; virtio_ring, virtio, ...;
# sch_netem, sch_prio, cls_u32 for tests/sil/netem);
# a few rounds settle any order the list gets wrong.
pending="can-dev vcan can can-raw virtio_ring virtio virtio_pci_modern_dev virtio_pci_legacy_dev
         virtio_pci 9pnet 9pnet_virtio netfs fscache 9p sch_netem sch_prio cls_u32"
for round in 1 2 3 4; do
  left=""
  for m in $pending; do
    [ -f /lib/modules/$m.ko ] || continue
    insmod /lib/modules/$m.ko 2>/dev/null || left="$left $m"
  done
  pending=$left
  [ -z "$pending" ] && break
done
[ -n "$pending" ] && echo "vcan-guest: modules not loaded:$pending"
rc=90
finish() {
  echo "vcan-guest: exit $rc"
  printf "$(printf '\\%03o' "$rc")" | dd of=/dev/port bs=1 seek=244 count=1 2>/dev/null
  poweroff -f
}
ip link set lo up
ip link add dev vcan0 type vcan && ip link set vcan0 up || { echo "vcan-guest: no vcan0"; rc=91; finish; }
mount -t 9p -o trans=virtio,version=9p2000.L,ro,msize=512000,cache=loose hostfs /host ||
  { echo "vcan-guest: 9p mount failed"; rc=92; finish; }
mount -t proc proc /host/proc
mount -o bind /dev /host/dev
# A scratch tmpfs over /tmp; a checkout that lives under /tmp (CI clones may)
# is bound back into it first, or the guest would not see it.
case "$SYNCARM_ROOT" in
  /tmp/*)
    mkdir -p /repo && mount -o bind "/host$SYNCARM_ROOT" /repo ||
      { echo "vcan-guest: cannot bind $SYNCARM_ROOT"; rc=94; finish; }
    mount -t tmpfs tmpfs /host/tmp
    mkdir -p "/host$SYNCARM_ROOT" && mount -o bind /repo "/host$SYNCARM_ROOT" ||
      { echo "vcan-guest: cannot rebind $SYNCARM_ROOT"; rc=94; finish; } ;;
  *) mount -t tmpfs tmpfs /host/tmp ;;
esac
if [ -n "$SYNCARM_OUT" ]; then
  mount -t 9p -o trans=virtio,version=9p2000.L,msize=512000 outfs "/host$SYNCARM_OUT" ||
    { echo "vcan-guest: out mount failed"; rc=93; finish; }
fi
echo "vcan-guest: vcan0 up, running $SYNCARM_SCRIPT"
chroot /host /bin/sh "$SYNCARM_SCRIPT"
rc=$?
sync
finish
