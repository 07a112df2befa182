#!/usr/bin/env bash
# build_initramfs.sh KERNEL_DIR OUT.cpio.gz
# A busybox initramfs for the vcan guest: static busybox (+ /bin/sh link),
# the CAN/virtio/9p modules from KERNEL_DIR (fetch_kernel.sh), and /init
# (guest_init.sh). Rebuilt only when an input is newer than OUT.
set -euo pipefail
kdir=$1
out=$2
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
busybox=$(command -v busybox || true)
[[ -n "$busybox" ]] && file -L "$busybox" 2>/dev/null | grep -q 'statically linked' || busybox=/bin/busybox
[[ -x "$busybox" ]] || { echo "build_initramfs: no static busybox (apt-get install busybox-static)" >&2; exit 1; }
if [[ -f "$out" && "$out" -nt "$here/guest_init.sh" && "$out" -nt "$kdir/.complete" && "$out" -nt "$0" ]]; then
  exit 0
fi
kver=$(basename "$kdir")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work"/{bin,dev,proc,sys,tmp,host,lib/modules}
cp "$busybox" "$work/bin/busybox"
ln -s busybox "$work/bin/sh"
cp "$here/guest_init.sh" "$work/init"
chmod 755 "$work/init"
find "$kdir/lib/modules/$kver" -name '*.ko' -exec cp {} "$work/lib/modules/" \;
(cd "$work" && find . -print0 | cpio --null -o -H newc --quiet | gzip -1) >"$out.tmp"
mv "$out.tmp" "$out"
