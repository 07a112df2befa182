#!/usr/bin/env bash
# fetch_kernel.sh CACHE_DIR
# Downloads (once) the Debian kernel package that linux-image-amd64 depends on,
# without installing it, and unpacks only what the vcan guest needs into
# CACHE_DIR: vmlinux (uncompressed ELF, for PVH direct boot), and the CAN,
# virtio, 9p and netem (tests/sil/netem) modules. Prints CACHE_DIR/<kernel
# version> on success. Idempotent: a complete cache is reused; .complete
# holds the module list it was unpacked for, so a cache made for another
# list (an older harness) is unpacked again from the cached package.
set -euo pipefail
cache=$1
mkdir -p "$cache"
cache=$(cd "$cache" && pwd)
pkg=$(apt-cache depends linux-image-amd64 2>/dev/null | awk '/Depends: linux-image-[0-9]/{print $2; exit}')
if [[ -z "$pkg" ]]; then
  echo "fetch_kernel: no linux-image-*-amd64 known to apt (run apt-get update)" >&2
  exit 1
fi
kver=${pkg#linux-image-}
dest="$cache/$kver"
# sch_netem, sch_prio, cls_u32 (no module dependencies): the faulty-network
# tests, tests/sil/netem.
mods=(drivers/net/can/dev/can-dev.ko drivers/net/can/vcan.ko net/can/can.ko net/can/can-raw.ko
      drivers/virtio/virtio.ko drivers/virtio/virtio_ring.ko drivers/virtio/virtio_pci_modern_dev.ko
      drivers/virtio/virtio_pci_legacy_dev.ko drivers/virtio/virtio_pci.ko
      net/9p/9pnet.ko net/9p/9pnet_virtio.ko fs/netfs/netfs.ko fs/fscache/fscache.ko fs/9p/9p.ko
      net/sched/sch_netem.ko net/sched/sch_prio.ko net/sched/cls_u32.ko)
want="modules: ${mods[*]}"
if [[ -f "$dest/.complete" && "$(<"$dest/.complete")" == "$want" ]]; then
  echo "$dest"
  exit 0
fi
(
  flock 9
  [[ -f "$dest/.complete" && "$(<"$dest/.complete")" == "$want" ]] && exit 0
  rm -rf "$dest" && mkdir -p "$dest"
  cd "$cache"
  if ! ls "$pkg"_*.deb >/dev/null 2>&1; then
    apt-get download -q -o DPkg::Lock::Timeout=600 "$pkg" >&2 ||
      { apt-get -q -o DPkg::Lock::Timeout=600 update >/dev/null && apt-get download -q "$pkg" >&2; }
  fi
  deb=$(ls "$pkg"_*.deb | head -n 1)
  paths=("./boot/vmlinuz-$kver")
  for m in "${mods[@]}"; do paths+=("./lib/modules/$kver/kernel/$m"); done
  # Some of these may be built in rather than modules; take what exists.
  dpkg-deb --fsys-tarfile "$deb" | tar -x -C "$dest" --wildcards "${paths[@]}" 2>/dev/null || true
  [[ -f "$dest/boot/vmlinuz-$kver" ]] || { echo "fetch_kernel: no vmlinuz in $deb" >&2; exit 1; }
  # vmlinux from the bzImage's XZ payload (the method of the kernel tree's
  # scripts/extract-vmlinux): find the XZ magic, decompress from there.
  off=$(grep -abo $'\xfd\x37\x7a\x58\x5a\x00' "$dest/boot/vmlinuz-$kver" | head -n 1 | cut -d: -f1)
  [[ -n "$off" ]] || { echo "fetch_kernel: no XZ payload in vmlinuz" >&2; exit 1; }
  tail -c +$((off + 1)) "$dest/boot/vmlinuz-$kver" | xz -dc 2>/dev/null >"$dest/vmlinux" || true
  head -c 4 "$dest/vmlinux" | grep -q $'\x7fELF' || { echo "fetch_kernel: vmlinux extraction failed" >&2; exit 1; }
  printf '%s\n' "$want" >"$dest/.complete"
) 9>"$cache/.lock"
echo "$dest"
